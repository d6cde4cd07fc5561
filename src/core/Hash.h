#pragma once
// FNV-1a (Fowler, Noll, Vo), 64 bit: deterministic across runs, builds and machines.
// Defined once here; the bench keys its reference cache and image hashes on fnv1a64, the
// series scanner its topology check on fnv1aWords64.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace ptvr {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ull;

// The published FNV-1a: one byte per step.
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1aOffset) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= kFnv1aPrime;
  }
  return h;
}

// FNV-1a's step over 64-bit words (the tail byte-wise), with a shift to fold the high bits
// back: not the published hash, but fast enough to run over every time step's topology.
inline std::uint64_t fnv1aWords64(const void* data, std::size_t size, std::uint64_t h = kFnv1aOffset) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * kFnv1aPrime;
    h ^= h >> 29;
  }
  for (; i < size; ++i) h = (h ^ p[i]) * kFnv1aPrime;
  return h;
}

}  // namespace ptvr
