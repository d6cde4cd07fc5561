// bricks/TetClip.h against closed forms: for every way a plane can cut a tetrahedron (each
// vertex below, on or above it) and every order of vertex ids, the pieces lie on their
// side, fill the tetrahedron (volume and first moments), match the closed-form volume of
// the lone vertex's corner, and two cells sharing a cut face split it the same way.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "bricks/TetClip.h"

namespace ptvr::bricks {
namespace {

struct Geometry {
  std::vector<glm::dvec3> points;  // by id
  std::map<CutEdge, VertexId> cuts;
  // The new vertex on edge e: where x = 0 along it.
  VertexId cut(CutEdge e) {
    auto it = cuts.find(e);
    if (it != cuts.end()) return it->second;
    const glm::dvec3 a = points[e.a], b = points[e.b];
    const double t = a.x / (a.x - b.x);
    glm::dvec3 p = a + t * (b - a);
    p.x = 0;
    points.push_back(p);
    return cuts[e] = VertexId(points.size() - 1);
  }
  double volume(const ClipTet& t) const {
    const glm::dvec3 a = points[t[0]];
    return glm::dot(points[t[1]] - a, glm::cross(points[t[2]] - a, points[t[3]] - a)) / 6.0;
  }
};

// Three x offsets per vertex side: below, on, above.
constexpr double kBelow[4] = {-1.0, -0.4, -0.7, -1.3};
constexpr double kAbove[4] = {0.8, 1.2, 0.5, 0.9};

TEST(TetClip, PiecesFillTheCellOnTheirSidesForEverySignPatternAndIdOrder) {
  int patterns = 0;
  for (int code = 0; code < 81; ++code) {
    std::array<int, 4> side{};
    for (int i = 0, c = code; i < 4; ++i, c /= 3) side[std::size_t(i)] = c % 3 - 1;
    std::array<double, 4> d{};
    for (int i = 0; i < 4; ++i)
      d[std::size_t(i)] = side[std::size_t(i)] < 0 ? kBelow[i] : (side[std::size_t(i)] > 0 ? kAbove[i] : 0.0);
    if (!crossesPlane(d)) continue;
    ++patterns;
    std::array<VertexId, 4> ids{0, 1, 2, 3};
    do {
      Geometry g;
      // Vertex slot i at x = d[i]; y, z spread so that the cell is never flat.
      const glm::dvec3 yz[4] = {{0, 0, 0}, {0, 2, 0.3}, {0, 0.4, 1.7}, {0, 1.5, 1.6}};
      g.points.resize(4);
      for (int i = 0; i < 4; ++i) g.points[ids[std::size_t(i)]] = yz[i] + glm::dvec3(d[std::size_t(i)], 0, 0);
      const ClipPieces p = clipTet(ids, d, [&](CutEdge e) { return g.cut(e); });
      const double parent = g.volume(ids);
          ASSERT_GT(std::abs(parent), 0.01);
      double below = 0, above = 0;
      glm::dvec3 moment(0.0);
      auto account = [&](const ClipTet& t, int wantSide, double& sum) {
        const double v = g.volume(t);
        EXPECT_GT(std::abs(v), 1e-6 * std::abs(parent)) << "a flat piece, pattern " << code;
        sum += std::abs(v);
        glm::dvec3 c(0.0);
        for (VertexId k : t) {
          c += 0.25 * g.points[k];
          EXPECT_LE(wantSide * -g.points[k].x, 1e-12) << "a piece vertex on the wrong side, pattern " << code;
        }
        moment += std::abs(v) * c;
      };
      for (int k = 0; k < p.belowCount; ++k) account(p.below[std::size_t(k)], -1, below);
      for (int k = 0; k < p.aboveCount; ++k) account(p.above[std::size_t(k)], +1, above);
      EXPECT_NEAR(below + above, std::abs(parent), 1e-12) << "pattern " << code;
      glm::dvec3 c(0.0);
      for (VertexId k : ids) c += 0.25 * g.points[k];
      EXPECT_NEAR(glm::length(moment - std::abs(parent) * c), 0, 1e-12) << "pattern " << code;
      // The lone vertex's corner: V · Π d_a / (d_a − d_j) over the other vertices (1 on the plane).
      const int nBelow = int(std::count(side.begin(), side.end(), -1));
      const int nAbove = int(std::count(side.begin(), side.end(), 1));
      for (int lone : {-1, 1}) {
        if ((lone < 0 ? nBelow : nAbove) != 1) continue;
        const int a = int(std::find(side.begin(), side.end(), lone) - side.begin());
        double corner = std::abs(parent);
        for (int j = 0; j < 4; ++j)
          if (j != a && side[std::size_t(j)] != lone)
            corner *= d[std::size_t(a)] / (d[std::size_t(a)] - d[std::size_t(j)]);
        EXPECT_NEAR(lone < 0 ? below : above, corner, 1e-12) << "pattern " << code;
      }
    } while (std::next_permutation(ids.begin(), ids.end()));
  }
  EXPECT_EQ(patterns, 50);  // 81 sign patterns less those with no vertex below or none above
}

// The triangles of `pieces` that lie in the plane of the face (a, b, c), as sorted id triples.
std::set<std::array<VertexId, 3>> facesIn(const std::vector<ClipTet>& pieces, const Geometry& g,
                                          const glm::dvec3& a, const glm::dvec3& n) {
  std::set<std::array<VertexId, 3>> out;
  for (const ClipTet& t : pieces)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<VertexId, 3> f{};
      int k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) f[std::size_t(k++)] = t[std::size_t(i)];
      bool inPlane = true;
      for (VertexId v : f) inPlane &= std::abs(glm::dot(g.points[v] - a, n)) < 1e-12;
      std::sort(f.begin(), f.end());
      if (inPlane) out.insert(f);
    }
  return out;
}

TEST(TetClip, CellsSharingACutFaceSplitItAlongTheSameDiagonal) {
  // Face (0, 1, 2) with 0 below and 1, 2 above: a triangle and a quad on each side's cells.
  // Apexes 3 (one side of the face) and 4 (the other), below, on or above the plane.
  for (double apexX : {-0.6, 0.0, 0.7})
    for (int order = 0; order < 120; ++order) {
      std::array<VertexId, 5> ids{0, 1, 2, 3, 4};
      for (int k = 0; k < order; ++k) std::next_permutation(ids.begin(), ids.end());
      Geometry g;
      g.points.resize(5);
      const glm::dvec3 pos[5] = {{-1, 0, 0}, {1, 0.2, 0}, {0.8, 1.1, 0}, {apexX, 0.3, 1}, {-apexX, 0.5, -1}};
      for (int i = 0; i < 5; ++i) g.points[ids[std::size_t(i)]] = pos[i];
      auto cell = [&](int apex) {
        const std::array<VertexId, 4> t{ids[0], ids[1], ids[2], ids[std::size_t(apex)]};
        const std::array<double, 4> d{pos[0].x, pos[1].x, pos[2].x, pos[apex].x};
        const ClipPieces p = clipTet(t, d, [&](CutEdge e) { return g.cut(e); });
        std::vector<ClipTet> all(p.below.begin(), p.below.begin() + p.belowCount);
        all.insert(all.end(), p.above.begin(), p.above.begin() + p.aboveCount);
        return all;
      };
      const auto one = cell(3), other = cell(4);
      const auto f1 = facesIn(one, g, pos[0], {0, 0, 1}), f2 = facesIn(other, g, pos[0], {0, 0, 1});
      EXPECT_EQ(f1.size(), 3u) << "the shared face: a triangle and a quad's two halves";
      EXPECT_EQ(f1, f2) << "apex x " << apexX << ", id order " << order;
    }
}

}  // namespace
}  // namespace ptvr::bricks
