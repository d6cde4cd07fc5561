#pragma once
// Text-to-value parsers for option values ("x,y,z", "lo,hi", "W,H"); each throws Error
// naming `option` and the text at fault.
#include <string>
#include <utility>

#include <glm/vec3.hpp>

namespace ptvr::scene {

// "x,y,z" -> vector; throws Error naming `option`.
glm::dvec3 parseVec3(const std::string& option, const std::string& text);
std::pair<double, double> parsePair(const std::string& option, const std::string& text);
std::pair<int, int> parseSize(const std::string& option, const std::string& text);

// "r,g,b" in [0,1]; Error names --background.
glm::dvec3 parseBackground(const std::string& text);

}  // namespace ptvr::scene
