#include "core/TransferFunction.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "ptvr_presets.h"

namespace ptvr {

namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

bool finite3(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// --- colour spaces, with the constants of vtkMath (sRGB, D65 white) ------------------

glm::dvec3 rgbToXyz(glm::dvec3 c) {
  for (int k = 0; k < 3; ++k)
    c[k] = c[k] > 0.04045 ? std::pow((c[k] + 0.055) / 1.055, 2.4) : c[k] / 12.92;
  return {c.r * 0.4124 + c.g * 0.3576 + c.b * 0.1805, c.r * 0.2126 + c.g * 0.7152 + c.b * 0.0722,
          c.r * 0.0193 + c.g * 0.1192 + c.b * 0.9505};
}

glm::dvec3 xyzToRgb(const glm::dvec3& x) {
  glm::dvec3 c{x[0] * 3.2406 + x[1] * -1.5372 + x[2] * -0.4986,
               x[0] * -0.9689 + x[1] * 1.8758 + x[2] * 0.0415,
               x[0] * 0.0557 + x[1] * -0.2040 + x[2] * 1.0570};
  for (int k = 0; k < 3; ++k)
    c[k] = c[k] > 0.0031308 ? 1.055 * std::pow(c[k], 1.0 / 2.4) - 0.055 : 12.92 * c[k];
  // Out of gamut: like vtkMath::XYZToRGB, scale down the brightest and clip negatives.
  const double m = std::max({c.r, c.g, c.b});
  if (m > 1.0) c /= m;
  return glm::max(c, glm::dvec3(0.0));
}

constexpr glm::dvec3 kWhite{0.9505, 1.000, 1.089};

glm::dvec3 xyzToLab(const glm::dvec3& x) {
  glm::dvec3 v = x / kWhite;
  for (int k = 0; k < 3; ++k)
    v[k] = v[k] > 0.008856 ? std::cbrt(v[k]) : 7.787 * v[k] + 16.0 / 116.0;
  return {116.0 * v.y - 16.0, 500.0 * (v.x - v.y), 200.0 * (v.y - v.z)};
}

glm::dvec3 labToXyz(const glm::dvec3& lab) {
  const double y = (lab.x + 16.0) / 116.0;
  glm::dvec3 v{lab.y / 500.0 + y, y, y - lab.z / 200.0};
  for (int k = 0; k < 3; ++k) {
    const double cube = v[k] * v[k] * v[k];
    v[k] = cube > 0.008856 ? cube : (v[k] - 16.0 / 116.0) / 7.787;
  }
  return v * kWhite;
}

glm::dvec3 rgbToLab(const glm::dvec3& c) { return xyzToLab(rgbToXyz(c)); }
glm::dvec3 labToRgb(const glm::dvec3& lab) { return xyzToRgb(labToXyz(lab)); }

glm::dvec3 rgbToHsv(const glm::dvec3& c) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  const double s = mx > 0 ? (mx - mn) / mx : 0.0;
  double h = 0;
  if (s > 0) {
    const double d = mx - mn;
    if (c.r == mx)
      h = (c.g - c.b) / d / 6.0;
    else if (c.g == mx)
      h = 1.0 / 3.0 + (c.b - c.r) / d / 6.0;
    else
      h = 2.0 / 3.0 + (c.r - c.g) / d / 6.0;
    if (h < 0) h += 1.0;
  }
  return {h, s, mx};
}

glm::dvec3 hsvToRgb(const glm::dvec3& hsv) {
  const double h = hsv.x, s = hsv.y, v = hsv.z;
  constexpr double k6 = 1.0 / 6.0, k3 = 1.0 / 3.0, k23 = 2.0 / 3.0, k56 = 5.0 / 6.0;
  glm::dvec3 c;
  if (h > k6 && h <= k3)
    c = {(k3 - h) / k6, 1, 0};
  else if (h > k3 && h <= 0.5)
    c = {0, 1, (h - k3) / k6};
  else if (h > 0.5 && h <= k23)
    c = {0, (k23 - h) / k6, 1};
  else if (h > k23 && h <= k56)
    c = {(h - k23) / k6, 0, 1};
  else if (h > k56 && h <= 1.0)
    c = {1, 0, (1.0 - h) / k6};
  else
    c = {1, h / k6, 0};
  return (s * c + (1.0 - s)) * v;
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

double angleDiff(double a, double b) {
  constexpr double pi = std::numbers::pi;
  double d = std::abs(a - b);
  while (d >= 2 * pi) d -= 2 * pi;
  return d > pi ? 2 * pi - d : d;
}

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
  return labToRgb(mshToLab((1 - t) * m1 + t * m2));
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

TransferFunction::ColorSpace parseColorSpace(const std::string& name, const std::string& where) {
  std::string s = name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  using CS = TransferFunction::ColorSpace;
  if (s == "rgb") return CS::RGB;
  if (s == "hsv") return CS::HSV;
  if (s == "lab" || s == "cielab") return CS::Lab;
  if (s == "diverging") return CS::Diverging;
  if (s == "step") return CS::Step;
  throw Error(where + ": ColorSpace '" + name +
              "' is not supported; use one of RGB, HSV, Lab (CIELAB), Diverging, Step");
}

std::vector<double> numbers(const nlohmann::json& obj, const char* key, const std::string& where) {
  const auto& a = obj.at(key);
  if (!a.is_array()) throw Error(where + ": " + key + " is not a list of numbers");
  std::vector<double> v;
  v.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number())
      throw Error(where + ": " + key + " entry " + std::to_string(i) + " is not a number");
    v.push_back(a[i].get<double>());
    if (!std::isfinite(v.back()))
      throw Error(where + ": " + key + " entry " + std::to_string(i) + " is not finite");
  }
  if (v.size() % 4 != 0)
    throw Error(where + ": " + key + " has " + std::to_string(v.size()) +
                " numbers, not a multiple of 4");
  if (v.empty()) throw Error(where + ": " + key + " is empty");
  for (std::size_t i = 4; i < v.size(); i += 4)
    if (v[i] < v[i - 4])
      throw Error(where + ": " + key + " node " + std::to_string(i / 4) + " has x = " + num(v[i]) +
                  ", below the previous node's " + num(v[i - 4]) + " (x must not decrease)");
  return v;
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
    case ColorSpace::HSV: {
      glm::dvec3 h1 = rgbToHsv(a), h2 = rgbToHsv(b);
      // Hue takes the short way round the circle (VTK's HSVWrap, on by default).
      if (std::abs(h1.x - h2.x) > 0.5) {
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
    if (n.opacity < 0) throw Error(at + " has opacity " + num(n.opacity) + " (must be ≥ 0)");
    for (int k = 0; k < 3; ++k)
      if (n.rgb[k] < 0 || n.rgb[k] > 1)
        throw Error(at + " has colour (" + num(n.rgb.r) + ", " + num(n.rgb.g) + ", " +
                    num(n.rgb.b) + ") outside [0,1]");
  }
  std::stable_sort(nodes_.begin(), nodes_.end(),
                   [](const Node& a, const Node& b) { return a.x < b.x; });
  setUnitDistance(unitDistance);
}

void TransferFunction::setUnitDistance(double d) {
  if (!(d > 0) || !std::isfinite(d))
    throw Error("TransferFunction: unit distance " + num(d) + " must be positive and finite");
  unitDistance_ = d;
}

double TransferFunction::lo() const { return nodes_.empty() ? 0.0 : nodes_.front().x; }
double TransferFunction::hi() const { return nodes_.empty() ? 0.0 : nodes_.back().x; }

void TransferFunction::rescale(double newLo, double newHi) {
  if (!std::isfinite(newLo) || !std::isfinite(newHi) || newLo > newHi)
    throw Error("TransferFunction::rescale: [" + num(newLo) + ", " + num(newHi) +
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

// --- ParaView presets ---------------------------------------------------------------------

TransferFunction TransferFunction::fromParaViewJsonText(const std::string& text,
                                                        const std::string& source,
                                                        const std::string& presetName) {
  const std::string where = "TransferFunction: " + source;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(where + ": not valid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number that overflows a double
    throw Error(where + ": not valid JSON: " + e.what());
  }
  // ParaView exports a list of presets; a single object is accepted too.
  const nlohmann::json* preset = nullptr;
  if (doc.is_object()) {
    preset = &doc;
  } else if (doc.is_array()) {
    if (doc.empty()) throw Error(where + ": the preset list is empty");
    std::string names;
    for (std::size_t i = 0; i < doc.size(); ++i) {
      if (!doc[i].is_object())
        throw Error(where + ": preset list entry " + std::to_string(i) + " is not an object");
      const std::string n = doc[i].contains("Name") && doc[i]["Name"].is_string()
                                ? doc[i]["Name"].get<std::string>()
                                : std::string();
      if (!preset && (presetName.empty() || n == presetName)) preset = &doc[i];
      names += (names.empty() ? "'" : ", '") + n + "'";
    }
    if (!preset) throw Error(where + ": no preset Name '" + presetName + "'; the file has " + names);
  } else {
    throw Error(where + ": expected a preset object or a list of them");
  }
  const nlohmann::json& p = *preset;
  if (!p.contains("RGBPoints")) {
    if (p.contains("IndexedColors"))
      throw Error(where + ": RGBPoints missing (categorical IndexedColors presets are not supported)");
    throw Error(where + ": RGBPoints missing");
  }
  const std::vector<double> rgbPoints = numbers(p, "RGBPoints", where);
  ColorSpace space = ColorSpace::RGB;
  if (p.contains("ColorSpace")) {
    if (!p["ColorSpace"].is_string()) throw Error(where + ": ColorSpace is not a string");
    space = parseColorSpace(p["ColorSpace"].get<std::string>(), where);
  }
  std::vector<Sample<glm::dvec3>> colour;
  for (std::size_t i = 0; i < rgbPoints.size(); i += 4) {
    const glm::dvec3 c{rgbPoints[i + 1], rgbPoints[i + 2], rgbPoints[i + 3]};
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || c[k] > 1)
        throw Error(where + ": RGBPoints node " + std::to_string(i / 4) + " has colour (" +
                    num(c.r) + ", " + num(c.g) + ", " + num(c.b) + ") outside [0,1]");
    colour.push_back({rgbPoints[i], c});
  }
  std::vector<double> points;
  if (p.contains("Points")) {
    points = numbers(p, "Points", where);
  } else {
    // ParaView's default opacity: a ramp from 0 to 1 over the colour range.
    points = {colour.front().x, 0.0, 0.5, 0.0, colour.back().x, 1.0, 0.5, 0.0};
  }
  for (std::size_t i = 0; i < points.size(); i += 4) {
    const std::string node = "Points node " + std::to_string(i / 4);
    if (points[i + 1] < 0)
      throw Error(where + ": " + node + " has opacity " + num(points[i + 1]) + " (must be ≥ 0)");
    if (points[i + 2] < 0 || points[i + 2] > 1)
      throw Error(where + ": " + node + " has midpoint " + num(points[i + 2]) + " outside [0,1]");
    if (points[i + 3] < 0 || points[i + 3] > 1)
      throw Error(where + ": " + node + " has sharpness " + num(points[i + 3]) + " outside [0,1]");
  }

  std::size_t added = 0;
  // Colour: linear in RGB already, or resampled from the colour space's curve.
  std::vector<Sample<glm::dvec3>> rgb{colour.front()};
  for (std::size_t k = 0; k + 1 < colour.size(); ++k) {
    const auto& a = colour[k];
    const auto& b = colour[k + 1];
    if (a.x == b.x || space == ColorSpace::RGB) {
      rgb.push_back(b);
    } else if (space == ColorSpace::Step) {
      rgb.push_back({a.x, b.v});  // a step right at the left node
      rgb.push_back(b);
      ++added;
    } else {
      const std::function<glm::dvec3(double)> f = [&](double t) {
        return interpolateColor(space, a.v, b.v, t);
      };
      resample(f, 0.0, a.v, 1.0, b.v, a.x, b.x, 0, rgb, added);
    }
  }
  // Opacity: linear pieces, two linear pieces meeting at the midpoint, a step at the
  // midpoint, or the resampled Hermite curve on each side of the midpoint.
  std::vector<Sample<double>> alpha{{points[0], points[1]}};
  for (std::size_t i = 0; i + 4 < points.size(); i += 4) {
    const double x1 = points[i], y1 = points[i + 1], mid = points[i + 2], sharp = points[i + 3];
    const double x2 = points[i + 4], y2 = points[i + 5];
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
  if (p.contains("Name") && p["Name"].is_string()) tf.name = p["Name"].get<std::string>();
  return tf;
}

TransferFunction TransferFunction::fromParaViewJson(const std::string& path,
                                                    const std::string& presetName) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("TransferFunction: " + path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return fromParaViewJsonText(text.str(), path, presetName);
}

TransferFunction TransferFunction::load(const std::string& nameOrPath) {
  for (const std::string& key : {nameOrPath, nameOrPath + ".json"}) {
    if (const auto data = ptvr::presets::find(key)) {
      TransferFunction tf = fromParaViewJsonText(std::string(*data), "preset " + key);
      if (tf.name.empty()) tf.name = key.substr(0, key.size() - 5);
      return tf;
    }
  }
  std::ifstream probe(nameOrPath);
  if (!probe) {
    throw Error("TransferFunction::load: '" + nameOrPath + "' is neither a shipped preset (" +
                joinNames(presetNames()) + ") nor a readable file");
  }
  return fromParaViewJson(nameOrPath);
}

bool TransferFunction::isPresetName(const std::string& name) {
  for (const auto& p : presetNames())
    if (name == p || name == p + ".json") return true;
  return false;
}

std::vector<std::string> TransferFunction::presetNames() {
  std::vector<std::string> names;
  for (const auto n : ptvr::presets::names()) {
    std::string s(n);
    if (s.size() > 5 && s.ends_with(".json")) s.resize(s.size() - 5);
    names.push_back(s);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ptvr
