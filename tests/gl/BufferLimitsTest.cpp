// gl/BufferLimits.h: a mesh too large for the GPU's buffer limits is an Error naming the
// mesh, the buffer, its size and the limit, decided before any upload (GL-free; the
// limit of Mesa llvmpipe here is 128 MiB per shader storage block).
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/Error.h"
#include "gl/BufferLimits.h"

namespace ptvr {
namespace {

constexpr std::size_t kLlvmpipe = std::size_t(128) << 20;

TEST(BufferLimitsTest, FitsAtAndBelowTheLimit) {
  EXPECT_NO_THROW(checkBufferFits("hapt: m.vtu: tets", kLlvmpipe, kLlvmpipe));
  EXPECT_NO_THROW(checkBufferFits("hapt: m.vtu: tets", 0, kLlvmpipe));
  // An unknown limit (0: the query failed or the context has none) checks nothing.
  EXPECT_NO_THROW(checkBufferFits("hapt: m.vtu: tets", std::size_t(1) << 40, 0));
}

TEST(BufferLimitsTest, TooLargeNamesMeshBufferSizeAndLimit) {
  // 8,388,609 tetrahedra x 16 bytes: one cell over llvmpipe's 128 MiB.
  const std::size_t bytes = bufferBytes(8'388'609, 16);
  try {
    checkBufferFits("hapt: wing.vtu: the tetrahedra buffer (8,388,609 cells x 16 bytes)", bytes, kLlvmpipe);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const char* part : {"hapt: wing.vtu: the tetrahedra buffer", "needs 128 MiB (134217744 bytes)",
                             "at most 128 MiB per buffer", "GL_MAX_SHADER_STORAGE_BLOCK_SIZE = 134217728",
                             "--renderer reference"})
      EXPECT_NE(msg.find(part), std::string::npos) << msg << "\n  lacks: " << part;
  }
}

TEST(BufferLimitsTest, NamedLimitAndSaturatingSize) {
  EXPECT_EQ(bufferBytes(std::numeric_limits<std::size_t>::max() / 2, 16), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(bufferBytes(3, 16), 48u);
  try {
    checkBufferFits("x", 100, 10, "GL_MAX_TEXTURE_BUFFER_SIZE");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("GL_MAX_TEXTURE_BUFFER_SIZE = 10"), std::string::npos) << e.what();
  }
}

TEST(BufferLimitsTest, FormatBytes) {
  EXPECT_EQ(formatBytes(600), "600 bytes");
  EXPECT_EQ(formatBytes(kLlvmpipe), "128 MiB");
  EXPECT_EQ(formatBytes(std::size_t(3) << 29), "1.5 GiB");
  EXPECT_EQ(formatBytes(2048), "2 KiB");
  EXPECT_EQ(formatBytes(2560), "2.5 KiB");
}

}  // namespace
}  // namespace ptvr
