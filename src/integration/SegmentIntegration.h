#pragma once
// The colour and opacity of one ray segment through one tetrahedron, exact for a
// piecewise-linear transfer function: the scalar varies linearly along the segment, so
// between two consecutive transfer-function breakpoints both τ and C are linear in the
// distance and partial pre-integration is exact there. The segment is split at every
// breakpoint strictly between the front and back scalar and the pieces are composited
// front to back (HAPT and PTINT do not split; VTK's ray-caster integrator does).
//
// This is the CPU mirror of the fragment stage of shaders/hapt.frag.
#include "core/TransferFunction.h"
#include "integration/PartialPreintegration.h"

namespace ptvr::ppi {

// How each linear piece is integrated.
enum class Integration {
  PartialPreintegration,  // Moreland & Angel, closed-form Ψ (exact)
  AverageTau,             // α = 1 − exp(−D·(τf + τb)/2), colour = average colour · α
};

// sFront, sBack: the scalar at the segment's front (nearer the eye) and back ends;
// length: the segment's length in world units. Premultiplied result.
SegmentColor integrateSegment(const TransferFunction& tf, double sFront, double sBack,
                              double length,
                              Integration integration = Integration::PartialPreintegration);

// Front-to-back "under": what lies behind `front` seen through it.
inline SegmentColor compositeUnder(const SegmentColor& front, const SegmentColor& back) {
  SegmentColor out;
  out.rgb = front.rgb + (1.0 - front.alpha) * back.rgb;
  out.alpha = front.alpha + (1.0 - front.alpha) * back.alpha;
  return out;
}

}  // namespace ptvr::ppi
