#pragma once
// NumPy arrays to and from TetMesh, for ptvr.Mesh. Every input is checked before it is
// read: dtype, shape, C-contiguity, index range, finiteness (TetMesh::validate); a bad one
// is an Error naming the argument, never a crash. Each array is read once into the mesh's
// own vectors (points as float offsets from a double origin: TetMesh.h), which is the one
// copy on the way to the GPU; arrays handed back to Python are views of the mesh's memory
// where its layout allows (tets, scalars) and new arrays otherwise (world points).
#include <memory>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "core/TetMesh.h"

namespace ptvr::python {

// points: (N, 3) float32 or float64; tets: (M, 4) int32, int64, uint32 or uint64;
// scalars: {name: (N,) float32 or float64}, in order.
std::shared_ptr<TetMesh> meshFromArrays(const pybind11::array& points, const pybind11::array& tets,
                                        const pybind11::dict& scalars);

// Replaces (or adds) the point array `name` from an (N,) array and bumps its revision, so
// a renderer that holds the mesh uploads only the new scalars.
void setScalars(TetMesh& mesh, const std::string& name, const pybind11::array& values);

// (N, 3) float64 world coordinates (origin + offsets): a new array.
pybind11::array_t<double> worldPoints(const TetMesh& mesh);
// Read-only views of the mesh's memory that keep `owner` (the Python Mesh) alive.
pybind11::array tetsView(const TetMesh& mesh, pybind11::handle owner);
pybind11::array scalarsView(const TetMesh& mesh, const std::string& name, pybind11::handle owner);

}  // namespace ptvr::python
