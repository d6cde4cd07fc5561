// Module _ptvr: ptvr's C++ libraries for Python (the package around it is ptvr/*.py).
// Every ptvr::Error becomes ptvr.Error with the C++ message unchanged.
#include <pybind11/pybind11.h>

#include "core/Error.h"
#include "python/Bindings.h"
#include "python/RenderThread.h"
#include "renderers/Builtin.h"
#include "sort/gl/GlSorters.h"

namespace py = pybind11;

PYBIND11_MODULE(_ptvr, m) {
  m.doc() = "ptvr: projected-tetrahedra volume rendering of unstructured tetrahedral meshes";
  ptvr::registerBuiltinRenderers();
  ptvr::registerGlSorters();
  static py::exception<ptvr::Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ptvr::Error& e) {
      error(e.what());
    }
  });
  ptvr::python::bindMesh(m);
  ptvr::python::bindRender(m);
  ptvr::python::bindTransferFunction(m);
  ptvr::python::bindSeries(m);
  ptvr::python::bindBench(m);
  m.def("_shutdown", [] {
    py::gil_scoped_release release;
    ptvr::python::RenderThread::instance().stop();
  }, "Ends the render thread and its GL context (registered with atexit).");
}
