#pragma once
// A transfer function from scalar to colour and opacity, piecewise linear in data units
// with one merged list of breakpoints for colour and opacity, so that between two
// consecutive breakpoints both colour and opacity are linear in the scalar. That is what
// makes exact integration possible: split a segment at every breakpoint it crosses.
//
// Opacity is read with the meaning of VTK's unstructured-grid mappers: attenuation
// τ(s) = opacity(s) / unitDistance per world unit. Outside [front, back] breakpoints the
// value is clamped to the end values (VTK's Clamping on).
//
// Built from VTK's colour and opacity functions (fromVtkNodes: the nodes of a ParaView
// colour-map preset; io/TransferFunctionFile.h reads the preset files and the shipped
// presets). Non-linear pieces (midpoint ≠ 0.5 or sharpness ≠ 0, or a colour space other
// than RGB) are resampled into linear pieces until no piece deviates from VTK's exact
// curve by kResampleTolerance or more; `resampledPieces` says how many were added. x
// values must not decrease (equal x = a step). Colour and opacity keep their own x
// values (no separate normalisation); each is clamped outside its own nodes.
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace ptvr {

class TransferFunction {
public:
  struct Node {
    double x;        // scalar value
    glm::dvec3 rgb;  // colour in [0,1]
    double opacity;  // ≥ 0, per unitDistance
    bool operator==(const Node&) const = default;
  };

  TransferFunction() = default;
  // Nodes need not be sorted (a stable sort keeps the order of equal x); equal x
  // values make a step, where the later node holds for s ≥ x. Throws Error naming the
  // node index for no nodes, non-finite values, negative opacity or a colour outside
  // [0,1], and for a unitDistance that is not positive and finite.
  explicit TransferFunction(std::vector<Node> nodes, double unitDistance = 1.0);

  // Maps the breakpoints linearly from their current range onto [lo, hi]. lo == hi
  // gives a step at that value; a single-valued function moves to (lo + hi) / 2.
  // Throws Error if lo > hi or either is not finite.
  void rescale(double lo, double hi);

  // rgb, opacity: linear between neighbouring nodes, clamped outside; zero when there
  // are no nodes (default-constructed).
  glm::dvec4 evaluate(double s) const;
  double attenuation(double s) const { return evaluate(s).a / unitDistance_; }

  const std::vector<Node>& nodes() const { return nodes_; }
  double unitDistance() const { return unitDistance_; }
  void setUnitDistance(double d);  // Error unless d > 0 and finite
  double lo() const;  // first breakpoint (0 without nodes)
  double hi() const;  // last breakpoint (0 without nodes)
  // Breakpoints added by resampling non-linear pieces (0 for an all-linear preset).
  std::size_t resampledPieces() const { return resampled_; }
  std::string name;

  // --- VTK's functions: their exact curves (public for the tests) and their nodes ----
  // Colour spaces of vtkColorTransferFunction, as ParaView presets name them in
  // "ColorSpace": "RGB", "HSV" (HSVWrap: with "HSVWrap": 1, the hue going the short way
  // round; ParaView's default is off), "Lab", "CIELAB" or "Lab/CIEDE2000" (CIEDE2000:
  // core/Ciede2000.h), "Diverging", "Step".
  enum class ColorSpace { RGB, HSV, HSVWrap, Lab, CIEDE2000, Diverging, Step };
  // vtkColorTransferFunction's colour between nodes a and b at fraction t in [0,1]
  // (Diverging: Moreland 2009, "Diverging Color Maps for Scientific Visualization",
  // interpolation in Msh with a white midpoint between distinct saturated ends;
  // CIEDE2000: between a's and b's grid colours, computing the path on each call).
  static glm::dvec3 interpolateColor(ColorSpace space, const glm::dvec3& a, const glm::dvec3& b,
                                     double t);
  // vtkPiecewiseFunction's value between nodes of values y1 and y2 at fraction t in
  // [0,1], shaped by the left node's midpoint and sharpness (0.5, 0: linear).
  static double shapeOpacity(double y1, double y2, double midpoint, double sharpness, double t);

  // A node of vtkColorTransferFunction (a preset's RGBPoints) and of vtkPiecewiseFunction
  // (its Points).
  struct ColorNode {
    double x;
    glm::dvec3 rgb;
    bool operator==(const ColorNode&) const = default;
  };
  struct OpacityNode {
    double x, opacity, midpoint = 0.5, sharpness = 0.0;
    bool operator==(const OpacityNode&) const = default;
  };
  // The function VTK draws from these nodes, as linear pieces: colour interpolated in
  // `space`, opacity shaped by each node's midpoint and sharpness, both resampled within
  // kResampleTolerance and merged into one list of breakpoints. Expects what a preset
  // reader checks (io/TransferFunctionFile.cpp): x not decreasing, colours in [0,1],
  // opacity ≥ 0, midpoint and sharpness in [0,1]; the constructor's checks still apply.
  // Throws Error when either list is empty.
  static TransferFunction fromVtkNodes(ColorSpace space, const std::vector<ColorNode>& colour,
                                       const std::vector<OpacityNode>& opacity);
  // Largest deviation allowed between a resampled piece and the exact curve.
  static constexpr double kResampleTolerance = 1e-3;

private:
  std::vector<Node> nodes_;  // sorted by x
  double unitDistance_ = 1.0;
  std::size_t resampled_ = 0;
};

}  // namespace ptvr
