#pragma once
// The transfer function in float and the exact integration of one cell segment, as the
// raycast walk's CPU backend does it: the segment is split at every breakpoint between
// its front and back scalar and each piece (linear τ and colour) is integrated with
// partial pre-integration through ppi::segmentWeightsFloat, the C++ that
// shaders/hapt_psi.glsl mirrors operation for operation; the piece loop is hapt.frag's
// (haptCountBelow, haptNodeX, haptPieceValue). Composited front to back. GL-free.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/TransferFunction.h"

namespace ptvr::raycast {

// Front-to-back compositing of premultiplied pieces, transmittance kept as a product.
struct FloatAccumulator {
  glm::vec3 rgb{0.f};
  float transmittance = 1.f;
  std::size_t pieces = 0;

  void add(const glm::vec4& premultiplied) {
    rgb += transmittance * glm::vec3(premultiplied);
    transmittance *= 1.f - premultiplied.a;
  }
  float alpha() const { return 1.f - transmittance; }
};

class FloatTransfer {
public:
  FloatTransfer() = default;
  explicit FloatTransfer(const TransferFunction& tf);
  bool empty() const { return x_.empty(); }
  // Integrates a segment of `length` (world units) whose scalar runs linearly sf → sb.
  void integrate(float length, float sf, float sb, FloatAccumulator& acc) const;

private:
  int countBelow(float s, bool inclusive) const;
  float nodeX(int i) const;
  glm::vec4 pieceValue(int k, float s) const;  // (rgb, τ) on piece k at s

  std::vector<float> x_;
  std::vector<glm::vec4> node_;  // rgb, τ = opacity / unit distance
};

}  // namespace ptvr::raycast
