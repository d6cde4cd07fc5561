// ptvr.TransferFunction, the series reader under ptvr.series, and ptvr.bench.
#include <filesystem>
#include <iostream>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bench/BenchRunner.h"
#include "bench/Defaults.h"
#include "bench/Modes.h"
#include "bench/Results.h"
#include "bench/SceneFile.h"
#include "core/Error.h"
#include "io/Series.h"
#include "io/TransferFunctionFile.h"
#include "python/Bindings.h"
#include "python/RenderThread.h"
#include "scene/ViewOptions.h"

namespace py = pybind11;

namespace ptvr::python {

namespace {

// A C-contiguous float64 copy of `values` with `columns` columns (0: one dimension), n rows.
py::array_t<double> doubles(const py::object& values, const std::string& what, py::ssize_t columns) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a) throw Error("ptvr.TransferFunction: " + what + " is not an array of numbers");
  if (columns == 0 ? a.ndim() != 1 : (a.ndim() != 2 || a.shape(1) != columns))
    throw Error("ptvr.TransferFunction: " + what + " must have shape " +
                (columns == 0 ? std::string("(n,)") : "(n, " + std::to_string(columns) + ")"));
  return a;
}

TransferFunction fromPoints(const py::object& x, const py::object& rgb, const py::object& opacity) {
  const auto xs = doubles(x, "x", 0), cs = doubles(rgb, "rgb", 3), os = doubles(opacity, "opacity", 0);
  if (cs.shape(0) != xs.shape(0) || os.shape(0) != xs.shape(0))
    throw Error("ptvr.TransferFunction: x, rgb and opacity need the same number of points (" +
                std::to_string(xs.shape(0)) + ", " + std::to_string(cs.shape(0)) + ", " +
                std::to_string(os.shape(0)) + ")");
  std::vector<TransferFunction::Node> nodes;
  for (py::ssize_t i = 0; i < xs.shape(0); ++i)
    nodes.push_back({xs.at(i), glm::dvec3(cs.at(i, 0), cs.at(i, 1), cs.at(i, 2)), os.at(i)});
  TransferFunction tf(std::move(nodes));
  tf.name = "<numpy>";
  return tf;
}

py::tuple nodeArrays(const TransferFunction& tf) {
  const auto& nodes = tf.nodes();
  const auto n = py::ssize_t(nodes.size());
  py::array_t<double> x(n), opacity(n), rgb({n, py::ssize_t(3)});
  for (py::ssize_t i = 0; i < n; ++i) {
    x.mutable_at(i) = nodes[std::size_t(i)].x;
    opacity.mutable_at(i) = nodes[std::size_t(i)].opacity;
    for (py::ssize_t k = 0; k < 3; ++k) rgb.mutable_at(i, k) = nodes[std::size_t(i)].rgb[int(k)];
  }
  return py::make_tuple(x, rgb, opacity);
}

}  // namespace

void bindTransferFunction(py::module_& m) {
  py::class_<TransferFunction>(m, "TransferFunction", py::dynamic_attr(), R"(A piecewise-linear transfer function in data units.

TransferFunction(x, rgb, opacity): control points (n,), (n, 3) in [0, 1], (n,) >= 0.
Opacity a is VTK's unstructured-grid attenuation a / unit_distance per world unit.)")
      .def(py::init(&fromPoints), py::arg("x"), py::arg("rgb"), py::arg("opacity"))
      .def_static(
          "load",
          [](const std::filesystem::path& nameOrPath) {
            py::gil_scoped_release release;
            return loadTransferFunction(nameOrPath.string());
          },
          py::arg("name_or_path"), "A shipped preset by name, or a ParaView colour-map preset JSON file")
      .def_static("presets", &shippedPresetNames)
      .def_property_readonly("nodes", &nodeArrays, "(x, rgb, opacity) arrays of the merged breakpoints")
      .def_property_readonly("range", [](const TransferFunction& tf) { return py::make_tuple(tf.lo(), tf.hi()); })
      .def_readwrite("name", &TransferFunction::name)
      .def("rescaled",
           [](TransferFunction tf, double lo, double hi) {
             tf.rescale(lo, hi);
             return tf;
           },
           py::arg("lo"), py::arg("hi"), "A copy with the breakpoints mapped onto [lo, hi]")
      .def(
          "__call__",
          [](const TransferFunction& tf, const py::object& s) {
            const auto v = doubles(py::array::ensure(s).attr("ravel")(), "s", 0);
            py::array_t<double> out({v.shape(0), py::ssize_t(4)});
            for (py::ssize_t i = 0; i < v.shape(0); ++i) {
              const glm::dvec4 c = tf.evaluate(v.at(i));
              for (py::ssize_t k = 0; k < 4; ++k) out.mutable_at(i, k) = c[int(k)];
            }
            return out;
          },
          py::arg("s"), "(n, 4) rgb and opacity at the scalars s")
      .def("__repr__", [](const TransferFunction& tf) {
        return "<ptvr.TransferFunction '" + tf.name + "', " + std::to_string(tf.nodes().size()) + " nodes on [" +
               std::to_string(tf.lo()) + ", " + std::to_string(tf.hi()) + "]>";
      });
}

void bindSeries(py::module_& m) {
  py::class_<Series>(m, "_Series")
      .def(py::init([](const std::string& spec, const std::string& format, const std::string& q,
                       const std::string& array) {
             scene::MeshOptions mo;
             mo.format = format;
             mo.qFile = q;
             mo.array = array;
             const SeriesOptions options = scene::seriesOptions(mo);
             py::gil_scoped_release release;
             std::optional<Series> series;
             RenderThread::instance().run([&](scene::FrameRenderer&) { series.emplace(Series::open(spec, options)); });
             return std::move(*series);
           }),
           py::arg("spec"), py::arg("format") = "", py::arg("q") = "", py::arg("array") = "")
      .def("__len__", &Series::size)
      .def_property_readonly("times", &Series::times)
      .def_property_readonly("notes", &Series::notes)
      .def_property_readonly("kind", &Series::kindName)
      .def("base", [](const Series& s) { return Mesh{std::make_shared<TetMesh>(s.base())}; })
      // Loads step k into `mesh` (a copy of base()): same topology replaces the scalars in
      // place (a renderer holding the mesh then uploads only them); another topology
      // replaces the whole mesh. Returns the step's time.
      .def("load_into", [](const Series& s, std::size_t k, Mesh& mesh) {
        StepData step;
        {
          py::gil_scoped_release release;
          RenderThread::instance().run([&](scene::FrameRenderer&) { step = s.loadStep(k); });
        }
        if (step.mesh) {
          mesh.mesh = std::make_shared<TetMesh>(*step.mesh);
        } else {
          PointArray& a = mesh.mesh->arrays.at(0);
          a.values = std::move(step.scalars.values);
          a.name = step.scalars.name;
          ++a.revision;
        }
        return step.time;
      });
}

void bindBench(py::module_& m) {
  m.def(
      "bench",
      [](const std::string& sceneFile, const std::string& output, const std::string& modes, const std::string& scenes,
         int frames, const std::string& shared, const std::string& backend, int threads, bool saveImages) {
        if (frames < 1) throw Error("ptvr.bench: frames must be at least 1");
        std::string json;
        py::gil_scoped_release release;
        RenderThread::instance().run([&](scene::FrameRenderer&) {
          RendererOptions base;
          base.backend = backend;
          base.threads = threads;
          const auto selected = bench::selectModes(modes, base);
          std::vector<bench::BenchScene> chosen;
          const std::string file = sceneFile.empty() ? bench::defaultSceneFile() : sceneFile;
          for (auto& s : bench::readSceneFile(file, shared.empty() ? bench::defaultSharedDir() : shared))
            if (bench::matchesPattern(s.name, scenes)) chosen.push_back(std::move(s));
          if (chosen.empty()) throw Error("ptvr.bench: scenes='" + scenes + "' matches no scene in " + file);
          std::filesystem::create_directories(output);
          bench::BenchConfig config;
          config.frames = frames;
          config.outDir = output;
          config.referenceOptions.threads = threads;
          config.saveImages = saveImages;
          bench::BenchReport report = bench::runBench(chosen, selected, config, std::cout, std::cerr);
          report.command = "ptvr.bench(" + file + ")";
          const auto dir = std::filesystem::path(output);
          bench::writeTextFile((dir / "results.csv").string(), bench::resultsCsv(report));
          json = bench::resultsJson(report);
          bench::writeTextFile((dir / "results.json").string(), json);
        });
        return json;
      },
      py::arg("scene_file") = "", py::arg("output") = "bench-out", py::arg("modes") = "", py::arg("scenes") = "",
      py::arg("frames") = 3, py::arg("shared") = "", py::arg("backend") = "egl", py::arg("threads") = 0,
      py::arg("save_images") = false,
      "ptvr bench from Python: every mode on every scene of a scene file; writes results.csv and results.json "
      "under output and returns the JSON text");
}

}  // namespace ptvr::python
