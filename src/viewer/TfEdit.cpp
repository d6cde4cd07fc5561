#include "viewer/TfEdit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/common.hpp>

#include "core/Error.h"
#include "core/IsoSurface.h"
#include "core/JoinNames.h"
#include "core/NumberText.h"
#include "scene/IsoOptionText.h"
#include "scene/OptionParse.h"

namespace ptvr::viewer {

namespace {

using CS = TransferFunction::ColorSpace;
constexpr CS kSpaces[] = {CS::RGB, CS::HSV, CS::HSVWrap, CS::Lab, CS::CIEDE2000, CS::Diverging, CS::Step};

double finite(const std::string& action, const std::string& word) {
  const auto v = scene::finiteNumber(word);
  if (!v) throw Error("tf " + action + ": '" + word + "' is not a finite number");
  return *v;
}

std::size_t indexOf(const std::string& action, const std::string& word) {
  const double v = finite(action, word);
  if (v < 0 || v != std::floor(v) || v > 1e9)
    throw Error("tf " + action + ": the index must be a whole number ≥ 0, got " + word);
  return std::size_t(v);
}

void expectWords(const std::vector<std::string>& w, std::size_t n, const std::string& usage) {
  if (w.size() != n + 1) throw Error("tf " + w[0] + " takes " + std::to_string(n) + " argument(s): tf " + usage);
}

template <class Node>
void checkIndex(const std::vector<Node>& v, std::size_t i, const std::string& action, const char* what) {
  if (i >= v.size())
    throw Error("tf " + action + ": no " + what + " point " + std::to_string(i) + "; the function has " +
                std::to_string(v.size()) + " (0.." + std::to_string(v.size() - 1) + ")");
}

// x kept between the neighbours of node i (inclusive: equal x makes a step).
template <class Node>
double between(const std::vector<Node>& v, std::size_t i, double x) {
  if (i > 0) x = std::max(x, v[i - 1].x);
  if (i + 1 < v.size()) x = std::min(x, v[i + 1].x);
  return x;
}

void checkOpacity(const std::string& action, double a) {
  if (!(a >= 0) || !std::isfinite(a))
    throw Error("tf " + action + ": opacity " + messageNumber(a) + " must be finite and ≥ 0");
}

void checkValue(const std::string& action, double s) {
  if (!std::isfinite(s)) throw Error("tf " + action + ": the value must be finite");
}

}  // namespace

const char* colorSpaceName(CS space) {
  switch (space) {
    case CS::RGB: return "RGB";
    case CS::HSV: return "HSV";
    case CS::HSVWrap: return "HSVWrap";
    case CS::Lab: return "Lab";
    case CS::CIEDE2000: return "CIELAB";
    case CS::Diverging: return "Diverging";
    case CS::Step: return "Step";
  }
  return "RGB";
}

CS parseColorSpaceName(const std::string& name) {
  std::vector<std::string> names;
  for (CS cs : kSpaces) {
    if (name == colorSpaceName(cs)) return cs;
    names.push_back(colorSpaceName(cs));
  }
  throw Error("tf space: unknown colour space '" + name + "'; valid: " + joinNames(names));
}

TfEdit parseTfEdit(const std::vector<std::string>& w) {
  const std::string usage =
      "tf add S A | move I S A | remove I | color S #rrggbb | color-move I S | color-remove I | space NAME | "
      "undo | redo | save FILE | load FILE [NAME]";
  if (w.empty()) throw Error("tf: an action is needed: " + usage);
  TfEdit e;
  const std::string& verb = w[0];
  using Op = TfEdit::Op;
  if (verb == "add") {
    expectWords(w, 2, "add S A");
    e.op = Op::Add;
    e.s = finite(verb, w[1]);
    e.a = finite(verb, w[2]);
    checkOpacity(verb, e.a);
  } else if (verb == "move") {
    expectWords(w, 3, "move I S A");
    e.op = Op::Move;
    e.index = indexOf(verb, w[1]);
    e.s = finite(verb, w[2]);
    e.a = finite(verb, w[3]);
    checkOpacity(verb, e.a);
  } else if (verb == "remove" || verb == "color-remove") {
    expectWords(w, 1, verb + " I");
    e.op = verb == "remove" ? Op::Remove : Op::ColorRemove;
    e.index = indexOf(verb, w[1]);
  } else if (verb == "color") {
    expectWords(w, 2, "color S #rrggbb");
    e.op = Op::Color;
    e.s = finite(verb, w[1]);
    e.rgb = parseIsoSurfaces("tf color", "0:" + w[2]).at(0).color;
  } else if (verb == "color-move") {
    expectWords(w, 2, "color-move I S");
    e.op = Op::ColorMove;
    e.index = indexOf(verb, w[1]);
    e.s = finite(verb, w[2]);
  } else if (verb == "space") {
    expectWords(w, 1, "space NAME");
    e.op = Op::Space;
    e.space = parseColorSpaceName(w[1]);
  } else if (verb == "undo" || verb == "redo") {
    expectWords(w, 0, verb);
    e.op = verb == "undo" ? Op::Undo : Op::Redo;
  } else if (verb == "save") {
    expectWords(w, 1, "save FILE");
    e.op = Op::Save;
    e.path = w[1];
  } else if (verb == "load") {
    if (w.size() < 2) throw Error("tf load takes a file and, for a list file, a preset Name: tf load FILE [NAME]");
    e.op = Op::Load;
    e.path = w[1];
    for (std::size_t k = 2; k < w.size(); ++k) e.name += (k > 2 ? " " : "") + w[k];
  } else {
    throw Error("tf: unknown action '" + verb + "'; valid: " + usage);
  }
  return e;
}

std::size_t addOpacityPoint(TransferFunctionNodes& nodes, double s, double a) {
  checkValue("add", s);
  checkOpacity("add", a);
  auto& v = nodes.opacity;
  const auto it = std::upper_bound(v.begin(), v.end(), s, [](double x, const auto& n) { return x < n.x; });
  const auto i = std::size_t(it - v.begin());
  v.insert(it, {s, a, 0.5, 0.0});
  return i;
}

void moveOpacityPoint(TransferFunctionNodes& nodes, std::size_t i, double s, double a) {
  checkIndex(nodes.opacity, i, "move", "opacity");
  checkValue("move", s);
  checkOpacity("move", a);
  nodes.opacity[i].x = between(nodes.opacity, i, s);
  nodes.opacity[i].opacity = a;
}

void removeOpacityPoint(TransferFunctionNodes& nodes, std::size_t i) {
  checkIndex(nodes.opacity, i, "remove", "opacity");
  if (nodes.opacity.size() == 1) throw Error("tf remove: the last opacity point stays (one is needed)");
  nodes.opacity.erase(nodes.opacity.begin() + std::ptrdiff_t(i));
}

std::size_t addColorPoint(TransferFunctionNodes& nodes, double s, const glm::dvec3& rgb) {
  checkValue("color", s);
  for (int k = 0; k < 3; ++k)
    if (!(rgb[k] >= 0 && rgb[k] <= 1)) throw Error("tf color: the colour's components must lie in [0,1]");
  auto& v = nodes.colour;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].x == s) {
      v[i].rgb = rgb;
      return i;
    }
  const auto it = std::upper_bound(v.begin(), v.end(), s, [](double x, const auto& n) { return x < n.x; });
  const auto i = std::size_t(it - v.begin());
  v.insert(it, {s, rgb});
  return i;
}

void moveColorPoint(TransferFunctionNodes& nodes, std::size_t i, double s) {
  checkIndex(nodes.colour, i, "color-move", "colour");
  checkValue("color-move", s);
  nodes.colour[i].x = between(nodes.colour, i, s);
}

void setPointColor(TransferFunctionNodes& nodes, std::size_t i, const glm::dvec3& rgb) {
  checkIndex(nodes.colour, i, "color", "colour");
  nodes.colour[i].rgb = glm::clamp(rgb, glm::dvec3(0.0), glm::dvec3(1.0));
}

void removeColorPoint(TransferFunctionNodes& nodes, std::size_t i) {
  checkIndex(nodes.colour, i, "color-remove", "colour");
  if (nodes.colour.size() == 1) throw Error("tf color-remove: the last colour point stays (one is needed)");
  nodes.colour.erase(nodes.colour.begin() + std::ptrdiff_t(i));
}

std::size_t applyTfEdit(TransferFunctionNodes& nodes, const TfEdit& e) {
  using Op = TfEdit::Op;
  switch (e.op) {
    case Op::Add: return addOpacityPoint(nodes, e.s, e.a);
    case Op::Move: moveOpacityPoint(nodes, e.index, e.s, e.a); return e.index;
    case Op::Remove: removeOpacityPoint(nodes, e.index); return e.index;
    case Op::Color: return addColorPoint(nodes, e.s, e.rgb);
    case Op::ColorMove: moveColorPoint(nodes, e.index, e.s); return e.index;
    case Op::ColorRemove: removeColorPoint(nodes, e.index); return e.index;
    case Op::Space: nodes.space = e.space; return 0;
    case Op::Undo:
    case Op::Redo:
    case Op::Save:
    case Op::Load: break;
  }
  throw Error("applyTfEdit: undo, redo, save and load are the view's, not the nodes'");
}

}  // namespace ptvr::viewer
