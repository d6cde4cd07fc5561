// ptvr.Mesh, ptvr.read, ptvr.render and the images: the front end over the frame path
// `ptvr render` takes (scene::FrameRenderer), with the options from the shared table
// (scene/OptionTable.h) and the renderers' declarations.
#include "python/Bindings.h"

#include <algorithm>
#include <utility>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/Error.h"
#include "image/ImageIO.h"
#include "python/MeshArrays.h"
#include "python/RenderThread.h"
#include "scene/OptionTable.h"
#include "scene/ViewArgs.h"

namespace py = pybind11;

namespace ptvr::python {

namespace {

// A Python keyword as the table's key: unit_distance -> unit-distance.
std::string optionKey(std::string key) {
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

void applyOptions(scene::ViewOptions& view, const py::dict& options) {
  for (const auto& [key, value] : options)
    scene::setOption(view, optionKey(py::str(key).cast<std::string>()), py::str(value).cast<std::string>());
}

// The mesh options that only mean something when a file is read.
void refuseFileOptions(const scene::MeshOptions& m) {
  for (const auto& [option, given] : {std::pair{"q", !m.qFile.empty()}, std::pair{"format", !m.format.empty()},
                                      std::pair{"time_step", m.timeStep != 0}, std::pair{"sanitize", m.sanitize}})
    if (given)
      throw Error(std::string("ptvr.render: ") + option +
                  "= applies to reading a file; pass it to ptvr.read(), or give render() the path");
}

// The image as an (H, W, 4) float32 array that owns the frame's pixels (no copy).
py::array imageArray(ImageRGBA&& image) {
  auto* pixels = new std::vector<float>(std::move(image.pixels));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  return py::array_t<float>({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(4)}, pixels->data(),
                            owner);
}

py::dict statsDict(const scene::Frame& frame, const std::string& renderer) {
  py::dict d;
  py::dict phases, counters;
  for (const auto& [name, s] : frame.stats.phases) phases[py::str(name)] = s;
  for (const auto& [name, v] : frame.stats.counters) counters[py::str(name)] = v;
  d["renderer"] = renderer;
  d["phases"] = phases;
  d["counters"] = counters;
  d["notes"] = frame.stats.notes;
  d["camera"] = scene::cameraArgs(frame.scene.camera);
  d["size"] = py::make_tuple(frame.scene.width, frame.scene.height);
  d["frame_seconds"] = frame.seconds;
  return d;
}

ImageRGBA imageFromArray(const py::array& a) {
  if (!py::isinstance<py::array_t<float>>(a) || a.ndim() != 3 || a.shape(2) != 4)
    throw Error("ptvr.write_image: the image must be an (H, W, 4) float32 array (premultiplied RGBA), not " +
                py::str(a.dtype()).cast<std::string>() + " of " + std::to_string(a.ndim()) + " dimensions");
  if (!(a.flags() & py::array::c_style))
    throw Error("ptvr.write_image: the image is not C-contiguous; pass numpy.ascontiguousarray(image)");
  ImageRGBA image(int(a.shape(1)), int(a.shape(0)));
  const auto* data = static_cast<const float*>(a.data());
  std::copy(data, data + image.pixels.size(), image.pixels.begin());
  return image;
}

py::tuple render(const py::object& meshObject, const std::string& path, const py::dict& options, const py::object& tf,
                 bool fitTf) {
  scene::ViewOptions view;
  view.renderer = scene::defaultRenderer();
  applyOptions(view, options);
  if (!tf.is_none()) {
    view.tf.function = tf.cast<TransferFunction>();
    view.tf.fitToData = fitTf;
  }
  std::shared_ptr<TetMesh> mesh;
  if (!meshObject.is_none()) {
    refuseFileOptions(view.mesh);
    mesh = meshObject.cast<Mesh&>().mesh;
  } else {
    view.mesh.path = path;
  }
  scene::Frame frame;
  {
    py::gil_scoped_release release;
    RenderThread::instance().run([&](scene::FrameRenderer& renderer) {
      // As `ptvr render` does: only the mapped array is read from a file.
      if (!mesh) mesh = std::make_shared<TetMesh>(scene::loadMesh(view.mesh, scene::ArraysNeeded::Mapped));
      frame = renderer.render(*mesh, view);
    });
  }
  py::dict stats = statsDict(frame, frame.renderer);
  return py::make_tuple(imageArray(std::move(frame.image)), stats);
}

Mesh read(const std::string& path, const py::dict& options) {
  scene::ViewOptions view;
  const std::vector<scene::MeshOptionRow> rows = scene::meshOptionRows();
  for (const auto& [key, value] : options) {
    const std::string k = optionKey(py::str(key).cast<std::string>());
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.key == k; });
    if (row == rows.end()) {
      std::string valid;
      for (const auto& r : rows) valid += (valid.empty() ? "" : ", ") + r.key;
      throw Error("ptvr.read: unknown option '" + k + "'; valid: " + valid);
    }
    row->set(view.mesh, py::str(value).cast<std::string>());
  }
  view.mesh.path = path;
  Mesh out;
  py::gil_scoped_release release;
  // On the render thread: VTK's readers are not thread-safe, and every read and frame
  // then runs one at a time.
  RenderThread::instance().run([&](scene::FrameRenderer&) {
    out.mesh = std::make_shared<TetMesh>(scene::loadMesh(view.mesh, scene::ArraysNeeded::All));
  });
  return out;
}

// The option table for Python's signature and docs: (keyword, group, help, flag, type, default).
py::list optionTable() {
  py::list rows;
  auto add = [&](const auto& row) {
    std::string key = row.key;
    std::replace(key.begin(), key.end(), '-', '_');
    rows.append(py::make_tuple(key, row.group, row.help, row.flag, row.typeName, row.defaultText));
  };
  for (const auto& row : scene::meshOptionRows()) add(row);
  for (const auto& row : scene::viewOptionRows()) add(row);
  return rows;
}

// The renderers and their declared parameters: {name: (description, default sorter,
// [(keyword, values, default, description)])}.
py::dict rendererTable() {
  py::dict out;
  for (const auto& [name, entry] : RendererRegistry::instance().entries()) {
    py::list params;
    for (const RendererParam& p : entry.params) {
      std::string key = p.key;
      std::replace(key.begin(), key.end(), '-', '_');
      params.append(py::make_tuple(key, p.values, p.defaultValue, p.description));
    }
    out[py::str(name)] = py::make_tuple(entry.description, entry.defaultSorter, params);
  }
  return out;
}

}  // namespace

void bindMesh(py::module_& m) {
  py::class_<Mesh>(m, "Mesh", R"(A tetrahedral mesh with point scalars.

Mesh(points, tets, scalars=None): points (N, 3) float32 or float64, tets (M, 4) int32,
int64, uint32 or uint64 (point indices), scalars an (N,) float32/float64 array (named
"scalars") or a dict {name: array}. Each array is read once into the mesh (the one copy
on the way to the GPU); arrays must be C-contiguous, indices in range and values finite,
else ptvr.Error says which.)")
      .def(py::init([](const py::object& points, const py::object& tets, const py::object& scalars) {
             py::dict named;
             if (py::isinstance<py::dict>(scalars))
               named = scalars;
             else if (!scalars.is_none())
               named["scalars"] = py::array::ensure(scalars);
             for (const auto& [k, v] : named)
               if (!py::isinstance<py::array>(v)) named[k] = py::array::ensure(v);
             const py::array p = py::array::ensure(points), t = py::array::ensure(tets);
             if (!p || !t) throw Error("ptvr.Mesh: points and tets must be NumPy arrays (or convertible)");
             return Mesh{meshFromArrays(p, t, named)};
           }),
           py::arg("points"), py::arg("tets"), py::arg("scalars") = py::none())
      .def_property_readonly("n_points", [](const Mesh& self) { return self.mesh->vertexCount(); })
      .def_property_readonly("n_cells", [](const Mesh& self) { return self.mesh->cellCount(); })
      .def_property_readonly("points", [](const Mesh& self) { return worldPoints(*self.mesh); },
                             "(N, 3) float64 world coordinates (a new array)")
      .def_property_readonly("tets", [](py::object self) { return tetsView(*self.cast<Mesh&>().mesh, self); },
                             "(M, 4) uint32, a read-only view of the mesh's cells")
      .def_property_readonly("array_names",
                             [](const Mesh& self) {
                               std::vector<std::string> names;
                               for (const auto& a : self.mesh->arrays) names.push_back(a.name);
                               return names;
                             })
      .def(
          "scalars",
          [](py::object self, const std::string& name) { return scalarsView(*self.cast<Mesh&>().mesh, name, self); },
          py::arg("name") = "", "(N,) float32, a read-only view of a point array (the first when name is empty)")
      .def(
          "set_scalars",
          [](Mesh& self, const std::string& name, const py::object& values) {
            setScalars(*self.mesh, name, py::array::ensure(values));
          },
          py::arg("name"), py::arg("values"),
          "Replaces (or adds) a point array; a renderer holding the mesh uploads only the new values")
      .def_property_readonly("bounds",
                             [](const Mesh& self) {
                               const Bounds& b = self.mesh->bounds();
                               return py::make_tuple(b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z);
                             },
                             "(xmin, xmax, ymin, ymax, zmin, zmax), as PyVista orders them")
      .def("range", [](const Mesh& self, const std::string& name) {
             const ScalarRange r = self.mesh->range(self.mesh->arrayIndex(name));
             return py::make_tuple(r.lo, r.hi);
           }, py::arg("name") = "")
      .def_property_readonly("source", [](const Mesh& self) { return self.mesh->sourcePath; })
      .def_property_readonly("reader_notes", [](const Mesh& self) { return self.mesh->readerNotes; })
      .def("__repr__", [](const Mesh& self) {
        return "<ptvr.Mesh " + std::to_string(self.mesh->vertexCount()) + " points, " +
               std::to_string(self.mesh->cellCount()) + " tets, " + std::to_string(self.mesh->arrays.size()) +
               " point arrays>";
      });
  m.def("_read", &read, py::arg("path"), py::arg("options"));
}

void bindRender(py::module_& m) {
  m.def("_render", &render, py::arg("mesh"), py::arg("path"), py::arg("options"), py::arg("tf"), py::arg("fit_tf"));
  m.def("_option_table", &optionTable);
  m.def("_renderer_table", &rendererTable);
  m.def("_default_renderer", &scene::defaultRenderer);
  m.def(
      "write_image",
      [](const std::filesystem::path& path, const py::array& image,
         const std::tuple<float, float, float>& background) {
        const ImageRGBA img = imageFromArray(image);
        py::gil_scoped_release release;
        writeImage(img, path.string(), glm::vec3(std::get<0>(background), std::get<1>(background), std::get<2>(background)));
      },
      py::arg("path"), py::arg("image"), py::arg("background") = std::make_tuple(0.f, 0.f, 0.f),
      R"(Writes an (H, W, 4) float32 premultiplied image as ptvr render does: .png 8-bit over
`background`, .exr float premultiplied RGBA; atomically.)");
  m.def(
      "read_image",
      [](const std::filesystem::path& path) {
        ImageRGBA img;
        {
          py::gil_scoped_release release;
          img = readImage(path.string());
        }
        return imageArray(std::move(img));
      },
      py::arg("path"), "Reads a PNG or EXR as an (H, W, 4) float32 array");
}

}  // namespace ptvr::python
