#pragma once
// Text-to-value parsers for option values ("x,y,z", "lo,hi", "W,H"); each throws Error
// naming `option` and the text at fault. finiteNumber is the one number reader under them
// and under the --iso/--light text and the viewer's scripts.
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <glm/vec3.hpp>

namespace ptvr::scene {

// `text`, less surrounding white space, read whole as a finite number (std::stod's
// syntax); nothing when it is empty, has anything after the number, or is NaN or infinite.
std::optional<double> finiteNumber(std::string_view text);

// "x,y,z" -> vector; throws Error naming `option`.
glm::dvec3 parseVec3(const std::string& option, const std::string& text);
std::pair<double, double> parsePair(const std::string& option, const std::string& text);
std::pair<int, int> parseSize(const std::string& option, const std::string& text);

// "r,g,b" in [0,1]; Error names --background.
glm::dvec3 parseBackground(const std::string& text);

}  // namespace ptvr::scene
