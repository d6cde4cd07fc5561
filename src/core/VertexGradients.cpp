#include "core/VertexGradients.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/Error.h"

namespace ptvr {

namespace {

// Gradient and 6·volume of cell c; 6·volume is 0 for a cell that repeats a vertex.
double cellGradient6V(const TetMesh& mesh, std::span<const float> values, std::size_t c,
                      glm::dvec3& gradient) {
  const Tet& t = mesh.tets[c];
  gradient = glm::dvec3(0.0);
  if (repeatsVertex(t)) return 0.0;
  const glm::dvec3 p0(mesh.positions[t[0]]);
  const glm::dvec3 e1 = glm::dvec3(mesh.positions[t[1]]) - p0;
  const glm::dvec3 e2 = glm::dvec3(mesh.positions[t[2]]) - p0;
  const glm::dvec3 e3 = glm::dvec3(mesh.positions[t[3]]) - p0;
  const double d1 = double(values[t[1]]) - double(values[t[0]]);
  const double d2 = double(values[t[2]]) - double(values[t[0]]);
  const double d3 = double(values[t[3]]) - double(values[t[0]]);
  // ∇s solves [e1 e2 e3]^T ∇s = (d1, d2, d3): by Cramer's rule with cross products,
  // ∇s = (d1 (e2×e3) + d2 (e3×e1) + d3 (e1×e2)) / (e1·(e2×e3)).
  const glm::dvec3 c23 = glm::cross(e2, e3), c31 = glm::cross(e3, e1), c12 = glm::cross(e1, e2);
  const double det = glm::dot(e1, c23);
  // Relative test: a cell flat to rounding has no meaningful gradient.
  const double scale = glm::length(e1) * glm::length(e2) * glm::length(e3);
  if (!(std::abs(det) > 1e-12 * scale)) return 0.0;
  gradient = (d1 * c23 + d2 * c31 + d3 * c12) / det;
  return det;
}

}  // namespace

glm::dvec3 cellGradient(const TetMesh& mesh, std::span<const float> values, std::size_t c) {
  glm::dvec3 g;
  cellGradient6V(mesh, values, c, g);
  return g;
}

std::vector<glm::vec3> computeVertexGradients(const TetMesh& mesh, std::span<const float> values) {
  if (values.size() != mesh.vertexCount())
    throw Error("computeVertexGradients: " + mesh.sourcePath + ": " + std::to_string(values.size()) +
                " scalars for " + std::to_string(mesh.vertexCount()) + " vertices");
  std::vector<glm::dvec3> sum(mesh.vertexCount(), glm::dvec3(0.0));
  std::vector<double> weight(mesh.vertexCount(), 0.0);
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    glm::dvec3 g;
    const double w = std::abs(cellGradient6V(mesh, values, c, g));
    if (w == 0) continue;
    for (std::uint32_t v : mesh.tets[c]) {
      sum[v] += w * g;
      weight[v] += w;
    }
  }
  std::vector<glm::vec3> out(mesh.vertexCount(), glm::vec3(0.f));
  for (std::size_t v = 0; v < out.size(); ++v)
    if (weight[v] > 0) out[v] = glm::vec3(sum[v] / weight[v]);
  return out;
}

}  // namespace ptvr
