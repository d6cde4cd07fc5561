#pragma once
// Projection without a geometry shader ("--projection compute|cpu"): the visible cells,
// in drawing order, are projected into cell records (shaders/hapt_records.glsl) by a
// compute pass (shaders/hapt_project.comp, the geometry stage's own code:
// shaders/hapt_cell.glsl) or on the CPU threads (hapt/CpuProjection.h), and drawn as plain
// triangles, two per cell (shaders/hapt_cells.vert), with the same fragment stage.
//
// The order is walked in chunks of at most HaptConfig::projectionChunkCells cells (fewer when a chunk's
// records would exceed a shader storage block), alternating between two record buffers:
// project chunk k, draw it, project chunk k + 1 into the other buffer, ... The draws come
// in the order's sequence, so blending sees the cells back to front as with one draw.
//
// Images: the compute projection runs the geometry stage's arithmetic, and on llvmpipe
// its images equal the geometry shader's bit for bit (tests/hapt/CellProjectionGLTest.cpp);
// the CPU projection rounds a few ulps differently (CpuProjection.h), and the test
// states its bound.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "gl/BufferLimits.h"
#include "gl/Handles.h"
#include "gl/Program.h"
#include "hapt/CpuProjection.h"
#include "hapt/HaptRenderer.h"
#include "render/FrameStats.h"
#include "stages/StageOwner.h"

namespace ptvr {

class CellProjection {
public:
  explicit CellProjection(StageOwner owner) : owner_(std::move(owner)) {}

  struct Pass {
    HaptProjection path = HaptProjection::Compute;  // Compute or Cpu
    const Program* project = nullptr;  // hapt_project.comp (Compute only), uniforms set
    const Program* cells = nullptr;    // hapt_cells.vert + hapt.frag, uniforms set
    GLuint order = 0;                  // the drawing order (the mesh buffers are bound)
    std::size_t count = 0;             // cells in it
    std::size_t chunkCells = 1;        // HaptConfig::projectionChunkCells
    bool indexed = true;               // HaptConfig::indexedCorners
    // Cpu only: the mesh as the projection reads it, and the view (the uniforms' values).
    hapt::CpuProjectionMesh mesh{};
    hapt::CpuProjectionView view{};
    bool iso = false, normals = false;
  };
  // Projects and draws the pass's cells (blending set up by the caller); returns the
  // seconds spent projecting (the dispatches, or the CPU work with its uploads).
  double draw(const Pass& pass, const GLVertexArray& vao, const BufferLimits& limits);

  // Storage this stage holds on the GPU, in bytes.
  std::size_t bytes() const;

private:
  void reserve(std::size_t chunkCells, int stride);

  StageOwner owner_;
  GLBuffer records_[2];
  GLBuffer indices_;  // 4c + {0, 1, 2, 2, 1, 3} for every cell c of a chunk
  std::size_t chunkCells_ = 0;  // what records_ hold, at stride_ vec4s per cell
  int stride_ = 0;
  std::vector<std::uint32_t> hostOrder_;  // Cpu: the order read back
  std::vector<glm::vec4> hostRecords_;    // Cpu: one chunk's records
};

}  // namespace ptvr
