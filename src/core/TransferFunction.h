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
// Loaded from ParaView colour-map preset JSON: RGBPoints [x, r, g, b, ...] and Points
// [x, opacity, midpoint, sharpness, ...], or the one-element list ParaView exports.
// Non-linear pieces (midpoint ≠ 0.5 or sharpness ≠ 0, or a ColorSpace other than RGB)
// are resampled into linear pieces until no piece deviates from VTK's exact curve by
// kResampleTolerance or more; `resampledPieces` says how many were added. Without
// "Points" the opacity is ParaView's default: a ramp from 0 to 1 over the RGBPoints
// range. x values must not decrease (equal x = a step). Colour and opacity keep their
// own x values (no separate normalisation); each is clamped outside its own nodes.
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
  };

  TransferFunction() = default;
  // Nodes need not be sorted (a stable sort keeps the order of equal x); equal x
  // values make a step, where the later node holds for s ≥ x. Throws Error naming the
  // node index for no nodes, non-finite values, negative opacity or a colour outside
  // [0,1], and for a unitDistance that is not positive and finite.
  explicit TransferFunction(std::vector<Node> nodes, double unitDistance = 1.0);

  // Reads a ParaView preset JSON file; `name` picks one preset from a list file (empty:
  // the first). Throws Error naming the file and the key at fault.
  static TransferFunction fromParaViewJson(const std::string& path,
                                           const std::string& name = {});
  // A shipped preset by name ("default", ...), or a file path.
  static TransferFunction load(const std::string& nameOrPath);
  static std::vector<std::string> presetNames();
  // True when `name` names a shipped preset ("viridis" or "viridis.json"), which `load`
  // reads from the embedded presets rather than from a file.
  static bool isPresetName(const std::string& name);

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

  // --- the exact curves the resampling approximates (public for the tests) ---------
  // Colour spaces of vtkColorTransferFunction, as ParaView presets name them in
  // "ColorSpace" ("RGB", "HSV", "Lab" or "CIELAB", "Diverging", "Step").
  enum class ColorSpace { RGB, HSV, Lab, Diverging, Step };
  // vtkColorTransferFunction's colour between nodes a and b at fraction t in [0,1]
  // (Diverging: Moreland 2009, "Diverging Color Maps for Scientific Visualization",
  // interpolation in Msh with a white midpoint between distinct saturated ends).
  static glm::dvec3 interpolateColor(ColorSpace space, const glm::dvec3& a, const glm::dvec3& b,
                                     double t);
  // vtkPiecewiseFunction's value between nodes of values y1 and y2 at fraction t in
  // [0,1], shaped by the left node's midpoint and sharpness (0.5, 0: linear).
  static double shapeOpacity(double y1, double y2, double midpoint, double sharpness, double t);
  // Parses preset JSON text as fromParaViewJson does; `source` names it in messages.
  static TransferFunction fromParaViewJsonText(const std::string& text, const std::string& source,
                                               const std::string& name = {});
  // Largest deviation allowed between a resampled piece and the exact curve.
  static constexpr double kResampleTolerance = 1e-3;

private:
  std::vector<Node> nodes_;  // sorted by x
  double unitDistance_ = 1.0;
  std::size_t resampled_ = 0;
};

}  // namespace ptvr
