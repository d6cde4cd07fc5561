#include "core/TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/Ciede2000.h"
#include "core/ColorConversion.h"
#include "core/Error.h"
#include "core/NumberText.h"

namespace ptvr {

namespace {

using color::hsvToRgb;
using color::labToRgb;
using color::rgbToHsv;
using color::rgbToLab;

bool finite3(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Moreland's Msh: magnitude, saturation (angle from the L axis), hue (angle in a-b).
glm::dvec3 labToMsh(const glm::dvec3& lab) {
  const double m = glm::length(lab);
  const double s = m > 0.001 ? std::acos(lab.x / m) : 0.0;
  const double h = s > 0.001 ? std::atan2(lab.z, lab.y) : 0.0;
  return {m, s, h};
}

glm::dvec3 mshToLab(const glm::dvec3& msh) {
  return {msh.x * std::cos(msh.y), msh.x * std::sin(msh.y) * std::cos(msh.z),
          msh.x * std::sin(msh.y) * std::sin(msh.z)};
}

// a - b brought into [-π, π] (vtkColorTransferFunction's signed angle difference).
double signedAngleDiff(double a, double b) {
  constexpr double pi = std::numbers::pi;
  double d = a - b;
  if (d >= 0) {
    while (d >= 2 * pi) d -= 2 * pi;
    if (d > pi) d = 2 * pi - d;
  } else {
    while (d <= -2 * pi) d += 2 * pi;
    if (d < -pi) d += 2 * pi;
  }
  return d;
}
double angleDiff(double a, double b) { return std::abs(signedAngleDiff(a, b)); }

// The hue an unsaturated end takes so that the perceptual change stays even
// (Moreland 2009, section 6, "adjusting the hue").
double adjustHue(const glm::dvec3& msh, double unsatM) {
  if (msh.x >= unsatM - 0.1) return msh.z;
  const double spin = msh.y * std::sqrt(unsatM * unsatM - msh.x * msh.x) / (msh.x * std::sin(msh.y));
  return msh.z > -0.3 * std::numbers::pi ? msh.z + spin : msh.z - spin;
}

glm::dvec3 diverging(const glm::dvec3& a, const glm::dvec3& b, double t) {
  glm::dvec3 m1 = labToMsh(rgbToLab(a)), m2 = labToMsh(rgbToLab(b));
  // Distinct saturated ends get white (M = max(88, M1, M2), s = 0) in the middle.
  if (m1.y > 0.05 && m2.y > 0.05 && angleDiff(m1.z, m2.z) > 0.33 * std::numbers::pi) {
    const double mid = std::max({m1.x, m2.x, 88.0});
    if (t < 0.5) {
      m2 = {mid, 0, 0};
      t = 2 * t;
    } else {
      m1 = {mid, 0, 0};
      t = 2 * t - 1;
    }
  }
  if (m1.y < 0.05 && m2.y > 0.05)
    m1.z = adjustHue(m2, m1.x);
  else if (m2.y < 0.05 && m1.y > 0.05)
    m2.z = adjustHue(m1, m2.x);
  // The hue turns the short way, by the signed angle from m1's to m2's.
  glm::dvec3 m = (1 - t) * m1 + t * m2;
  m.z = m1.z + t * signedAngleDiff(m2.z, m1.z);
  return labToRgb(mshToLab(m));
}

// --- piecewise-linear channels ---------------------------------------------------------

template <class V>
struct Sample {
  double x;
  V v;
};

// Value at x of a piecewise-linear list sorted by x (equal x = a step): the right limit
// (the last node at x wins) or the left limit (the first).
template <class V>
V valueAt(const std::vector<Sample<V>>& s, double x, bool rightLimit) {
  auto less = [](double a, const Sample<V>& b) { return a < b.x; };
  auto lessB = [](const Sample<V>& a, double b) { return a.x < b; };
  const auto it = rightLimit ? std::upper_bound(s.begin(), s.end(), x, less)
                             : std::lower_bound(s.begin(), s.end(), x, lessB);
  if (it == s.begin()) return s.front().v;
  if (it == s.end()) return s.back().v;
  const auto& a = *(it - 1);
  const auto& b = *it;
  // On a node, its own value: interpolating with t = 1 could round differently and
  // make a spurious step in the merged list.
  if (rightLimit && a.x == x) return a.v;
  if (!rightLimit && b.x == x) return b.v;
  const double t = (x - a.x) / (b.x - a.x);
  return a.v + t * (b.v - a.v);
}

template <class V>
double deviation(const V& a, const V& b) {
  if constexpr (std::is_same_v<V, double>)
    return std::abs(a - b);
  else
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

// Appends samples of f on (t0, t1] (fractions of a piece) so that the chord between
// consecutive samples stays within the tolerance of f; the interior samples added are
// counted in `added`. The check uses 16 interior points per chord against 90% of the
// tolerance, so the true maximum between them stays below it for smooth pieces.
template <class V>
void resample(const std::function<V(double)>& f, double t0, const V& f0, double t1, const V& f1,
              double x0, double x1, int depth, std::vector<Sample<V>>& out, std::size_t& added) {
  constexpr int kChecks = 16;
  double err = 0;
  for (int k = 1; k <= kChecks && depth < 30; ++k) {
    const double u = double(k) / (kChecks + 1);
    err = std::max(err, deviation(f(t0 + u * (t1 - t0)), f0 + u * (f1 - f0)));
  }
  if (err >= 0.9 * TransferFunction::kResampleTolerance) {
    const double tm = 0.5 * (t0 + t1);
    const V fm = f(tm);
    resample(f, t0, f0, tm, fm, x0, x1, depth + 1, out, added);
    resample(f, tm, fm, t1, f1, x0, x1, depth + 1, out, added);
    return;
  }
  if (t1 < 1.0) ++added;
  out.push_back({t1 >= 1.0 ? x1 : x0 + t1 * (x1 - x0), f1});
}

}  // namespace

// --- exact curves ---------------------------------------------------------------------

glm::dvec3 TransferFunction::interpolateColor(ColorSpace space, const glm::dvec3& a,
                                              const glm::dvec3& b, double t) {
  switch (space) {
    case ColorSpace::RGB:
      return a + t * (b - a);
    case ColorSpace::Step:
      return t > 0 ? b : a;  // VTK's Step: the right node's colour inside the piece
    case ColorSpace::Lab:
      return glm::clamp(labToRgb(glm::mix(rgbToLab(a), rgbToLab(b), t)), 0.0, 1.0);
    case ColorSpace::HSV:
    case ColorSpace::HSVWrap: {
      glm::dvec3 h1 = rgbToHsv(a), h2 = rgbToHsv(b);
      // HSVWrap: the hue takes the short way round the circle.
      if (space == ColorSpace::HSVWrap && std::abs(h1.x - h2.x) > 0.5) {
        if (h1.x > h2.x)
          h1.x -= 1.0;
        else
          h2.x -= 1.0;
      }
      glm::dvec3 h = glm::mix(h1, h2, t);
      if (h.x < 0) h.x += 1.0;
      return glm::clamp(hsvToRgb(h), 0.0, 1.0);
    }
    case ColorSpace::Diverging:
      return glm::clamp(diverging(a, b, t), 0.0, 1.0);
    case ColorSpace::CIEDE2000:
      return ciede2000::ColorPath(a, b).at(t);
  }
  return a;
}

double TransferFunction::shapeOpacity(double y1, double y2, double midpoint, double sharpness,
                                      double t) {
  // vtkPiecewiseFunction: the midpoint (kept off the ends) is where the value is
  // halfway; sharpness 0 is linear on both sides of it, 1 a step, in between a Hermite
  // curve with the slope flattened by (1 - sharpness) and compressed towards the
  // midpoint by the exponent 1 + 10·sharpness.
  const double m = std::clamp(midpoint, 0.00001, 0.99999);
  double s = t < m ? 0.5 * t / m : 0.5 + 0.5 * (t - m) / (1.0 - m);
  if (sharpness > 0.99) return s < 0.5 ? y1 : y2;
  if (sharpness < 0.01) return (1 - s) * y1 + s * y2;
  if (s < 0.5)
    s = 0.5 * std::pow(2 * s, 1.0 + 10 * sharpness);
  else if (s > 0.5)
    s = 1.0 - 0.5 * std::pow(2 * (1.0 - s), 1.0 + 10 * sharpness);
  const double ss = s * s, sss = ss * s;
  const double h1 = 2 * sss - 3 * ss + 1, h2 = -2 * sss + 3 * ss, h3 = sss - 2 * ss + s,
               h4 = sss - ss;
  const double slope = (1.0 - sharpness) * (y2 - y1);
  return std::max(0.0, h1 * y1 + h2 * y2 + h3 * slope + h4 * slope);
}

// --- construction -----------------------------------------------------------------------

TransferFunction::TransferFunction(std::vector<Node> nodes, double unitDistance)
    : nodes_(std::move(nodes)) {
  if (nodes_.empty()) throw Error("TransferFunction: no nodes (at least one is needed)");
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const std::string at = "TransferFunction: node " + std::to_string(i);
    if (!std::isfinite(n.x) || !finite3(n.rgb) || !std::isfinite(n.opacity))
      throw Error(at + " has a value that is not finite");
    if (n.opacity < 0) throw Error(at + " has opacity " + messageNumber(n.opacity) + " (must be ≥ 0)");
    for (int k = 0; k < 3; ++k)
      if (n.rgb[k] < 0 || n.rgb[k] > 1)
        throw Error(at + " has colour (" + messageNumber(n.rgb.r) + ", " + messageNumber(n.rgb.g) + ", " +
                    messageNumber(n.rgb.b) + ") outside [0,1]");
  }
  std::stable_sort(nodes_.begin(), nodes_.end(),
                   [](const Node& a, const Node& b) { return a.x < b.x; });
  setUnitDistance(unitDistance);
}

void TransferFunction::setUnitDistance(double d) {
  if (!(d > 0) || !std::isfinite(d))
    throw Error("TransferFunction: unit distance " + messageNumber(d) + " must be positive and finite");
  unitDistance_ = d;
}

double TransferFunction::lo() const { return nodes_.empty() ? 0.0 : nodes_.front().x; }
double TransferFunction::hi() const { return nodes_.empty() ? 0.0 : nodes_.back().x; }

void TransferFunction::rescale(double newLo, double newHi) {
  if (!std::isfinite(newLo) || !std::isfinite(newHi) || newLo > newHi)
    throw Error("TransferFunction::rescale: [" + messageNumber(newLo) + ", " + messageNumber(newHi) +
                "] is not a finite range with lo ≤ hi");
  if (nodes_.empty()) return;
  const double oldLo = lo(), oldHi = hi();
  if (oldLo == oldHi) {
    for (auto& n : nodes_) n.x = 0.5 * (newLo + newHi);
    return;
  }
  const double scale = (newHi - newLo) / (oldHi - oldLo);
  // Ranges near the double limit (a hostile file's ±1e308) overflow the differences:
  // interpolate with halves there instead, so no node becomes inf - inf = NaN.
  const bool huge = !std::isfinite(newHi - newLo) || !std::isfinite(oldHi - oldLo);
  for (auto& n : nodes_) {
    double x = newLo + (n.x - oldLo) * scale;
    if (huge) {
      const double t = (0.5 * n.x - 0.5 * oldLo) / (0.5 * oldHi - 0.5 * oldLo);
      x = newLo * (1.0 - t) + newHi * t;
    }
    // The ends land exactly on the new ends; the clamp keeps rounding inside them.
    n.x = n.x == oldLo ? newLo : n.x == oldHi ? newHi : std::clamp(x, newLo, newHi);
  }
}

glm::dvec4 TransferFunction::evaluate(double s) const {
  if (nodes_.empty()) return glm::dvec4(0.0);
  const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), s,
                                   [](double v, const Node& n) { return v < n.x; });
  if (it == nodes_.begin()) return {nodes_.front().rgb, nodes_.front().opacity};
  if (it == nodes_.end()) return {nodes_.back().rgb, nodes_.back().opacity};
  const Node& a = *(it - 1);
  const Node& b = *it;
  const double width = b.x - a.x;
  const double t = std::isfinite(width) ? (s - a.x) / width
                                        : (0.5 * s - 0.5 * a.x) / (0.5 * b.x - 0.5 * a.x);  // |x| near 1e308
  return {a.rgb + t * (b.rgb - a.rgb), a.opacity + t * (b.opacity - a.opacity)};
}

// --- VTK's colour and opacity functions -------------------------------------------------

TransferFunction TransferFunction::fromVtkNodes(ColorSpace space,
                                                const std::vector<ColorNode>& colour,
                                                const std::vector<OpacityNode>& opacity) {
  if (colour.empty() || opacity.empty())
    throw Error("TransferFunction::fromVtkNodes: needs at least one colour and one opacity node");
  std::size_t added = 0;
  // Colour: linear in RGB already, or resampled from the colour space's curve.
  std::vector<Sample<glm::dvec3>> rgb{{colour.front().x, colour.front().rgb}};
  for (std::size_t k = 0; k + 1 < colour.size(); ++k) {
    const Sample<glm::dvec3> a{colour[k].x, colour[k].rgb};
    const Sample<glm::dvec3> b{colour[k + 1].x, colour[k + 1].rgb};
    if (a.x == b.x || space == ColorSpace::RGB) {
      rgb.push_back(b);
    } else if (space == ColorSpace::Step) {
      rgb.push_back({a.x, b.v});  // a step right at the left node
      rgb.push_back(b);
      ++added;
    } else if (space == ColorSpace::CIEDE2000) {
      // One shortest path per piece, between the nodes' grid colours (Ciede2000.h).
      const ciede2000::ColorPath path(a.v, b.v);
      const std::function<glm::dvec3(double)> f = [&](double t) { return path.at(t); };
      if (k == 0) rgb.push_back({a.x, path.at(0.0)});  // the first node's own colour holds below x0
      resample(f, 0.0, path.at(0.0), 1.0, path.at(1.0), a.x, b.x, 0, rgb, added);
    } else {
      const std::function<glm::dvec3(double)> f = [&](double t) {
        return interpolateColor(space, a.v, b.v, t);
      };
      resample(f, 0.0, a.v, 1.0, b.v, a.x, b.x, 0, rgb, added);
    }
  }
  // CIEDE2000 ends on the last node's grid colour; its own colour holds beyond it.
  if (space == ColorSpace::CIEDE2000 && rgb.back().v != colour.back().rgb)
    rgb.push_back({colour.back().x, colour.back().rgb});
  // Opacity: linear pieces, two linear pieces meeting at the midpoint, a step at the
  // midpoint, or the resampled Hermite curve on each side of the midpoint.
  std::vector<Sample<double>> alpha{{opacity.front().x, opacity.front().opacity}};
  for (std::size_t k = 0; k + 1 < opacity.size(); ++k) {
    const double x1 = opacity[k].x, y1 = opacity[k].opacity, mid = opacity[k].midpoint,
                 sharp = opacity[k].sharpness;
    const double x2 = opacity[k + 1].x, y2 = opacity[k + 1].opacity;
    const double m = std::clamp(mid, 0.00001, 0.99999);
    const double xm = x1 + m * (x2 - x1);
    if (x1 == x2 || y1 == y2 || (mid == 0.5 && sharp < 0.01)) {
      // Equal ends: VTK's curve is flat whatever the shape. Linear otherwise.
    } else if (sharp < 0.01) {
      alpha.push_back({xm, 0.5 * (y1 + y2)});
      ++added;
    } else if (sharp > 0.99) {
      alpha.push_back({xm, y1});
      alpha.push_back({xm, y2});
      added += 2;
    } else {
      const std::function<double(double)> f = [&](double t) {
        return shapeOpacity(y1, y2, mid, sharp, t);
      };
      const double half = 0.5 * (y1 + y2);
      resample(f, 0.0, y1, m, half, x1, x2, 0, alpha, added);
      resample(f, m, half, 1.0, y2, x1, x2, 0, alpha, added);  // ends with (x2, y2)
      continue;
    }
    alpha.push_back({x2, y2});
  }

  // One merged list: every breakpoint of either channel, with the other channel
  // evaluated there; a step in either gives two nodes at the same x.
  std::vector<double> xs;
  for (const auto& s : rgb) xs.push_back(s.x);
  for (const auto& s : alpha) xs.push_back(s.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<Node> nodes;
  for (double x : xs) {
    const glm::dvec3 cl = valueAt(rgb, x, false), cr = valueAt(rgb, x, true);
    const double al = valueAt(alpha, x, false), ar = valueAt(alpha, x, true);
    nodes.push_back({x, glm::clamp(cl, 0.0, 1.0), std::max(al, 0.0)});
    if (cl != cr || al != ar) nodes.push_back({x, glm::clamp(cr, 0.0, 1.0), std::max(ar, 0.0)});
  }
  TransferFunction tf(std::move(nodes));
  tf.resampled_ = added;
  return tf;
}

}  // namespace ptvr
