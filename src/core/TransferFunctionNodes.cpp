#include "core/TransferFunctionNodes.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/NumberText.h"

namespace ptvr {

TransferFunction TransferFunctionNodes::build() const {
  TransferFunction tf = TransferFunction::fromVtkNodes(space, colour, opacity);
  tf.name = name;
  return tf;
}

double TransferFunctionNodes::lo() const {
  double v = INFINITY;
  for (const auto& c : colour) v = std::min(v, c.x);
  for (const auto& o : opacity) v = std::min(v, o.x);
  return std::isfinite(v) ? v : 0.0;
}

double TransferFunctionNodes::hi() const {
  double v = -INFINITY;
  for (const auto& c : colour) v = std::max(v, c.x);
  for (const auto& o : opacity) v = std::max(v, o.x);
  return std::isfinite(v) ? v : 0.0;
}

void TransferFunctionNodes::rescale(double newLo, double newHi) {
  if (!std::isfinite(newLo) || !std::isfinite(newHi) || newLo > newHi)
    throw Error("TransferFunctionNodes::rescale: [" + messageNumber(newLo) + ", " + messageNumber(newHi) +
                "] is not a finite range with lo ≤ hi");
  const double oldLo = lo(), oldHi = hi();
  auto map = [&](double x) {
    if (oldLo == oldHi) return 0.5 * (newLo + newHi);
    if (x == oldLo) return newLo;
    if (x == oldHi) return newHi;
    double v = newLo + (x - oldLo) * ((newHi - newLo) / (oldHi - oldLo));
    if (!std::isfinite(newHi - newLo) || !std::isfinite(oldHi - oldLo)) {  // near ±1e308
      const double t = (0.5 * x - 0.5 * oldLo) / (0.5 * oldHi - 0.5 * oldLo);
      v = newLo * (1.0 - t) + newHi * t;
    }
    return std::clamp(v, newLo, newHi);
  };
  for (auto& c : colour) c.x = map(c.x);
  for (auto& o : opacity) o.x = map(o.x);
}

const char* paraViewColorSpaceName(TransferFunction::ColorSpace space) {
  using CS = TransferFunction::ColorSpace;
  switch (space) {
    case CS::RGB: return "RGB";
    case CS::HSV:
    case CS::HSVWrap: return "HSV";
    case CS::Lab: return "Lab";
    case CS::CIEDE2000: return "Lab/CIEDE2000";
    case CS::Diverging: return "Diverging";
    case CS::Step: return "Step";
  }
  return "RGB";
}

}  // namespace ptvr
