#pragma once
// The mesh on the GPU: positions (vec4 per vertex, float offsets from the mesh origin),
// cells (uvec4 per tetrahedron), the mapped array's scalars (float per vertex) and, for
// lit iso-surfaces, the vertex gradients (vec4 per vertex), each one shader storage
// buffer.
//
// Positions and cells go up once per mesh and array (stages/MeshKey.h). A new time step
// of the same array (PointArray::revision) uploads only the scalars, into the second of
// two scalar buffers: the one the last draw did not read, so the upload need not wait for
// that draw; scalars() is the current one. The gradients go up once per mesh, array and
// revision, and only while a frame asks for them.
//
// Every buffer is checked against the context's limits before anything is uploaded
// (gl/BufferLimits.h): a mesh that does not fit is an Error naming the mesh and the buffer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gl/BufferLimits.h"
#include "gl/Handles.h"
#include "render/FrameStats.h"
#include "stages/MeshKey.h"
#include "stages/StageCache.h"
#include "stages/StageOwner.h"

namespace ptvr {

class MeshUpload {
public:
  explicit MeshUpload(StageOwner owner) : owner_(std::move(owner)) {}

  // Throws Error when the positions or the cells of `mesh` exceed a shader storage block.
  void checkFits(const TetMesh& mesh, const BufferLimits& limits) const;
  // True when update() would upload the whole mesh (a new mesh or array), not just scalars.
  bool stale(const TetMesh& mesh, std::size_t array) const {
    return buffers_.stale(arrayKey(mesh, array));
  }

  // Uploads what changed: the whole mesh for a new mesh or array (checkFits first), else
  // the scalars of a new revision into the other slot, else nothing. Sets the counter
  // "scalar bytes uploaded".
  void update(const TetMesh& mesh, std::size_t array, const BufferLimits& limits,
              FrameStats& stats);

  // The vertex gradients of `array` (TetMesh::vertexGradients), uploaded when `wanted` and
  // they are not those of this mesh, array and revision; `wanted` false keeps whatever is
  // there. Sets the counter "gradient bytes uploaded".
  void updateGradients(const TetMesh& mesh, std::size_t array, bool wanted,
                       const BufferLimits& limits, FrameStats& stats);

  const GLBuffer& positions() const { return buffers_.value().positions; }
  const GLBuffer& cells() const { return buffers_.value().cells; }
  const GLBuffer& scalars() const { return buffers_.value().scalars[slot_]; }
  int scalarSlot() const { return slot_; }
  const GLBuffer& gradients() const { return gradients_; }
  // Storage this stage holds on the GPU, in bytes.
  std::size_t bytes() const;

private:
  struct Buffers {
    GLBuffer positions, cells;
    GLBuffer scalars[2];
  };
  Buffers uploadMesh(const TetMesh& mesh, std::size_t array) const;

  StageOwner owner_;
  StageCache<ArrayKey, Buffers> buffers_;
  int slot_ = 0;                 // which scalars[] holds the current values
  std::uint64_t revision_ = 0;   // the revision that is in scalars[slot_]
  GLBuffer gradients_;
  StageCache<ValuesKey> gradientKey_;  // whose gradients are in gradients_
};

}  // namespace ptvr
