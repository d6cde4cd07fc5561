#pragma once
// The Ψ input cases of issue 7 ("stiff and extreme cases"), shared by the CPU test
// (PsiStabilityTest.cpp) and the GLSL test (PsiShaderGLTest.cpp).
#include <cmath>
#include <functional>
#include <ostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "stability/PsiReference.h"

namespace ptvr::stability {

// The inputs' documented caps (src/integration/PartialPreintegration.h): larger values
// count as the cap.
constexpr double kDoubleCap = 1e300;
constexpr double kFloatCap = 1e37;

using AB = std::pair<double, double>;

struct PsiCase {
  std::string id, name;
  std::function<std::vector<AB>()> pairs;
  double tableTolerance;  // absolute error allowed for the 512² table, explained in psiCases()
};

// gtest prints the case by its name (not as bytes) in test names and messages.
inline void PrintTo(const PsiCase& c, std::ostream* os) { *os << c.id; }

// 0 and 10^k for k = −12 … 6 in steps of 10^(1/4): τ·l from 0 to 1e6.
inline std::vector<double> depthSweep() {
  std::vector<double> xs = {0.0};
  for (int k = -48; k <= 24; ++k) xs.push_back(std::pow(10.0, k / 4.0));
  // the series/closed-form switch at c = (a + b)/2 = 0.5
  for (double x : {0.49, 0.499999, 0.5, 0.500001, 0.51, 0.999999, 1.0, 1.000001}) xs.push_back(x);
  return xs;
}

inline std::vector<PsiCase> psiCases() {
  std::vector<PsiCase> cases;
  // The table's bilinear error is largest where Ψ curves most per texel: near a, b = 0 the
  // γ spacing is 1/511 in depth and Ψ'' = O(1), elsewhere the spacing grows as (1 + x)² but
  // Ψ flattens as 1/x. 2e-4 holds for a, b < 100; beyond, texels span Δx ≈ x²/511 and the
  // error reaches ~1e-2 of Ψ's scale (γ near 1: the last texel jumps to the Ψ = 0 limit).
  cases.push_back({"front", "front tau*l 0..1e6, b=0", [] {
                     std::vector<AB> v;
                     for (double x : depthSweep()) v.emplace_back(x, 0.0);
                     return v;
                   }, 2e-2});
  cases.push_back({"back", "back tau*l 0..1e6, a=0", [] {
                     std::vector<AB> v;
                     for (double x : depthSweep()) v.emplace_back(0.0, x);
                     return v;
                   }, 2e-2});
  cases.push_back({"equal", "a = b 0..1e6", [] {
                     std::vector<AB> v;
                     for (double x : depthSweep()) v.emplace_back(x, x);
                     return v;
                   }, 2e-2});
  cases.push_back({"aToZero", "a -> 0 (1e-30..1e-6)", [] {
                     std::vector<AB> v;
                     for (double a : {1e-30, 1e-20, 1e-12, 1e-9, 1e-6})
                       for (double b : depthSweep()) v.emplace_back(a, b);
                     return v;
                   }, 2e-2});
  cases.push_back({"bToZero", "b -> 0 (1e-30..1e-6)", [] {
                     std::vector<AB> v;
                     for (double b : {1e-30, 1e-20, 1e-12, 1e-9, 1e-6})
                       for (double a : depthSweep()) v.emplace_back(a, b);
                     return v;
                   }, 2e-2});
  cases.push_back({"nearlyEqual", "|a-b| 1e-9..1e3", [] {
                     std::vector<AB> v;
                     for (double a : depthSweep())
                       for (int k = -18; k <= 6; ++k) {
                         const double delta = std::pow(10.0, k / 2.0);
                         v.emplace_back(a, a + delta);
                         v.emplace_back(a + delta, a);
                       }
                     return v;
                   }, 2e-2});
  cases.push_back({"relativelyEqual", "b = a(1 +- 1e-9..1e-1)", [] {
                     std::vector<AB> v;
                     for (double a : depthSweep())
                       for (int k = -9; k <= -1; ++k) {
                         const double r = std::pow(10.0, k);
                         v.emplace_back(a, a * (1 + r));
                         v.emplace_back(a * (1 + r), a);
                       }
                     return v;
                   }, 2e-2});
  cases.push_back({"huge", "huge 1e6..1e37 mixed", [] {
                     std::vector<AB> v;
                     const std::vector<double> big = {1e6, 1e7, 1e10, 1e15, 1e20, 1e25, 1e30, 1e35, 1e37};
                     const std::vector<double> any = {0.0, 1e-9, 1e-3, 0.5, 1.0, 10.0, 1e3, 1e6, 1e10, 1e20, 1e30, 1e37};
                     for (double a : big)
                       for (double b : any) {
                         v.emplace_back(a, b);
                         v.emplace_back(b, a);
                       }
                     return v;
                   }, 2e-2});
  cases.push_back({"hugeDouble", "huge 1e37..1e300 (double)", [] {
                     std::vector<AB> v;
                     const std::vector<double> big = {1e38, 1e50, 1e100, 1e200, 1e300};
                     const std::vector<double> any = {0.0, 1e-9, 0.5, 10.0, 1e6, 1e37, 1e100, 1e300};
                     for (double a : big)
                       for (double b : any) {
                         v.emplace_back(a, b);
                         v.emplace_back(b, a);
                       }
                     return v;
                   }, 2e-2});
  cases.push_back({"moderate", "a, b < 100 log-random", [] {
                     std::vector<AB> v;
                     std::mt19937 rng(11);
                     std::uniform_real_distribution<double> lg(-10, 2);
                     for (int i = 0; i < 1500; ++i) v.emplace_back(std::pow(10, lg(rng)), std::pow(10, lg(rng)));
                     return v;
                   }, 2e-4});
  cases.push_back({"random", "1e-10..1e6 log-random", [] {
                     std::vector<AB> v;
                     std::mt19937 rng(7);
                     std::uniform_real_distribution<double> lg(-10, 6);
                     for (int i = 0; i < 1500; ++i) v.emplace_back(std::pow(10, lg(rng)), std::pow(10, lg(rng)));
                     return v;
                   }, 2e-2});
  return cases;
}

}  // namespace ptvr::stability
