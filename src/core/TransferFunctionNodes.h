#pragma once
// The nodes a transfer function is made from, as VTK and ParaView keep them: colour nodes
// interpolated in a colour space and opacity nodes shaped by midpoint and sharpness
// (TransferFunction::fromVtkNodes turns them into linear pieces). This is what a
// ParaView preset stores, what the viewer's editor edits and what it saves
// (io/TransferFunctionFile.h reads and writes it). GL-free, VTK-free.
#include <string>
#include <vector>

#include "core/TransferFunction.h"

namespace ptvr {

struct TransferFunctionNodes {
  using ColorSpace = TransferFunction::ColorSpace;
  ColorSpace space = ColorSpace::RGB;
  std::vector<TransferFunction::ColorNode> colour;     // x not decreasing
  std::vector<TransferFunction::OpacityNode> opacity;  // x not decreasing
  std::string name;
  bool operator==(const TransferFunctionNodes&) const = default;

  // The function VTK draws from them (fromVtkNodes), named `name`. Throws Error as
  // fromVtkNodes does.
  TransferFunction build() const;
  // The span of both lists' x values (0 when both are empty).
  double lo() const;
  double hi() const;
  // Maps every x linearly from [lo(), hi()] onto [newLo, newHi], as
  // TransferFunction::rescale maps the breakpoints (ends exact, a single x to the middle),
  // so that build() of the result equals build() rescaled. Error for a range that is not
  // finite with newLo ≤ newHi.
  void rescale(double newLo, double newHi);
};

// The colour space's name in a ParaView preset's "ColorSpace" ("RGB", "HSV", "Lab",
// "Lab/CIEDE2000", "Diverging", "Step"; HSVWrap is "HSV" with "HSVWrap": 1).
const char* paraViewColorSpaceName(TransferFunction::ColorSpace space);

}  // namespace ptvr
