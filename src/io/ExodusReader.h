#pragma once
// Exodus II (.ex2 .exo .e .exii .g), through vtkExodusIIReader: every element block, every
// node variable of the chosen time step (or the asked ones; with firstArrayOnly only the
// first is read from the file); TetMesh::times lists the time values of all steps.
// Internal to ptvr_io: the "exodus" row of io/MeshFormats.cpp.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// Reads ReadOptions::timeStep, without finishMesh() (readMesh runs it).
TetMesh readExodus(const std::string& path, const ReadOptions& options);

}  // namespace ptvr::io
