// libFuzzer entry for one target, chosen at compile time (PTVR_FUZZ_TARGET="off", ...).
#include <cstddef>
#include <cstdint>

#include "FuzzEntries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ptvr::fuzz::Target& target = ptvr::fuzz::target(PTVR_FUZZ_TARGET);
  ptvr::fuzz::runOne(target, std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
