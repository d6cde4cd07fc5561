#pragma once
// Running out of memory, said as a user can act on it: the peak resident set the process
// had reached and the limits set on it (ulimit -d, -v). One wording for the CLI, the MPI
// ranks' agreed errors, the readers and Embree.
#include <string>

namespace ptvr {

// The process's peak resident set so far (getrusage ru_maxrss), MiB.
double peakResidentMiB();

// "out of memory[ while `during`] (peak resident N MiB[, ulimit ...])": for a bad_alloc.
std::string outOfMemoryMessage(const std::string& during = {});

}  // namespace ptvr
