// StageCache recomputes exactly when the key differs from the one its value came from.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "stages/StageCache.h"

namespace ptvr {
namespace {

struct Key {
  int mesh = 0;
  std::string array;
  bool operator==(const Key&) const = default;
};

TEST(StageCacheTest, RecomputesOnlyWhenTheKeyChanges) {
  StageCache<Key, int> cache;
  int calls = 0;
  auto make = [&] { return ++calls * 10; };
  EXPECT_TRUE(cache.stale({1, "a"}));
  EXPECT_EQ(cache.get({1, "a"}, make), 10);
  EXPECT_EQ(cache.get({1, "a"}, make), 10);
  EXPECT_FALSE(cache.stale({1, "a"}));
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(cache.get({1, "b"}, make), 20);  // any field of the key counts
  EXPECT_EQ(cache.get({2, "b"}, make), 30);
  EXPECT_EQ(cache.get({1, "a"}, make), 40);  // one value is kept, not one per key
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(cache.key(), (Key{1, "a"}));
}

TEST(StageCacheTest, RefreshSaysWhetherItRecomputed) {
  StageCache<int> prepared;  // work whose result lives elsewhere
  int prepares = 0;
  EXPECT_TRUE(prepared.refresh(7, [&] { ++prepares; }));
  EXPECT_FALSE(prepared.refresh(7, [&] { ++prepares; }));
  EXPECT_TRUE(prepared.refresh(8, [&] { ++prepares; }));
  EXPECT_EQ(prepares, 2);
}

TEST(StageCacheTest, AFailedComputationKeepsTheOldValueAndRetries) {
  StageCache<int, std::string> cache;
  cache.get(1, [] { return std::string("one"); });
  EXPECT_THROW(cache.get(2, []() -> std::string { throw std::runtime_error("no"); }),
               std::runtime_error);
  ASSERT_TRUE(cache.has());
  EXPECT_EQ(cache.value(), "one");
  EXPECT_EQ(cache.key(), 1);
  EXPECT_TRUE(cache.stale(2));
  EXPECT_EQ(cache.get(2, [] { return std::string("two"); }), "two");
}

TEST(StageCacheTest, HoldsMoveOnlyValues) {
  StageCache<int, std::unique_ptr<int>> cache;
  const int* first = cache.get(1, [] { return std::make_unique<int>(5); }).get();
  EXPECT_EQ(cache.get(1, [] { return std::make_unique<int>(6); }).get(), first);
  EXPECT_EQ(*cache.get(2, [] { return std::make_unique<int>(6); }), 6);
}

TEST(StageCacheTest, StoreAndReset) {
  StageCache<int, int> cache;
  EXPECT_FALSE(cache.has());
  cache.store(3, 33);  // a value built in place elsewhere
  EXPECT_FALSE(cache.stale(3));
  EXPECT_EQ(cache.get(3, [] { return 0; }), 33);
  cache.reset();
  EXPECT_FALSE(cache.has());
  EXPECT_TRUE(cache.stale(3));
  EXPECT_EQ(cache.get(3, [] { return 4; }), 4);
}

}  // namespace
}  // namespace ptvr
