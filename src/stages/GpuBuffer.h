#pragma once
// The buffers the stages keep on the GPU: immutable storage (glNamedBufferStorage) that
// takes updates (GL_DYNAMIC_STORAGE_BIT), as every per-mesh and per-frame buffer here is
// written whole or in place and never resized.
#include <cstddef>
#include <string>

#include "gl/Handles.h"

namespace ptvr {

// A labelled buffer of `bytes` bytes, filled from `data` (null: contents undefined until
// written). At least 16 bytes are allocated: storage of size 0 is a GL error, and an
// empty mesh or array still binds a buffer.
GLBuffer makeDynamicBuffer(const void* data, std::size_t bytes, const std::string& label);

// Bytes of storage GL holds for `buffer` (0 for no buffer): what `gpu bytes` counts.
std::size_t storageBytes(const GLBuffer& buffer);

}  // namespace ptvr
