#include "io/VtuAppendedReader.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <new>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "io/CellSplit.h"
#include "io/MeshAssembly.h"
#include "io/VtuAppendedData.h"

namespace ptvr::io {
namespace {

constexpr int kVtkTetra = 10;  // VTK_TETRA (vtkCellType.h; this file stays VTK-free)

struct Decline {
  std::string why;
};

const VtuBlock* findBlock(const VtuLayout& layout, const std::string& section, const std::string& name) {
  for (const auto& b : layout.blocks)
    if (b.section == section && (name.empty() || b.name == name)) return &b;
  return nullptr;
}

DecodedBlock decoded(const VtuLayout& layout, const VtuBlock& b, std::string_view bytes, const char* what) {
  auto block = decodeBlock(layout, b, bytes);
  if (!block) throw Decline{std::string(what) + " block that does not decode"};
  return std::move(*block);
}

// Calls f(V{}, count) with V the block's C++ value type and count its number of values;
// throws Decline for a type not handled, or bytes that are not a whole number of values.
template <class F>
void typed(const VtuBlock& b, std::string_view data, const char* what, F&& f) {
  bool whole = true;
  const bool known = withValueType(b.type, [&](auto zero) {
    using V = decltype(zero);
    if (data.size() % sizeof(V) != 0) {
      whole = false;
      return;
    }
    f(zero, data.size() / sizeof(V));
  });
  if (!known) throw Decline{std::string(what) + " of type " + b.type};
  if (!whole) throw Decline{std::string(what) + " block that is not a whole number of values"};
}

void expectCount(std::size_t have, std::size_t want, const char* what) {
  if (have != want) throw Decline{std::string(what) + " block that holds another count of values"};
}

// An integer id as int64; floating-point ids, or unsigned ones past INT64_MAX, are -1
// (declined by the caller's range check, and VTK's path decides what they mean).
template <class V>
std::int64_t asId(V v) {
  if constexpr (std::is_floating_point_v<V>) {
    return -1;
  } else if constexpr (std::is_unsigned_v<V> && sizeof(V) == 8) {
    return v > std::uint64_t(INT64_MAX) ? -1 : std::int64_t(v);
  } else {
    return std::int64_t(v);
  }
}

std::vector<Tet> readTets(const VtuLayout& layout, std::string_view bytes) {
  const VtuBlock* conn = findBlock(layout, "Cells", "connectivity");
  const VtuBlock* offs = findBlock(layout, "Cells", "offsets");
  const VtuBlock* types = findBlock(layout, "Cells", "types");
  if (!conn || !offs || !types) throw Decline{"a Cells section without connectivity, offsets or types"};
  if (findBlock(layout, "Cells", "faces")) throw Decline{"polyhedron faces"};
  const std::size_t n = layout.cells;
  {
    const DecodedBlock t = decoded(layout, *types, bytes, "cell types");
    typed(*types, t.data, "cell types", [&](auto zero, std::size_t count) {
      using V = decltype(zero);
      expectCount(count, n, "cell types");
      for (std::size_t c = 0; c < n; ++c)
        if (asId(loadValue<V>(t.data.data(), c)) != kVtkTetra)
          throw Decline{"cells that are not tetrahedra (VTK splits or refuses them)"};
    });
  }
  {
    // End offsets (n values), or begin offsets with the leading 0 (n + 1).
    const DecodedBlock o = decoded(layout, *offs, bytes, "offsets");
    typed(*offs, o.data, "offsets", [&](auto zero, std::size_t count) {
      using V = decltype(zero);
      if (count != n && count != n + 1) throw Decline{"offsets that do not match the cell count"};
      const std::size_t first = count == n + 1 ? 1 : 0;
      if (first && asId(loadValue<V>(o.data.data(), 0)) != 0) throw Decline{"offsets that do not start at 0"};
      for (std::size_t c = 0; c < n; ++c)
        if (asId(loadValue<V>(o.data.data(), c + first)) != std::int64_t(4 * (c + 1)))
          throw Decline{"cells without 4 vertices each"};
    });
  }
  std::vector<Tet> tets(n);
  const DecodedBlock v = decoded(layout, *conn, bytes, "connectivity");
  typed(*conn, v.data, "connectivity", [&](auto zero, std::size_t count) {
    using V = decltype(zero);
    expectCount(count, 4 * n, "connectivity");
    const auto np = std::int64_t(layout.points);
    const char* p = v.data.data();
    std::atomic<bool> inRange{true};
#pragma omp parallel for schedule(static)
    for (std::int64_t c = 0; c < std::int64_t(n); ++c)
      for (std::size_t k = 0; k < 4; ++k) {
        const std::int64_t id = asId(loadValue<V>(p, std::size_t(c) * 4 + k));
        if (id < 0 || id >= np) inRange = false;
        tets[std::size_t(c)][k] = static_cast<std::uint32_t>(id);
      }
    if (!inRange) throw Decline{"a vertex index out of range (VTK's path names the cell)"};
  });
  return tets;
}

std::vector<glm::dvec3> readPoints(const VtuLayout& layout, std::string_view bytes) {
  const VtuBlock* pts = findBlock(layout, "Points", "");
  if (!pts || pts->components != 3) throw Decline{"Points without 3 components"};
  if (pts->type != "Float32" && pts->type != "Float64") throw Decline{"Points of type " + pts->type};
  const DecodedBlock d = decoded(layout, *pts, bytes, "Points");
  std::vector<glm::dvec3> world(layout.points);
  typed(*pts, d.data, "Points", [&](auto zero, std::size_t count) {
    using V = decltype(zero);
    expectCount(count, 3 * layout.points, "Points");
    const char* p = d.data.data();
    bool finite = true;
    for (std::size_t i = 0; i < world.size(); ++i) {
      const glm::dvec3 w(double(loadValue<V>(p, 3 * i)), double(loadValue<V>(p, 3 * i + 1)),
                         double(loadValue<V>(p, 3 * i + 2)));
      finite = finite && std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z);
      world[i] = w;
    }
    if (!finite) throw Decline{"a non-finite coordinate (VTK's path names the vertex)"};
  });
  return world;
}

// Component c of tuple i of a point array, as VTK's GetComponent gives it (double).
struct ArrayView {
  std::string_view data;
  std::string type;
  int components;
  template <class F>
  void each(int c, F&& f) const {
    withValueType(type, [&](auto zero) {
      using V = decltype(zero);
      const std::size_t n = data.size() / sizeof(V) / std::size_t(components);
      for (std::size_t i = 0; i < n; ++i)
        f(i, static_cast<double>(loadValue<V>(data.data(), i * std::size_t(components) + std::size_t(c))));
    });
  }
};

// The point arrays readVtu would load, in file order: VTK's array selection (the named
// arrays and the vectors they are components of; with firstArrayOnly the first array that
// is no bookkeeping), then convertArrays (io/CellSplit.cpp) on what was selected.
std::vector<PointArray> readArrays(const VtuLayout& layout, std::string_view bytes, const ReadOptions& options,
                                   const std::vector<std::string>& available) {
  std::set<std::string> enabled;
  if (!options.arrays.empty())
    for (const auto& a : options.arrays) {
      enabled.insert(a);
      const auto us = a.rfind('_');
      if (us != std::string::npos) enabled.insert(a.substr(0, us));
    }
  if (firstArrayOnly(options))
    for (const auto& name : available)
      if (!bookkeepingArray(name)) {
        enabled = {name};
        break;
      }
  std::vector<PointArray> arrays;
  const std::size_t n = layout.points;
  for (const auto& b : layout.blocks) {
    if (b.section != "PointData" || (!enabled.empty() && !enabled.count(b.name))) continue;
    if (firstArrayOnly(options) && !arrays.empty()) break;
    if (b.type == "String") {
      if (firstArrayOnly(options)) throw Decline{"a first point array of strings"};
      continue;  // VTK's GetArray gives no numeric array for it
    }
    if (!withValueType(b.type, [](auto) {})) throw Decline{"a point array of type " + b.type};
    if (bookkeepingArray(b.name)) continue;
    const int nc = b.components;
    if (nc < 1) throw Decline{"a point array with " + std::to_string(nc) + " components"};
    // Decoded only when it or one of its components is wanted (the checks below decide).
    const bool anyWanted = wanted(b.name, b.name, options) ||
        std::any_of(options.arrays.begin(), options.arrays.end(),
                    [&](const std::string& a) { return a.rfind(b.name + "_", 0) == 0; });
    if (!anyWanted) continue;
    const DecodedBlock d = decoded(layout, b, bytes, "a point array");
    typed(b, d.data, "a point array", [&](auto, std::size_t count) { expectCount(count, n * std::size_t(nc), "a point array"); });
    const ArrayView view{d.data, b.type, nc};
    auto component = [&](const std::string& name, int c) {
      PointArray out{name, std::vector<float>(n)};
      view.each(c, [&](std::size_t i, double x) { out.values[i] = static_cast<float>(x); });
      arrays.push_back(std::move(out));
    };
    if (nc == 1) {
      if (wanted(b.name, b.name, options)) component(b.name, 0);
      continue;
    }
    static const char* kAxis[3] = {"_X", "_Y", "_Z"};
    if (nc == 3 && wanted(b.name, b.name, options)) {
      std::vector<double> sum(n, 0.0);
      for (int c = 0; c < 3; ++c) view.each(c, [&](std::size_t i, double x) { sum[i] += x * x; });
      PointArray mag{b.name, std::vector<float>(n)};
      for (std::size_t i = 0; i < n; ++i) mag.values[i] = static_cast<float>(std::sqrt(sum[i]));
      arrays.push_back(std::move(mag));
    }
    for (int c = 0; c < nc; ++c) {
      std::string cname = b.name;
      if (nc == 3) {
        cname += kAxis[c];
      } else {
        cname += '_';
        cname += std::to_string(c);
      }
      if (wanted(cname, b.name, options)) component(cname, c);
    }
  }
  return arrays;
}

}  // namespace

VtuFastRead readVtuAppended(std::string_view bytes, const std::string& path, const ReadOptions& options) {
  VtuFastRead result;
  try {
    const auto layout = parseVtuLayout(bytes, &result.declined);
    if (!layout) return result;
    if (layout->points == 0 || layout->cells == 0) throw Decline{"an empty piece"};
    std::vector<std::string> available;
    std::set<std::string> seen;
    for (const auto& b : layout->blocks)
      if (b.section == "PointData") {
        if (b.name.empty() || !seen.insert(b.name).second) throw Decline{"a point array without a unique name"};
        available.push_back(b.name);
      }
    std::vector<Piece> pieces(1);
    Piece& piece = pieces[0];
    piece.tets = readTets(*layout, bytes);
    piece.world = readPoints(*layout, bytes);
    piece.arrays = readArrays(*layout, bytes, options, available);
    piece.cellTypes[kVtkTetra] = layout->cells;
    TetMesh mesh = assemble(pieces, path, "VTK XML unstructured grid (.vtu)", false);
    checkRequestedArrays(mesh, options, available);
    noteFirstArrayOnly(mesh, options, available, "");
    result.mesh = std::move(mesh);
  } catch (const Decline& d) {
    result.declined = d.why;
  } catch (const std::length_error&) {
    result.declined = "counts too large to hold";
  } catch (const std::bad_alloc&) {
    result.declined = "counts too large to hold";
  }
  return result;
}

}  // namespace ptvr::io
