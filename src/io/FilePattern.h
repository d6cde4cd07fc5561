#pragma once
// How a numbered series names its files (io/Series.h): printf patterns ("run_%04d.vtu"),
// the numbered siblings of a file whose name holds digits ("run_0000.vtu"), and the
// natural order in which the arrays an --array glob (core/Glob.h) picks are played.
#include <map>
#include <optional>
#include <string>

namespace ptvr {

// Natural order: runs of digits compare as numbers ("t2" < "t10").
bool naturalLess(const std::string& a, const std::string& b);

// A printf pattern with exactly one integer conversion (%d %i %u, optional flags 0 and
// width, %% for a literal %): the text around it; nullopt when `text` is no pattern.
// Throws Error for a malformed one (two conversions, %s, ...).
struct NumberPattern {
  std::string prefix, suffix;
  int width = 0;
  bool zeroPad = false;
  std::string format(long long index) const;
};
std::optional<NumberPattern> parseNumberPattern(const std::string& text);

namespace io {

// The files of a numbered series: index -> path, matched in the pattern's folder (the
// number may be space- or zero-padded). `spec` names the series in errors ("Series::open:
// '<spec>': no such folder ...").
std::map<long long, std::string> findNumbered(const NumberPattern& pattern, const std::string& spec);

// The pattern of the numbered siblings of `path`: the last run of digits in its stem is
// the number ("out/run_0007.vtu" -> "out/run_" %04d ".vtu"); nullopt without digits.
std::optional<NumberPattern> siblingPattern(const std::string& path);

}  // namespace io
}  // namespace ptvr
