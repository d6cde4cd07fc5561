#pragma once
// "--projection cpu": the exact path's projection of each cell (shaders/hapt_cell.glsl's
// setExactCell and haptExactStrip) on the CPU threads, written as the cell records that
// shaders/hapt_cells.vert draws (layout: shaders/hapt_records.glsl, cellRecordStride).
// The classification is ProjectionClass.h's classifyProjection<float>, the code the GLSL
// mirrors; the rest mirrors the GLSL line by line in float. The results agree with the
// compute pass's to a few ulps, not bit for bit (the GPU's inversesqrt, inverse and fused
// multiply-adds round differently): tests/hapt/CellProjectionGLTest.cpp states the bound
// on the images. GL-free.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace ptvr::hapt {

// vec4s per record: 7, 9 with iso-surfaces, 13 with lit ones (hapt_records.glsl).
int cellRecordStride(bool iso, bool normals);

// What the projection reads besides the mesh: the uniforms of hapt_cell.glsl.
struct CpuProjectionView {
  glm::mat4 modelView{1.f};  // mesh-local offsets to eye space
  bool perspective = true;
  float nearClip = 0.f, farClip = 1.f;
  glm::vec2 rayScale{1.f};   // eye-space ray xy per pixel
  bool iso = false;          // write the iso-surfaces' face values
  bool normals = false;      // and the scaled vertex gradients
};

// The mesh as the projection reads it (mesh-local float positions, the mapped scalars,
// the vertex gradients when view.normals).
struct CpuProjectionMesh {
  std::span<const glm::vec3> positions;
  std::span<const std::array<std::uint32_t, 4>> cells;
  std::span<const float> scalars;
  std::span<const glm::vec3> gradients;
};

// Writes the records of the cells order[0 .. order.size()) to `out` (order.size() ×
// cellRecordStride(view.iso, view.normals) vec4s), on OpenMP threads.
void projectCells(const CpuProjectionMesh& mesh, std::span<const std::uint32_t> order,
                  const CpuProjectionView& view, glm::vec4* out);

}  // namespace ptvr::hapt
