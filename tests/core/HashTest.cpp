// core/Hash.h: the published FNV-1a vectors, and the word-wise variant's basic contract.
#include "core/Hash.h"

#include <string>

#include <gtest/gtest.h>

namespace ptvr {
namespace {

TEST(HashTest, Fnv1aMatchesPublishedVectors) {
  // The FNV-1a 64 test vectors of Fowler, Noll and Vo.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(HashTest, WordHashIsByteWiseFnv1aBelowOneWord) {
  // Fewer than 8 bytes take only the byte-wise tail: the published hash.
  const std::string s = "foobar";
  EXPECT_EQ(fnv1aWords64(s.data(), s.size()), fnv1a64(s));
}

TEST(HashTest, WordHashSeesEveryByte) {
  std::string a(37, 'x');
  const std::uint64_t h = fnv1aWords64(a.data(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::string b = a;
    b[i] = 'y';
    EXPECT_NE(fnv1aWords64(b.data(), b.size()), h) << "byte " << i;
  }
  // Seeding chains: hashing in two parts is hashing the whole at a word boundary.
  EXPECT_EQ(fnv1aWords64(a.data() + 16, a.size() - 16, fnv1aWords64(a.data(), 16)), h);
}

}  // namespace
}  // namespace ptvr
