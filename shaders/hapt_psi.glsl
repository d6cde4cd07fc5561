// Partial pre-integration (Moreland & Angel 2004): Ψ(a, b) and one linear segment.
// Mirrors ptvr::ppi::psiFloat and its helpers in src/integration/PartialPreintegration.cpp
// operation for operation; tests/hapt/HaptShaderGLTest.cpp runs both on one table of
// inputs. Read the derivation there.

// Inputs are capped at 1e37: a + b and 2·|b − a| stay finite and Ψ ≥ 1e-37 stays a
// normal float (GPUs flush denormals), as ppi::psiFloat.
const float HAPT_MAX_DEPTH = 1e37;

float haptSanitise(float x) { return x > 0.0 ? min(x, HAPT_MAX_DEPTH) : 0.0; }

// erfcx(x) = exp(x²)·erfc(x): Numerical Recipes' erfcc Chebyshev fit without its exp(−x²).
float haptErfcx(float x) {
  x = x > 0.0 ? x : 0.0;
  float t = 1.0 / (1.0 + 0.5 * x);
  float p =
      -1.26551223 +
      t * (1.00002368 +
           t * (0.37409196 +
                t * (0.09678418 +
                     t * (-0.18628806 +
                          t * (0.27886807 +
                               t * (-1.13520398 +
                                    t * (1.48851587 + t * (-0.82215223 + t * 0.17087277))))))));
  return t * exp(p);
}

// Dawson's integral: Maclaurin series, Rybicki's sampling sum (h = 0.4), asymptotic series.
float haptDawson(float x) {
  x = x > 0.0 ? x : 0.0;
  if (x < 0.2) {
    float x2 = x * x;
    return x * (1.0 - x2 * (0.666666667 - x2 * (0.266666667 - x2 * 0.0761904762)));
  }
  if (x > 10.0) {
    float r = 0.5 / (x * x);
    return (0.5 / x) * (1.0 + r * (1.0 + r * (3.0 + r * (15.0 + r * 105.0))));
  }
  float n0 = 2.0 * round(1.25 * x);
  float xp = x - n0 * 0.4;
  float e = exp(0.8 * xp);
  float e2 = e * e;
  const float c[6] = float[6](0.852143789, 0.236927759, 0.0183156389,
                              3.93669041e-4, 2.35257520e-6, 3.90893843e-9);
  float em = e;
  float sum = 0.0;
  for (int k = 0; k < 6; ++k) {
    float m = float(2 * k + 1);
    sum += c[k] * (em / (n0 + m) + 1.0 / (em * (n0 - m)));
    em *= e2;
  }
  return 0.564189584 * exp(-xp * xp) * sum;
}

// Taylor series around a = b = 0 for c ≤ 0.5 (h = (b − a)/2): the polynomial of total
// degree 8 with coefficients (−1)^(i+j)/(i!·j!·(i+2j+1)) of aⁱhʲ, nested Horner form.
// Returned without its constant term 1 (Ψ − 1), so that 1 − Ψ and Ψ − ζ keep their
// relative precision when a and b are tiny.
float haptPsiSeriesMinusOne(float a, float h) {
  float p0 = a * (-0.5 + a * (0.166666672 + a * (-0.0416666679 + a * (0.00833333377 + a * (-0.00138888892 + a * (0.000198412701 + a * (-2.48015876e-05 + a * (2.75573188e-06))))))));
  float p1 = -0.333333343 + a * (0.25 + a * (-0.100000001 + a * (0.027777778 + a * (-0.00595238106 + a * (0.00104166672 + a * (-0.000154320995 + a * (1.9841269e-05)))))));
  float p2 = 0.100000001 + a * (-0.0833333358 + a * (0.0357142873 + a * (-0.010416667 + a * (0.00231481483 + a * (-0.000416666677 + a * (6.3131316e-05))))));
  float p3 = -0.0238095243 + a * (0.020833334 + a * (-0.00925925933 + a * (0.00277777785 + a * (-0.000631313131 + a * (0.000115740739)))));
  float p4 = 0.00462962966 + a * (-0.00416666688 + a * (0.00189393945 + a * (-0.000578703708 + a * (0.000133547015))));
  float p5 = -0.000757575734 + a * (0.000694444461 + a * (-0.000320512831 + a * (9.92063506e-05)));
  float p6 = 0.000106837608 + a * (-9.92063506e-05 + a * (4.62962962e-05));
  float p7 = -1.32275136e-05 + a * (1.24007938e-05);
  float p8 = 1.45891693e-06;
  return p0 + h * (p1 + h * (p2 + h * (p3 + h * (p4 + h * (p5 + h * (p6 + h * (p7 + h * p8)))))));
}

float haptPsiSeries(float a, float h) { return 1.0 + haptPsiSeriesMinusOne(a, h); }

// 1 − exp(−c) for c ≥ 0 without cancellation (GLSL has no expm1): Taylor series below 0.1
// (truncation c⁷/5040, ≤ 2e-10 relative there), 1 − exp(−c) above (≤ 1.3e-6 relative).
float haptOneMinusExp(float c) {
  if (c < 0.1)
    return c * (1.0 - c * (0.5 - c * (0.166666667 - c * (0.0416666667 - c * (0.00833333333 - c * 0.00138888889)))));
  return 1.0 - exp(-c);
}

// Ψ(a, b), a and b the front and back optical depths; clamped into [ζ, 1].
float haptPsi(float a, float b) {
  a = haptSanitise(a);
  b = haptSanitise(b);
  float c = 0.5 * (a + b);
  float zeta = exp(-c);
  float d = b - a;
  float r;
  if (c <= 0.5) {
    r = haptPsiSeries(a, 0.5 * d);
  } else if (abs(d) <= 1e-6 * c) {
    r = (1.0 - zeta) / c;
  } else if (d > 0.0) {
    float s = sqrt(2.0 * d);
    r = (1.77245385 / s) * (haptErfcx(a / s) - zeta * haptErfcx(b / s));
  } else {
    float s = sqrt(-2.0 * d);
    r = (2.0 / s) * (haptDawson(a / s) - zeta * haptDawson(b / s));
  }
  return clamp(r, zeta, 1.0);
}

#ifdef HAPT_PSI_TABLE
// Ψ from the n×n table of ptvr::ppi::PsiTable (R32F, linear filtering): front depth a
// along s, back depth b along t, both through γ = x/(1 + x) onto texel centres.
layout(binding = PTVR_BINDING_TEX_PSI) uniform sampler2D uPsiTable;
float haptPsiLookup(float a, float b) {
  a = haptSanitise(a);
  b = haptSanitise(b);
  float n = float(textureSize(uPsiTable, 0).x);
  vec2 g = vec2(a / (1.0 + a), b / (1.0 + b));
  float p = texture(uPsiTable, (g * (n - 1.0) + 0.5) / n).r;
  return clamp(p, exp(-0.5 * (a + b)), 1.0);
}
#define HAPT_PSI haptPsiLookup
#else
#define HAPT_PSI haptPsi
#endif

// The segment's weights 1 − Ψ (front colour), Ψ − ζ (back colour) and α = 1 − ζ, each
// accurate relative to its own size: at small depths 1 − Ψ and Ψ − ζ come from the series
// without its constant term and α from haptOneMinusExp, never as differences of numbers
// near 1 (those lose everything below 6e-8 and bias the sum of 10⁴ thin cells).
// Mirrors ppi::segmentWeightsFloat.
vec3 haptSegmentWeights(float a, float b) {
  a = haptSanitise(a);
  b = haptSanitise(b);
  float c = 0.5 * (a + b);
  float alpha = haptOneMinusExp(c);
#ifdef HAPT_PSI_TABLE
  float p = haptPsiLookup(a, b);
  return vec3(clamp(1.0 - p, 0.0, alpha), clamp(p - exp(-c), 0.0, alpha), alpha);
#else
  if (c <= 0.5) {
    float s1 = haptPsiSeriesMinusOne(a, 0.5 * (b - a));  // Ψ − 1
    return vec3(clamp(-s1, 0.0, alpha), clamp(s1 + alpha, 0.0, alpha), alpha);
  }
  float p = haptPsi(a, b);
  return vec3(1.0 - p, p - exp(-c), alpha);
#endif
}

// Premultiplied colour and opacity of a segment of `len` with linear τ and colour.
vec4 haptLinearSegment(vec3 colourFront, vec3 colourBack, float tauFront, float tauBack,
                       float len) {
  vec3 w = haptSegmentWeights(max(tauFront, 0.0) * len, max(tauBack, 0.0) * len);
  return vec4(colourFront * w.x + colourBack * w.y, w.z);
}
