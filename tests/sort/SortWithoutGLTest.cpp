// ptvr_sort alone: a program linking only the GL-free sorter library gets the CPU sorters
// from the registry, and asking for a GL sorter nobody registered is the usual error
// listing the valid names. registerSorter keeps the list alphabetical and replaces an
// entry of the same name (registering twice is harmless).
#include <gtest/gtest.h>

#include <memory>

#include "core/Error.h"
#include "core/TetMesh.h"
#include "sort/SorterRegistry.h"
#include "sort/testing/SyntheticMeshes.h"

namespace ptvr {
namespace {

TEST(SortWithoutGL, OffersTheCpuSorters) {
  EXPECT_EQ(sorterNames(), (std::vector<std::string>{"mpvonc", "radix", "std"}));
  const TetMesh mesh = testing::kuhnGrid(2, 2, 2);
  for (const auto& name : sorterNames()) {
    auto s = createSorter(name);
    EXPECT_FALSE(s->needsGL()) << name;
    EXPECT_FALSE(createGpuResidentSorter(name)->onGpu()) << name;
    s->prepare(mesh);
    EXPECT_EQ(s->sort(SortView{}).order.size(), mesh.cellCount()) << name;
  }
}

TEST(SortWithoutGL, UnregisteredGlSorterIsAnError) {
  try {
    (void)createSorter("bitonic");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--sorter: unknown sorter 'bitonic'; valid: mpvonc, radix, std");
  }
}

// Last in this file: it changes the process-wide registry.
TEST(SortWithoutGL, RegisterKeepsTheListSortedAndReplacesByName) {
  const auto stdEntry = sorterRegistry().back();
  ASSERT_EQ(stdEntry.name, "std");
  SorterEntry aa{"aa", "first", stdEntry.create};
  registerSorter(aa);
  registerSorter({"n", "between", stdEntry.create});
  aa.description = "replaced";
  registerSorter(aa);
  EXPECT_EQ(sorterNames(), (std::vector<std::string>{"aa", "mpvonc", "n", "radix", "std"}));
  EXPECT_EQ(sorterRegistry().front().description, "replaced");
  EXPECT_EQ(createSorter("aa")->name(), "std");
}

}  // namespace
}  // namespace ptvr
