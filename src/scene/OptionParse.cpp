#include "scene/OptionParse.h"

#include <cctype>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/Error.h"

namespace ptvr::scene {

std::optional<double> finiteNumber(std::string_view text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  if (a == b) return std::nullopt;
  const std::string t(text.substr(a, b - a));
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(t, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

namespace {

std::vector<double> parseNumbers(const std::string& option, const std::string& text,
                                 std::size_t count) {
  std::vector<double> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const std::optional<double> v = finiteNumber(item);
    if (!v)
      throw Error(option + ": '" + text + "' is not a list of " + std::to_string(count) +
                  " finite numbers separated by commas");
    out.push_back(*v);
  }
  if (out.size() != count)
    throw Error(option + ": '" + text + "' has " + std::to_string(out.size()) + " numbers, expected " +
                std::to_string(count));
  return out;
}

}  // namespace

glm::dvec3 parseVec3(const std::string& option, const std::string& text) {
  const auto v = parseNumbers(option, text, 3);
  return {v[0], v[1], v[2]};
}

std::pair<double, double> parsePair(const std::string& option, const std::string& text) {
  const auto v = parseNumbers(option, text, 2);
  return {v[0], v[1]};
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text) {
  std::string t = text;
  for (auto& c : t)
    if (c == 'x' || c == 'X') c = ',';
  const auto v = parseNumbers(option, t, 2);
  for (double d : v)
    if (d < 1 || d > 16384 || d != std::floor(d))
      throw Error(option + ": '" + text + "': width and height must be whole numbers in 1..16384");
  return {int(v[0]), int(v[1])};
}

glm::dvec3 parseBackground(const std::string& text) {
  const auto c = parseVec3("--background", text);
  for (int k = 0; k < 3; ++k)
    if (c[k] < 0 || c[k] > 1) throw Error("--background: '" + text + "': components must lie in [0,1]");
  return c;
}

}  // namespace ptvr::scene
