#include "hapt/CpuProjection.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "hapt/ProjectionClass.h"

namespace ptvr::hapt {

namespace {

using glm::vec2;
using glm::vec3;
using glm::vec4;

// hapt_cell.glsl's HAPT_FACE: the vertices of face f (opposite vertex f), ascending.
constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
constexpr float kSilhouetteGrow = 1.f / 32.f;  // HAPT_SILHOUETTE_GROW

struct Cell {
  std::array<vec3, 4> eye;
  std::array<float, 4> s;
  std::array<vec3, 4> gradient{};  // eye space (normals only)
  std::array<vec4, 4> plane;
  vec4 scalar{0.f};
  vec4 faceValue{0.f};
  std::uint32_t constantFaces = 0;
  std::array<vec3, 4> scaledGradient{};
};

// fetchCell: the vertices in ascending global index, in eye space.
Cell fetch(const CpuProjectionMesh& mesh, std::uint32_t tet, const CpuProjectionView& view) {
  std::array<std::uint32_t, 4> t = mesh.cells[tet];
  std::sort(t.begin(), t.end());
  Cell c;
  const glm::mat3 rotation(view.modelView);
  for (int k = 0; k < 4; ++k) {
    c.eye[k] = vec3(view.modelView * vec4(mesh.positions[t[k]], 1.f));
    c.s[k] = mesh.scalars[t[k]];
    if (view.normals) c.gradient[k] = rotation * mesh.gradients[t[k]];
  }
  return c;
}

// setExactCell.
bool setExact(Cell& c, const CpuProjectionView& view) {
  for (int f = 0; f < 4; ++f) {
    const vec3 a = c.eye[kFace[f][0]], b = c.eye[kFace[f][1]], d = c.eye[kFace[f][2]];
    const vec3 n = glm::cross(b - a, d - a);
    const vec4 plane = vec4(n, -glm::dot(n, a)) * (1.f / std::sqrt(glm::dot(n, n)));
    c.plane[f] = glm::dot(vec3(plane), c.eye[f]) + plane.w < 0.f ? -plane : plane;
  }
  const glm::mat3 e(c.eye[1] - c.eye[0], c.eye[2] - c.eye[0], c.eye[3] - c.eye[0]);
  const float det = glm::determinant(e);
  const float scale = std::max(std::max(glm::length(e[0]), glm::length(e[1])), glm::length(e[2]));
  if (!(std::abs(det) > 1e-7f * scale * scale * scale)) return false;
  const vec3 g = glm::inverse(glm::transpose(e)) * vec3(c.s[1] - c.s[0], c.s[2] - c.s[0], c.s[3] - c.s[0]);
  c.scalar = vec4(g, c.s[0] - glm::dot(g, c.eye[0]));
  if (view.normals)
    for (int f = 0; f < 4; ++f)
      c.scaledGradient[f] = c.gradient[f] / (glm::dot(vec3(c.plane[f]), c.eye[f]) + c.plane[f].w);
  if (view.iso)
    for (int f = 0; f < 4; ++f) {
      const float v0 = c.s[kFace[f][0]], v1 = c.s[kFace[f][1]], v2 = c.s[kFace[f][2]];
      c.faceValue[f] = v0;
      if (v0 == v1 && v1 == v2) c.constantFaces |= 1u << f;
    }
  return true;
}

// haptNearClipped.
bool nearClipped(const Cell& c, const CpuProjectionView& view, std::array<vec2, 4>& strip) {
  vec2 lo(1e30f), hi(-1e30f);
  bool any = false;
  const float nearClip = view.nearClip;
  for (int i = 0; i < 4; ++i) {
    const vec3& ei = c.eye[i];
    if (-ei.z >= nearClip) {
      const vec2 q = view.perspective ? vec2(ei) / -ei.z : vec2(ei);
      lo = glm::min(lo, q), hi = glm::max(hi, q), any = true;
    }
    for (int j = i + 1; j < 4; ++j) {
      const float di = -ei.z - nearClip, dj = -c.eye[j].z - nearClip;
      if ((di < 0.f) != (dj < 0.f)) {
        const vec3 x = glm::mix(ei, c.eye[j], di / (di - dj));
        const vec2 q = view.perspective ? vec2(x) / nearClip : vec2(x);
        lo = glm::min(lo, q), hi = glm::max(hi, q), any = true;
      }
    }
  }
  strip = {lo, vec2(hi.x, lo.y), vec2(lo.x, hi.y), hi};
  return any;
}

vec2 edgeNormal(vec2 a, vec2 b, float side) {
  const vec2 e = b - a;
  const float l = glm::length(e);
  return l > 0.f ? (side / l) * vec2(e.y, -e.x) : vec2(0.f);
}
vec2 miter(vec2 m, vec2 n) { return (m + n) / std::max(1.f + glm::dot(m, n), 0.25f); }

// haptGrownStrip.
int grownStrip(std::array<vec2, 4> q, bool quad, const CpuProjectionView& view,
               std::array<vec2, 4>& strip) {
  const vec2 pixel = glm::abs(view.rayScale);
  std::array<vec2, 4> p;
  for (int i = 0; i < 4; ++i) p[i] = q[i] / pixel;
  float area = (p[0].x - p[2].x) * (p[1].y - p[3].y) - (p[1].x - p[3].x) * (p[0].y - p[2].y);
  if (!quad) area = detail::orient(p[0], p[1], p[2]);
  const float side = area < 0.f ? -1.f : 1.f;
  const vec2 n01 = edgeNormal(p[0], p[1], side), n12 = edgeNormal(p[1], p[2], side);
  vec2 n23 = edgeNormal(p[2], p[3], side), n30 = edgeNormal(p[3], p[0], side);
  if (!quad) n23 = n30 = edgeNormal(p[2], p[0], side);
  const float grow = kSilhouetteGrow;
  q[0] += grow * pixel * miter(n30, n01);
  q[1] += grow * pixel * miter(n01, n12);
  q[2] += grow * pixel * miter(n12, n23);
  if (quad) {
    q[3] += grow * pixel * miter(n23, n30);
    strip = {q[0], q[1], q[3], q[2]};
    return 4;
  }
  strip = {q[0], q[1], q[2], q[2]};
  return 3;
}

// haptExactStrip.
int exactStrip(Cell& c, const CpuProjectionView& view, std::array<vec2, 4>& strip) {
  bool behind = false;
  for (int k = 0; k < 4; ++k) behind = behind || (view.perspective && -c.eye[k].z < 0.5f * view.nearClip);
  if (!setExact(c, view)) return 0;
  if (behind) return nearClipped(c, view, strip) ? 4 : 0;
  const TetProjection<float> r = classifyProjection<float>(c.eye, c.s, view.perspective);
  if (r.kind == ProjectionClass::Empty) return 0;
  const int corners = r.kind == ProjectionClass::Class2 ? 4 : 3;
  std::array<int, 4> k{};
  if (r.kind == ProjectionClass::Coincident) {  // X coincides with the corner it replaces
    k[0] = r.triangles[0][0], k[1] = r.triangles[0][1];
  } else {
    for (int i = 0; i < corners; ++i) k[i] = r.triangles[i][0];
  }
  if (r.kind == ProjectionClass::VertexOnEdge) k[2] = r.triangles[1][1];
  std::array<vec2, 4> q;
  if (r.kind == ProjectionClass::Coincident) {
    q[0] = r.thickPoint, q[1] = r.projected[k[0]], q[2] = r.projected[k[1]];
  } else {
    for (int i = 0; i < 3; ++i) q[i] = r.projected[k[i]];
  }
  q[3] = corners == 4 ? r.projected[k[3]] : q[2];
  return grownStrip(q, corners == 4, view, strip);
}

}  // namespace

int cellRecordStride(bool iso, bool normals) { return normals ? 13 : iso ? 9 : 7; }

void projectCells(const CpuProjectionMesh& mesh, std::span<const std::uint32_t> order,
                  const CpuProjectionView& view, glm::vec4* out) {
  const int stride = cellRecordStride(view.iso, view.normals);
  const std::ptrdiff_t n = std::ptrdiff_t(order.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    Cell c = fetch(mesh, order[std::size_t(i)], view);
    std::array<vec2, 4> strip{};
    if (exactStrip(c, view, strip) == 0) strip = {};
    vec4* r = out + i * stride;
    r[0] = vec4(strip[0], strip[1]);
    r[1] = vec4(strip[2], strip[3]);
    for (int f = 0; f < 4; ++f) r[2 + f] = c.plane[f];
    r[6] = c.scalar;
    if (view.iso) {
      r[7] = c.faceValue;
      r[8] = vec4(std::bit_cast<float>(c.constantFaces), 0.f, 0.f, 0.f);
    }
    if (view.normals)
      for (int f = 0; f < 4; ++f) r[9 + f] = vec4(c.scaledGradient[f], 0.f);
  }
}

}  // namespace ptvr::hapt
