#pragma once
// Edits of a transfer function's nodes (core/TransferFunctionNodes.h), GL-free: what the
// panel's editor does with the mouse and a script's `tf` actions do by text, so that an
// edit made by hand can be replayed. Positions are data values (the nodes the view
// shows, in the mapped array's units); indices count from 0 in x order.
//
//   tf add S A          an opacity point at S with opacity A (≥ 0): its index
//   tf move I S A       opacity point I to S, A; S is kept between its neighbours
//   tf remove I         opacity point I (one must remain)
//   tf color S #rrggbb  a colour point at S (a colour name works too); one already at S
//                       takes the colour
//   tf color-move I S   colour point I to S, kept between its neighbours
//   tf color-remove I   colour point I (one must remain)
//   tf space NAME       the colour space (RGB, HSV, HSVWrap, Lab, CIELAB, Diverging, Step)
//   tf undo, tf redo    the view's edit history
//   tf save FILE        the function as a ParaView preset (io/TransferFunctionFile.h)
//   tf load FILE [NAME] a preset file, as the panel's "load preset file" (NAME: the preset
//                       of that Name in a list file, spaces allowed; none: the first): one
//                       that cannot be read leaves the function as it was, with a message
// Each throws Error naming the action and what is valid (an index past the end, a
// non-finite value); the nodes are unchanged then.
#include <cstddef>
#include <string>

#include <glm/vec3.hpp>

#include "core/TransferFunctionNodes.h"

namespace ptvr::viewer {

struct TfEdit {
  enum class Op { Add, Move, Remove, Color, ColorMove, ColorRemove, Space, Undo, Redo, Save, Load };
  Op op = Op::Add;
  std::size_t index = 0;
  double s = 0, a = 0;
  glm::dvec3 rgb{0.0};
  TransferFunction::ColorSpace space = TransferFunction::ColorSpace::RGB;
  std::string path;  // save, load
  std::string name;  // load: the preset's Name in a list file (empty: the first)
};

// Parses the words after `tf` ("add 0.5 0.2"); Error "tf: ..." listing the actions.
TfEdit parseTfEdit(const std::vector<std::string>& words);
// The colour-space names `tf space` takes, and the space of one (Error lists them).
TransferFunction::ColorSpace parseColorSpaceName(const std::string& name);
const char* colorSpaceName(TransferFunction::ColorSpace space);

// The node edits (every Op but Undo, Redo, Save and Load); the index an add or color made or
// changed.
std::size_t applyTfEdit(TransferFunctionNodes& nodes, const TfEdit& edit);

std::size_t addOpacityPoint(TransferFunctionNodes& nodes, double s, double a);
void moveOpacityPoint(TransferFunctionNodes& nodes, std::size_t i, double s, double a);
void removeOpacityPoint(TransferFunctionNodes& nodes, std::size_t i);
std::size_t addColorPoint(TransferFunctionNodes& nodes, double s, const glm::dvec3& rgb);
void moveColorPoint(TransferFunctionNodes& nodes, std::size_t i, double s);
void setPointColor(TransferFunctionNodes& nodes, std::size_t i, const glm::dvec3& rgb);
void removeColorPoint(TransferFunctionNodes& nodes, std::size_t i);

}  // namespace ptvr::viewer
