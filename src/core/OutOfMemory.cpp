#include "core/OutOfMemory.h"

#include <sys/resource.h>

#include <cmath>

namespace ptvr {

double peakResidentMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // Linux: KiB
}

std::string outOfMemoryMessage(const std::string& during) {
  std::string limit;
  rlimit data{}, address{};
  if (getrlimit(RLIMIT_DATA, &data) == 0 && data.rlim_cur != RLIM_INFINITY)
    limit += ", ulimit -d " + std::to_string(data.rlim_cur / 1024) + " KiB";
  if (getrlimit(RLIMIT_AS, &address) == 0 && address.rlim_cur != RLIM_INFINITY)
    limit += ", ulimit -v " + std::to_string(address.rlim_cur / 1024) + " KiB";
  return "out of memory" + (during.empty() ? std::string() : " while " + during) + " (peak resident " +
         std::to_string(long(std::lround(peakResidentMiB()))) + " MiB" + limit + ")";
}

}  // namespace ptvr
