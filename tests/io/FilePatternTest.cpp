// io/FilePattern: natural order, printf patterns, numbered siblings and the folder scan.
#include "io/FilePattern.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestFiles.h"

namespace ptvr {
namespace {

using test::errorOf;

TEST(FilePattern, NaturalOrder) {
  std::vector<std::string> names{"t10", "t2", "t1", "t02", "s9"};
  std::sort(names.begin(), names.end(), naturalLess);
  EXPECT_EQ(names, (std::vector<std::string>{"s9", "t1", "t02", "t2", "t10"}));
}

TEST(FilePattern, NumberPatterns) {
  const auto p = parseNumberPattern("out/run_%04d.vtu");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->format(7), "out/run_0007.vtu");
  EXPECT_EQ(parseNumberPattern("a%%_%d.png")->format(12), "a%_12.png");
  EXPECT_FALSE(parseNumberPattern("plain.vtu"));
  EXPECT_NE(errorOf([] { parseNumberPattern("a%d_%d"); }).find("more than one integer conversion"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseNumberPattern("a%s"); }).find("'%s' is none of them"), std::string::npos);
}

TEST(FilePattern, SiblingsOfAPathNumberTheLastRunOfDigits) {
  const auto p = io::siblingPattern("out/run2_0007.vtu");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->prefix, "out/run2_");
  EXPECT_EQ(p->suffix, ".vtu");
  EXPECT_EQ(p->format(12), "out/run2_0012.vtu");
  // No leading zero: no padding, any width.
  const auto q = io::siblingPattern("step7b.vtk");
  ASSERT_TRUE(q);
  EXPECT_EQ(q->prefix, "step");
  EXPECT_EQ(q->suffix, "b.vtk");
  EXPECT_EQ(q->format(123), "step123b.vtk");
  EXPECT_FALSE(io::siblingPattern("out7/plain.vtu"));  // digits in the folder do not count
}

TEST(FilePattern, FindNumberedMatchesIndicesInTheFolder) {
  const auto dir = test::scratchDir();
  for (const char* name : {"a_0000.vtu", "a_0002.vtu", "a_0010.vtu", "a_x.vtu", "b_0001.vtu", "a_0003.vtk"})
    test::writeFile(dir / name, "x");
  const auto pattern = parseNumberPattern((dir / "a_%04d.vtu").string());
  ASSERT_TRUE(pattern);
  const auto found = io::findNumbered(*pattern, "spec");
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found.begin()->first, 0);
  EXPECT_EQ(found.rbegin()->first, 10);
  EXPECT_EQ(found.at(2), (dir / "a_0002.vtu").string());
  const auto none = parseNumberPattern((dir / "nofolder" / "a_%d.vtu").string());
  EXPECT_NE(errorOf([&] { io::findNumbered(*none, "spec"); }).find("Series::open: 'spec': no such folder"),
            std::string::npos);
}

}  // namespace
}  // namespace ptvr
