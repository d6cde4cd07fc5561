#include "python/MeshArrays.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <type_traits>

#include "core/Error.h"

namespace py = pybind11;

namespace ptvr::python {

namespace {

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtypeText(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// Throws unless `a` is C-contiguous with `ndim` dimensions and, where `columns` > 0, that
// many columns.
void checkLayout(const py::array& a, const std::string& what, py::ssize_t ndim, py::ssize_t columns,
                 const std::string& expected) {
  if (a.ndim() != ndim || (columns > 0 && a.shape(1) != columns))
    throw Error("ptvr.Mesh: " + what + " has shape " + shapeText(a) + "; expected " + expected);
  if (!(a.flags() & py::array::c_style))
    throw Error("ptvr.Mesh: " + what + " is not C-contiguous (a slice, a transpose or a column of a wider "
                "array?); pass numpy.ascontiguousarray(" + what + "), which copies it once");
}

template <class T>
bool is(const py::array& a) {
  return py::isinstance<py::array_t<T>>(a);
}

template <class T>
void readCells(const T* data, std::size_t cells, std::size_t vertices, std::vector<Tet>& out) {
  out.resize(cells);
  for (std::size_t c = 0; c < cells; ++c)
    for (int k = 0; k < 4; ++k) {
      const T v = data[4 * c + std::size_t(k)];
      bool negative = false;
      if constexpr (std::is_signed_v<T>) negative = v < 0;
      if (negative || std::uint64_t(v) >= vertices) {
        std::ostringstream os;
        os << "ptvr.Mesh: tets: cell " << c << " has vertex " << +v << ", but the mesh has " << vertices
           << " vertices";
        throw Error(os.str());
      }
      out[c][std::size_t(k)] = std::uint32_t(v);
    }
}

// Before the origin is chosen from the bounds: an Inf would make the origin, not the
// vertex, what TetMesh::validate names.
template <class T>
void checkFinitePoints(const T* xyz, std::size_t n) {
  for (std::size_t i = 0; i < 3 * n; ++i)
    if (!std::isfinite(xyz[i])) {
      std::ostringstream os;
      os << "ptvr.Mesh: points: vertex " << i / 3 << " has a non-finite coordinate (" << xyz[i - i % 3] << ", "
         << xyz[i - i % 3 + 1] << ", " << xyz[i - i % 3 + 2] << ")";
      throw Error(os.str());
    }
}

template <class T>
void readValues(const T* data, std::size_t n, const std::string& name, std::vector<float>& out) {
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const T v = data[i];
    if (!std::isfinite(v) || !std::isfinite(float(v))) {
      std::ostringstream os;
      os << "ptvr.Mesh: scalars '" << name << "': vertex " << i << " has the value " << v
         << ", which is not a finite float";
      throw Error(os.str());
    }
    out[i] = float(v);
  }
}

// Reads `a` into `values` in place (views of the old values then show the new ones).
void readArray(const std::string& name, const py::array& a, std::size_t vertices, std::vector<float>& values) {
  const std::string what = "scalars '" + name + "'";
  checkLayout(a, what, 1, 0, "(" + std::to_string(vertices) + ",): one value per point");
  if (std::size_t(a.shape(0)) != vertices)
    throw Error("ptvr.Mesh: " + what + " has " + std::to_string(a.shape(0)) + " values, but the mesh has " +
                std::to_string(vertices) + " points");
  if (!is<float>(a) && !is<double>(a))
    throw Error("ptvr.Mesh: " + what + " has dtype " + dtypeText(a) + "; expected float32 or float64");
  // Checked whole before `values` changes, so a bad array leaves the mesh as it was.
  std::vector<float> checked;
  std::vector<float>& target = values.size() == vertices ? checked : values;
  if (is<float>(a))
    readValues(static_cast<const float*>(a.data()), vertices, name, target);
  else
    readValues(static_cast<const double*>(a.data()), vertices, name, target);
  if (&target == &checked) std::copy(checked.begin(), checked.end(), values.begin());
}

}  // namespace

std::shared_ptr<TetMesh> meshFromArrays(const py::array& points, const py::array& tets, const py::dict& scalars) {
  auto mesh = std::make_shared<TetMesh>();
  checkLayout(points, "points", 2, 3, "(N, 3)");
  checkLayout(tets, "tets", 2, 4, "(M, 4): four point indices per tetrahedron");
  const std::size_t n = std::size_t(points.shape(0)), m = std::size_t(tets.shape(0));
  if (n == 0 || m == 0) throw Error("ptvr.Mesh: the mesh has " + std::to_string(n) + " points and " +
                                    std::to_string(m) + " tetrahedra; it needs at least one tetrahedron");
  if (n > std::size_t(UINT32_MAX)) throw Error("ptvr.Mesh: more than 2^32 - 1 points");
  if (is<float>(points)) {
    checkFinitePoints(static_cast<const float*>(points.data()), n);
    mesh->setWorldPositions(static_cast<const float*>(points.data()), n);
  } else if (is<double>(points)) {
    checkFinitePoints(static_cast<const double*>(points.data()), n);
    mesh->setWorldPositions(static_cast<const double*>(points.data()), n);
  } else
    throw Error("ptvr.Mesh: points has dtype " + dtypeText(points) + "; expected float32 or float64");

  if (is<std::int32_t>(tets))
    readCells(static_cast<const std::int32_t*>(tets.data()), m, n, mesh->tets);
  else if (is<std::int64_t>(tets))
    readCells(static_cast<const std::int64_t*>(tets.data()), m, n, mesh->tets);
  else if (is<std::uint32_t>(tets))
    readCells(static_cast<const std::uint32_t*>(tets.data()), m, n, mesh->tets);
  else if (is<std::uint64_t>(tets))
    readCells(static_cast<const std::uint64_t*>(tets.data()), m, n, mesh->tets);
  else
    throw Error("ptvr.Mesh: tets has dtype " + dtypeText(tets) + "; expected int32, int64, uint32 or uint64");

  for (const auto& [key, value] : scalars) {
    const std::string name = py::str(key).cast<std::string>();
    if (!py::isinstance<py::array>(value))
      throw Error("ptvr.Mesh: scalars '" + name + "' is not a NumPy array");
    PointArray array;
    array.name = name;
    readArray(name, py::reinterpret_borrow<py::array>(value), n, array.values);
    mesh->arrays.push_back(std::move(array));
  }
  mesh->sourcePath = "<numpy>";
  mesh->invalidate();
  mesh->validate();  // non-finite points, as the readers check them
  return mesh;
}

void setScalars(TetMesh& mesh, const std::string& name, const py::array& values) {
  for (auto& a : mesh.arrays)
    if (a.name == name) {
      readArray(name, values, mesh.vertexCount(), a.values);
      ++a.revision;
      return;
    }
  PointArray array;
  array.name = name;
  readArray(name, values, mesh.vertexCount(), array.values);
  mesh.arrays.push_back(std::move(array));
}

py::array_t<double> worldPoints(const TetMesh& mesh) {
  py::array_t<double> out({py::ssize_t(mesh.vertexCount()), py::ssize_t(3)});
  double* p = out.mutable_data();
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 w = mesh.worldPosition(std::uint32_t(v));
    p[3 * v] = w.x;
    p[3 * v + 1] = w.y;
    p[3 * v + 2] = w.z;
  }
  return out;
}

namespace {

template <class T>
py::array readOnlyView(const T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array a(py::dtype::of<T>(), shape, {}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace

py::array tetsView(const TetMesh& mesh, py::handle owner) {
  static_assert(sizeof(Tet) == 4 * sizeof(std::uint32_t));
  return readOnlyView(mesh.tets.empty() ? nullptr : mesh.tets[0].data(),
                      {py::ssize_t(mesh.cellCount()), py::ssize_t(4)}, owner);
}

py::array scalarsView(const TetMesh& mesh, const std::string& name, py::handle owner) {
  const PointArray& a = mesh.arrays.at(mesh.arrayIndex(name));
  return readOnlyView(a.values.data(), {py::ssize_t(a.values.size())}, owner);
}

}  // namespace ptvr::python
