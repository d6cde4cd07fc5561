#pragma once
// The parts of module _ptvr, one function per topic; Module.cpp calls them in order.
#include <memory>

#include <pybind11/pybind11.h>

#include "core/TetMesh.h"

namespace ptvr::python {

// What ptvr.Mesh holds: the mesh, shared with the frames that render it.
struct Mesh {
  std::shared_ptr<TetMesh> mesh;
};

void bindMesh(pybind11::module_& m);       // Mesh, read
void bindRender(pybind11::module_& m);     // render, option tables, write_image, read_image
void bindTransferFunction(pybind11::module_& m);
void bindSeries(pybind11::module_& m);     // the time-series reader under ptvr.series
void bindBench(pybind11::module_& m);      // ptvr.bench

}  // namespace ptvr::python
