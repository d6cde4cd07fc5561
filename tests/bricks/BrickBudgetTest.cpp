// bricks/BrickBudget.h: sizes as people write them, and errors that name the option.
#include <gtest/gtest.h>

#include "bricks/BrickBudget.h"
#include "../common/ErrorChecks.h"

namespace ptvr::bricks {
namespace {

TEST(BrickBudget, SizesReadAsPowersOf1024) {
  EXPECT_EQ(parseByteSize("--gpu-memory", "4096"), 4096u);
  EXPECT_EQ(parseByteSize("--gpu-memory", "64K"), 64u * 1024);
  EXPECT_EQ(parseByteSize("--gpu-memory", "256M"), 256u * 1024 * 1024);
  EXPECT_EQ(parseByteSize("--gpu-memory", "256MiB"), 256u * 1024 * 1024);
  EXPECT_EQ(parseByteSize("--gpu-memory", "1.5g"), std::size_t(1.5 * 1024 * 1024 * 1024));
  EXPECT_EQ(parseByteSize("--gpu-memory", "2GB"), 2ull * 1024 * 1024 * 1024);
}

TEST(BrickBudget, BadSizesAndBudgetsNameTheOption) {
  test::expectError([] { (void)parseByteSize("--gpu-memory", "lots"); }, {"--gpu-memory", "'lots' is not a size"});
  test::expectError([] { (void)parseByteSize("--gpu-memory", "3X"); }, {"--gpu-memory", "unknown unit 'X'"});
  test::expectError([] { (void)parseByteSize("--gpu-memory", "0M"); }, {"--gpu-memory", "zero bytes"});
  test::expectError([] { (void)makeBudget({std::size_t(0), std::nullopt}); }, {"--brick-cells", "not 0"});
  test::expectError([] { (void)makeBudget({std::size_t(5), std::string("1M")}); }, {"--brick-cells", "--gpu-memory"});
  test::expectError([] { (void)makeBudget({std::nullopt, std::string("20")}); }, {"--gpu-memory", "less than two cells"});
}

TEST(BrickBudget, GpuMemoryCountsCellsAndVertices) {
  // 2K resident: bricks of at most 1K
  const Budget b = makeBudget({std::nullopt, std::string("2K")});
  EXPECT_DOUBLE_EQ(b.resident, 2048);
  EXPECT_TRUE(b.fits(20, 25));  // 20·20 + 25·24 = 1000 bytes
  EXPECT_FALSE(b.fits(20, 27));
  const Budget cells = makeBudget({std::size_t(10), std::nullopt});
  EXPECT_TRUE(cells.fits(10, 1000000));
  EXPECT_FALSE(cells.fits(11, 4));
  EXPECT_TRUE(makeBudget({}).fits(1u << 30, 1u << 30));
}

TEST(BrickBudget, AMeshThatFitsTheResidentBytesIsOneBrick) {
  const Budget b = makeBudget({std::nullopt, std::string("2K")});
  EXPECT_TRUE(b.forMesh(40, 50).unlimited());    // 40·20 + 50·24 = 2000 bytes ≤ 2048
  EXPECT_FALSE(b.forMesh(40, 55).unlimited());   // 2120 bytes: cut into bricks of 1K
  EXPECT_DOUBLE_EQ(b.forMesh(40, 55).limit, 1024);
  const Budget cells = makeBudget({std::size_t(10), std::nullopt});
  EXPECT_FALSE(cells.forMesh(11, 4).fits(11, 4));  // --brick-cells cuts whatever the size
}

}  // namespace
}  // namespace ptvr::bricks
