#pragma once
// Whether a mesh's GPU buffers fit the context's limits, checked before anything is
// uploaded, so that a mesh too large for the GPU is an Error naming the mesh, the buffer,
// its size and the limit (and what to do), never a GL error or a crash later.
//
// The limits that bind for ptvr's renderers: every per-vertex and per-cell array is one
// shader storage block, so each must fit GL_MAX_SHADER_STORAGE_BLOCK_SIZE (128 MiB on
// Mesa llvmpipe here, 2 GiB or more on desktop GPUs); a texture buffer holds at most
// GL_MAX_TEXTURE_BUFFER_SIZE texels.
//
// The checks are GL-free (unit-tested with made-up limits); queryBufferLimits() reads the
// limits from the current context (BufferLimits.cpp, part of ptvr_gl).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "core/Error.h"

namespace ptvr {

struct BufferLimits {
  std::size_t maxShaderStorageBlockSize = 0;  // bytes (GL_MAX_SHADER_STORAGE_BLOCK_SIZE)
  std::size_t maxTextureBufferSize = 0;       // texels (GL_MAX_TEXTURE_BUFFER_SIZE)
  std::size_t maxUniformBlockSize = 0;        // bytes (GL_MAX_UNIFORM_BLOCK_SIZE)
};

// The limits of the current GL context (call with a context current and GL loaded).
BufferLimits queryBufferLimits();

// count * elementSize, saturating at SIZE_MAX instead of wrapping (a hostile count must
// not make a huge buffer look small).
inline std::size_t bufferBytes(std::size_t count, std::size_t elementSize) {
  if (elementSize != 0 && count > std::numeric_limits<std::size_t>::max() / elementSize)
    return std::numeric_limits<std::size_t>::max();
  return count * elementSize;
}

// "128 MiB", "1.5 GiB", "600 bytes": sizes in messages are read by people.
inline std::string formatBytes(std::size_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = double(bytes) / 1024.0;
  int u = 0;
  while (v >= 1024.0 && u < 5) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 && v != double(std::size_t(v)) ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buf;
}

// Throws Error when `bytes` exceeds `limit`:
//   "<what> needs 160 MiB (167772160 bytes), but this GL context allows at most 128 MiB
//    per buffer (GL_MAX_SHADER_STORAGE_BLOCK_SIZE = 134217728); ..."
// `what` names the mesh and the buffer, e.g. "hapt: wing.vtu: the tetrahedra buffer
// (10,000,000 cells x 16 bytes)". A limit of 0 means unknown: nothing is checked.
// `advice` says what to do instead (the default names the reference renderer).
inline void checkBufferFits(const std::string& what, std::size_t bytes, std::size_t limit,
                            const char* limitName = "GL_MAX_SHADER_STORAGE_BLOCK_SIZE",
                            const char* advice = "render a smaller mesh (or a part of it), use --renderer "
                                                 "reference (CPU, no buffer limit), or a GPU driver with larger "
                                                 "limits") {
  if (limit == 0 || bytes <= limit) return;
  throw Error(what + " needs " + formatBytes(bytes) + " (" + std::to_string(bytes) +
              " bytes), but this GL context allows at most " + formatBytes(limit) +
              " per buffer (" + limitName + " = " + std::to_string(limit) + "); " + advice);
}

}  // namespace ptvr
