#include "raycast/FloatTransfer.h"

#include <algorithm>
#include <cmath>

#include "integration/PartialPreintegration.h"

namespace ptvr::raycast {

FloatTransfer::FloatTransfer(const TransferFunction& tf) {
  const double unit = tf.unitDistance();
  for (const auto& n : tf.nodes()) {
    x_.push_back(float(n.x));
    node_.emplace_back(glm::vec3(n.rgb), float(n.opacity / unit));
  }
}

int FloatTransfer::countBelow(float s, bool inclusive) const {
  const auto it = inclusive ? std::upper_bound(x_.begin(), x_.end(), s)
                            : std::lower_bound(x_.begin(), x_.end(), s);
  return int(it - x_.begin());
}

float FloatTransfer::nodeX(int i) const {
  if (i < 0) return -1e38f;
  if (i >= int(x_.size())) return 1e38f;
  return x_[std::size_t(i)];
}

glm::vec4 FloatTransfer::pieceValue(int k, float s) const {
  const int n = int(x_.size());
  if (k < 0) return node_.front();
  if (k >= n - 1) return node_.back();
  const float x0 = x_[std::size_t(k)], x1 = x_[std::size_t(k) + 1];
  const float w = x1 > x0 ? std::clamp((s - x0) / (x1 - x0), 0.f, 1.f) : 0.f;
  const glm::vec4 v0 = node_[std::size_t(k)], v1 = node_[std::size_t(k) + 1];
  return v0 + w * (v1 - v0);
}

void FloatTransfer::integrate(float len, float sf, float sb, FloatAccumulator& acc) const {
  if (!(len > 0.f) || x_.empty()) return;
  const bool ascending = sb > sf;
  const float perScalar = sb != sf ? len / std::abs(sb - sf) : 0.f;
  int k = countBelow(sf, ascending) - 1;  // the piece holding the start, in the direction of travel
  float s0 = sf;
  for (std::size_t guard = 0; guard <= x_.size(); ++guard) {
    const float s1 = ascending ? std::min(sb, nodeX(k + 1)) : std::max(sb, nodeX(k));
    const float pieceLength = sb != sf ? std::abs(s1 - s0) * perScalar : len;
    const glm::vec4 front = pieceValue(k, s0), back = pieceValue(k, s1);
    // A piece with no attenuation at either end adds exactly nothing (α = 0, I = 0).
    if (!(front.a > 0.f) && !(back.a > 0.f)) {
      if (s1 == sb) break;
      s0 = s1;
      k += ascending ? 1 : -1;
      continue;
    }
    const auto w = ppi::segmentWeightsFloat(std::max(front.a, 0.f) * pieceLength,
                                            std::max(back.a, 0.f) * pieceLength);
    acc.add(glm::vec4(glm::vec3(front) * w.oneMinusPsi + glm::vec3(back) * w.psiMinusZeta, w.alpha));
    ++acc.pieces;
    if (s1 == sb) break;
    s0 = s1;
    k += ascending ? 1 : -1;
  }
}

}  // namespace ptvr::raycast
