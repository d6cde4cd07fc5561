#pragma once
// PLOT3D grids (.xyz .x .p3d, or any name with --q), through vtkMultiBlockPLOT3DReader:
// whole-file binary, single or multi block; byte order, Fortran record markers,
// precision and iblank come from the header and the file size (io/Plot3dLayout.h), not
// from the user. With a q file: Density, StagnationEnergy, Momentum (magnitude),
// Momentum_X, Momentum_Y, Momentum_Z, Pressure (VTK function 110, gamma 1.4; meaningless
// where the file's energy is zero, as in Combustion). Only a point with iblank 0 is
// blanked (cells using it are dropped); other values, such as the -1 fringe flag in Oxygen
// Post, keep the point. Internal to ptvr_io: the "plot3d" row of io/MeshFormats.cpp.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// Reads the grid (and ReadOptions::qFile), without finishMesh() (readMesh runs it).
TetMesh readPlot3d(const std::string& path, const ReadOptions& options);

}  // namespace ptvr::io
