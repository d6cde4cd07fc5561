#include "core/Ciede2000.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <set>
#include <unordered_map>
#include <utility>

#include <glm/common.hpp>

#include "core/ColorConversion.h"

namespace ptvr::ciede2000 {

namespace {

constexpr int kGrid = 17;  // colours per channel (VTK's COLORSPACE_SIZE)
constexpr int kCells = kGrid * kGrid * kGrid;
constexpr double kPi = std::numbers::pi;

using Position = std::array<int, 3>;

Position position(const glm::dvec3& rgb) {
  return {int(rgb.r * (kGrid - 1) + 0.5), int(rgb.g * (kGrid - 1) + 0.5), int(rgb.b * (kGrid - 1) + 0.5)};
}
glm::dvec3 colour(const Position& p) { return glm::dvec3(p[0], p[1], p[2]) / double(kGrid - 1); }
int index(const Position& p) { return p[0] + kGrid * (p[1] + kGrid * p[2]); }

double hueAngle(double b, double aPrime) {
  if (b == 0.0 && aPrime == 0.0) return 0.0;
  const double h = std::atan2(b, aPrime);
  return h < 0.0 ? h + 2.0 * kPi : h;
}

double pow7Ratio(double c) {
  const double c7 = std::pow(c, 7.0);
  return std::sqrt(c7 / (c7 + std::pow(25.0, 7.0)));
}

// The Lab colour of every grid colour, computed once.
const std::vector<glm::dvec3>& gridLab() {
  static const std::vector<glm::dvec3> lab = [] {
    std::vector<glm::dvec3> v(kCells);
    for (int z = 0; z < kGrid; ++z)
      for (int y = 0; y < kGrid; ++y)
        for (int x = 0; x < kGrid; ++x) v[index({x, y, z})] = color::rgbToLab(colour({x, y, z}));
    return v;
  }();
  return lab;
}

}  // namespace

double deltaE(const glm::dvec3& lab1, const glm::dvec3& lab2) {
  const double c1 = std::hypot(lab1[1], lab1[2]), c2 = std::hypot(lab2[1], lab2[2]);
  const double g = 0.5 * (1.0 - pow7Ratio(0.5 * (c1 + c2)));
  const double a1 = (1.0 + g) * lab1[1], a2 = (1.0 + g) * lab2[1];
  const double cp1 = std::hypot(a1, lab1[2]), cp2 = std::hypot(a2, lab2[2]);
  const double hp1 = hueAngle(lab1[2], a1), hp2 = hueAngle(lab2[2], a2);
  const double product = cp1 * cp2;
  double dh = 0.0;
  if (product != 0.0) {
    dh = hp2 - hp1;
    if (dh < -kPi)
      dh += 2.0 * kPi;
    else if (dh > kPi)
      dh -= 2.0 * kPi;
  }
  const double dL = lab2[0] - lab1[0], dC = cp2 - cp1;
  const double dH = 2.0 * std::sqrt(product) * std::sin(0.5 * dh);
  const double meanL = 0.5 * (lab1[0] + lab2[0]), meanC = 0.5 * (cp1 + cp2);
  const double hueSum = hp1 + hp2;
  double meanH = hueSum;
  if (product != 0.0) {
    if (std::abs(hp1 - hp2) <= kPi)
      meanH = 0.5 * hueSum;
    else
      meanH = 0.5 * (hueSum < 2.0 * kPi ? hueSum + 2.0 * kPi : hueSum - 2.0 * kPi);
  }
  const double deg = kPi / 180.0;
  const double t = 1.0 - 0.17 * std::cos(meanH - 30.0 * deg) + 0.24 * std::cos(2.0 * meanH) +
                   0.32 * std::cos(3.0 * meanH + 6.0 * deg) - 0.20 * std::cos(4.0 * meanH - 63.0 * deg);
  const double dTheta = 30.0 * deg * std::exp(-std::pow((meanH - 275.0 * deg) / (25.0 * deg), 2.0));
  const double rc = 2.0 * pow7Ratio(meanC);
  const double l50 = (meanL - 50.0) * (meanL - 50.0);
  const double sl = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double sc = 1.0 + 0.045 * meanC;
  const double sh = 1.0 + 0.015 * meanC * t;
  const double rt = -std::sin(2.0 * dTheta) * rc;
  const double l = dL / sl, c = dC / sc, h = dH / sh;
  return std::sqrt(l * l + c * c + h * h + rt * c * h);
}

glm::dvec3 snap(const glm::dvec3& rgb) { return colour(position(rgb)); }

namespace {

struct Path {
  std::vector<glm::dvec3> rgb;
  std::vector<double> fraction;
};

// The shortest path from `from` to `to` (grid positions).
Path shortestPath(const Position& from, const Position& to);

// Paths by their ends, shared by every thread: an edit that leaves a piece's grid
// colours alone (dragging an opacity point, moving a colour point) finds its path here
// instead of running Dijkstra again. Bounded: cleared when full.
std::shared_ptr<const Path> cachedPath(const Position& from, const Position& to) {
  static std::mutex mutex;
  static std::unordered_map<long, std::shared_ptr<const Path>> cache;
  constexpr std::size_t kMaxPaths = 4096;
  const long key = long(index(from)) * kCells + index(to);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  auto path = std::make_shared<const Path>(shortestPath(from, to));  // outside the lock
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= kMaxPaths) cache.clear();
  cache.emplace(key, path);
  return path;
}

Path shortestPath(const Position& from, const Position& to) {
  Path out;
  const std::vector<glm::dvec3>& lab = gridLab();
  // Dijkstra backwards from `to`. The queue is ordered by (distance, position) and a
  // node's predecessor changes only for a strictly shorter distance, with neighbours
  // visited z, y, x ascending: ties resolve as in VTK's vtkCIEDE2000.cxx.
  std::vector<double> dist(kCells, std::numeric_limits<double>::infinity());
  std::vector<Position> pred(kCells);
  std::set<std::pair<double, Position>> front;
  dist[index(to)] = 0.0;
  front.insert({0.0, to});
  while (!front.empty()) {
    const auto [d, p] = *front.begin();
    front.erase(front.begin());
    const glm::dvec3& here = lab[index(p)];
    for (int z = std::max(p[2] - 1, 0); z <= std::min(p[2] + 1, kGrid - 1); ++z)
      for (int y = std::max(p[1] - 1, 0); y <= std::min(p[1] + 1, kGrid - 1); ++y)
        for (int x = std::max(p[0] - 1, 0); x <= std::min(p[0] + 1, kGrid - 1); ++x) {
          const Position n{x, y, z};
          if (n == p) continue;
          const int k = index(n);
          const double nd = d + deltaE(here, lab[k]);
          if (nd < dist[k]) {
            front.erase({dist[k], n});
            dist[k] = nd;
            pred[k] = p;
            front.insert({nd, n});
          }
        }
  }
  const double length = dist[index(from)];
  for (Position p = from;; p = pred[index(p)]) {
    out.rgb.push_back(colour(p));
    out.fraction.push_back(length > 0 ? (length - dist[index(p)]) / length : 0.0);
    if (p == to) break;
  }
  return out;
}

}  // namespace

ColorPath::ColorPath(const glm::dvec3& a, const glm::dvec3& b) {
  const auto path = cachedPath(position(a), position(b));
  rgb_ = path->rgb;
  fraction_ = path->fraction;
}

glm::dvec3 ColorPath::at(double t) const {
  if (rgb_.size() == 1 || t <= fraction_.front()) return rgb_.front();
  if (t >= fraction_.back()) return rgb_.back();
  const auto it = std::upper_bound(fraction_.begin(), fraction_.end(), t);
  const std::size_t k = std::size_t(it - fraction_.begin());
  const double u = (t - fraction_[k - 1]) / (fraction_[k] - fraction_[k - 1]);
  return color::labToRgb(glm::mix(color::rgbToLab(rgb_[k - 1]), color::rgbToLab(rgb_[k]), u));
}

}  // namespace ptvr::ciede2000
