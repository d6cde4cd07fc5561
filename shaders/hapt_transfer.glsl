// The transfer function as the HAPT geometry and fragment stages read it: piecewise
// linear (rgb, τ) over sorted nodes. Mirrors ptvr::TransferFunction's evaluation as used
// by ptvr::ppi::integrateSegment (src/integration/SegmentIntegration.cpp).

// The transfer function's node count is part of the variant: small tables are scanned
// with unrolled loops whose UBO reads are uniform (on llvmpipe a per-lane dynamic index
// into a UBO costs ~100 ns per fragment); larger ones are binary-searched.
#ifndef HAPT_NODE_COUNT
#define HAPT_NODE_COUNT 2
#endif
#define HAPT_UNROLLED (HAPT_NODE_COUNT <= 32)

// Transfer-function nodes sorted by x: xTau = (x, τ = opacity / unit distance, 0, 0),
// rgb = (r, g, b, 0). Equal x values make a step.
layout(std140, binding = PTVR_BINDING_UBO_PARAMS) uniform TransferFunction {
  vec4 uXTau[HAPT_NODE_COUNT];
  vec4 uRgb[HAPT_NODE_COUNT];
};

vec4 haptNode(int i) { return vec4(uRgb[i].rgb, uXTau[i].y); }

// (rgb, τ) at s on piece k (between nodes k and k + 1; constant beyond the ends).
vec4 haptPieceValue(int k, float s) {
  if (k < 0) return haptNode(0);
  if (k >= HAPT_NODE_COUNT - 1) return haptNode(HAPT_NODE_COUNT - 1);
  vec4 v0, v1;
  float x0, x1;
#if HAPT_UNROLLED
  v0 = v1 = vec4(0.0);
  x0 = x1 = 0.0;
  for (int i = 0; i < HAPT_NODE_COUNT; ++i) {
    if (i == k) { v0 = haptNode(i); x0 = uXTau[i].x; }
    if (i == k + 1) { v1 = haptNode(i); x1 = uXTau[i].x; }
  }
#else
  v0 = haptNode(k);
  v1 = haptNode(k + 1);
  x0 = uXTau[k].x;
  x1 = uXTau[k + 1].x;
#endif
  float w = x1 > x0 ? clamp((s - x0) / (x1 - x0), 0.0, 1.0) : 0.0;
  return mix(v0, v1, w);
}

// x of node i, or ±∞ (as ±1e38) beyond the ends.
float haptNodeX(int i) {
  if (i < 0) return -1e38;
  if (i >= HAPT_NODE_COUNT) return 1e38;
#if HAPT_UNROLLED
  float x = 0.0;
  for (int j = 0; j < HAPT_NODE_COUNT; ++j)
    if (j == i) x = uXTau[j].x;
  return x;
#else
  return uXTau[i].x;
#endif
}

// Number of nodes with x < s (strict) or x ≤ s.
int haptCountBelow(float s, bool inclusive) {
#if HAPT_UNROLLED
  int count = 0;
  for (int i = 0; i < HAPT_NODE_COUNT; ++i)
    count += (inclusive ? uXTau[i].x <= s : uXTau[i].x < s) ? 1 : 0;
  return count;
#else
  int lo = 0, hi = HAPT_NODE_COUNT;
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    bool below = inclusive ? uXTau[mid].x <= s : uXTau[mid].x < s;
    if (below) lo = mid + 1; else hi = mid;
  }
  return lo;
#endif
}
