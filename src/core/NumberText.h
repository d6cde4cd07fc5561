#pragma once
// A number quoted in a message, as people read it: 10 significant digits (%g style).
#include <sstream>
#include <string>

namespace ptvr {

inline std::string messageNumber(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace ptvr
