#include "viewer/TfEditorPanel.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <imgui.h>

#include "core/Error.h"
#include "io/TransferFunctionFile.h"
#include "viewer/TfEdit.h"

namespace ptvr::viewer {

namespace {

constexpr float kWidth = 320, kCurveHeight = 120, kBarHeight = 18, kMarker = 7, kPick = 7;

ImU32 rgbColor(const glm::dvec3& c, int alpha = 255) {
  return IM_COL32(int(std::lround(c.r * 255)), int(std::lround(c.g * 255)), int(std::lround(c.b * 255)), alpha);
}

// Data value <-> canvas x over the view's range; opacity <-> canvas y over [0, top].
struct Axes {
  ImVec2 origin;  // top left
  float width, height;
  double lo, hi, top;
  float x(double s) const { return origin.x + float(hi > lo ? (s - lo) / (hi - lo) : 0.5) * width; }
  float y(double a) const { return origin.y + height - float(a / top) * height; }
  double s(float px) const { return lo + std::clamp(double(px - origin.x) / width, 0.0, 1.0) * (hi - lo); }
  double a(float py) const { return std::clamp(double(origin.y + height - py) / height, 0.0, 1.0) * top; }
};

// The index of the point nearest to the mouse within kPick pixels, or -1.
template <class F>
int pick(std::size_t n, F&& position, ImVec2 mouse) {
  int best = -1;
  float bestD = kPick * kPick;
  for (std::size_t i = 0; i < n; ++i) {
    const ImVec2 p = position(i);
    const float d = (p.x - mouse.x) * (p.x - mouse.x) + (p.y - mouse.y) * (p.y - mouse.y);
    if (d <= bestD) {
      bestD = d;
      best = int(i);
    }
  }
  return best;
}

bool deletePressed() { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false); }

}  // namespace

TfEditorRequests TfEditorPanel::draw(ViewState& state) {
  TfEditorRequests out;
  const TransferFunctionNodes nodes = state.tfNodes();
  if (opacityPoint_ >= int(nodes.opacity.size())) opacityPoint_ = -1;
  if (colorPoint_ >= int(nodes.colour.size())) colorPoint_ = -1;
  try {
    drawCurve(state, nodes, out);
    drawColorBar(state, nodes, out);
    drawControls(state, state.tfNodes(), out);
  } catch (const Error& e) {
    out.message = e.what();
    draggingOpacity_ = draggingColor_ = false;
  }
  out.interacting = draggingOpacity_ || draggingColor_;
  return out;
}

void TfEditorPanel::drawCurve(ViewState& state, const TransferFunctionNodes& nodes, TfEditorRequests& out) {
  const Scene& scene = state.scene();
  double top = 1.0;
  for (const auto& o : nodes.opacity) top = std::max(top, o.opacity);
  const Axes ax{ImGui::GetCursorScreenPos(), kWidth, kCurveHeight, state.rangeLo(), state.rangeHi(), top};
  ImGui::InvisibleButton("##curve", ImVec2(kWidth, kCurveHeight),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 end(ax.origin.x + kWidth, ax.origin.y + kCurveHeight);
  dl->AddRectFilled(ax.origin, end, IM_COL32(20, 20, 24, 255));
  // The histogram of the mapped array over the view's range.
  constexpr std::size_t kBins = 128;
  histogram_.update(*scene.mesh, scene.array, ax.lo, ax.hi, kBins);
  const std::vector<float> h = histogram_.heights(logScale_);
  for (std::size_t b = 0; b < h.size(); ++b) {
    const float x0 = ax.origin.x + kWidth * float(b) / float(h.size());
    const float x1 = ax.origin.x + kWidth * float(b + 1) / float(h.size());
    dl->AddRectFilled(ImVec2(x0, end.y - h[b] * kCurveHeight), ImVec2(x1, end.y), IM_COL32(90, 90, 100, 255));
  }
  // The curve VTK draws from the nodes (the built function, midpoints and sharpness
  // included), then the points.
  std::vector<ImVec2> line;
  const TransferFunction& tf = scene.tf;
  for (int i = 0; i <= int(kWidth); ++i) {
    const double s = ax.lo + (ax.hi - ax.lo) * i / kWidth;
    line.emplace_back(ax.origin.x + float(i), ax.y(tf.evaluate(s).a));
  }
  dl->AddPolyline(line.data(), int(line.size()), IM_COL32(255, 255, 255, 255), 0, 2.0f);
  auto at = [&](std::size_t i) { return ImVec2(ax.x(nodes.opacity[i].x), ax.y(nodes.opacity[i].opacity)); };
  for (std::size_t i = 0; i < nodes.opacity.size(); ++i) {
    const bool sel = int(i) == opacityPoint_;
    dl->AddCircleFilled(at(i), sel ? 6.0f : 4.5f, sel ? IM_COL32(255, 200, 40, 255) : IM_COL32(255, 255, 255, 255));
    dl->AddCircle(at(i), sel ? 6.0f : 4.5f, IM_COL32(0, 0, 0, 255));
  }
  dl->AddRect(ax.origin, end, IM_COL32(160, 160, 160, 255));

  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    opacityPoint_ = pick(nodes.opacity.size(), at, mouse);
    if (opacityPoint_ < 0) {  // a click on the canvas adds a point there
      TransferFunctionNodes n = nodes;
      opacityPoint_ = int(addOpacityPoint(n, ax.s(mouse.x), ax.a(mouse.y)));
      out.changes |= state.setTfNodes(std::move(n));
      dragStarted_ = true;  // the add is the drag's history step
    } else {
      dragStarted_ = false;
    }
    draggingOpacity_ = true;
  } else if (draggingOpacity_ && ImGui::IsMouseDown(ImGuiMouseButton_Left) && opacityPoint_ >= 0) {
    const std::size_t i = std::size_t(opacityPoint_);
    const double s = ax.s(mouse.x), a = ax.a(mouse.y);
    if (s != nodes.opacity[i].x || a != nodes.opacity[i].opacity) {
      TransferFunctionNodes n = nodes;
      moveOpacityPoint(n, i, s, a);
      out.changes |= state.setTfNodes(std::move(n), dragStarted_);
      dragStarted_ = true;
    }
  } else if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    draggingOpacity_ = false;
  }
  const int rightPick = hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)
                            ? pick(nodes.opacity.size(), at, mouse)
                            : -1;
  const int remove = rightPick >= 0 ? rightPick : (opacityPoint_ >= 0 && deletePressed() ? opacityPoint_ : -1);
  if (remove >= 0) {
    TransferFunctionNodes n = nodes;
    removeOpacityPoint(n, std::size_t(remove));
    out.changes |= state.setTfNodes(std::move(n));
    opacityPoint_ = -1;
  }
  if (hovered)
    ImGui::SetTooltip("value %.5g, opacity %.3g\nclick: add, drag: move, right click / Delete: remove",
                      ax.s(mouse.x), ax.a(mouse.y));
}

void TfEditorPanel::drawColorBar(ViewState& state, const TransferFunctionNodes& nodes, TfEditorRequests& out) {
  const Axes ax{ImGui::GetCursorScreenPos(), kWidth, kBarHeight, state.rangeLo(), state.rangeHi(), 1.0};
  ImGui::InvisibleButton("##colourbar", ImVec2(kWidth, kBarHeight + kMarker + 2),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const TransferFunction& tf = state.scene().tf;
  for (int i = 0; i < int(kWidth); ++i) {
    const double s = ax.lo + (ax.hi - ax.lo) * (i + 0.5) / kWidth;
    dl->AddRectFilled(ImVec2(ax.origin.x + float(i), ax.origin.y),
                      ImVec2(ax.origin.x + float(i + 1), ax.origin.y + kBarHeight), rgbColor(tf.evaluate(s)));
  }
  const float baseY = ax.origin.y + kBarHeight;
  auto at = [&](std::size_t i) { return ImVec2(ax.x(nodes.colour[i].x), baseY + kMarker * 0.5f); };
  for (std::size_t i = 0; i < nodes.colour.size(); ++i) {
    const float x = ax.x(nodes.colour[i].x);
    const bool sel = int(i) == colorPoint_;
    dl->AddTriangleFilled(ImVec2(x, baseY), ImVec2(x - 5, baseY + kMarker), ImVec2(x + 5, baseY + kMarker),
                          rgbColor(nodes.colour[i].rgb));
    dl->AddTriangle(ImVec2(x, baseY), ImVec2(x - 5, baseY + kMarker), ImVec2(x + 5, baseY + kMarker),
                    sel ? IM_COL32(255, 200, 40, 255) : IM_COL32(255, 255, 255, 255), sel ? 2.0f : 1.0f);
  }
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    colorPoint_ = pick(nodes.colour.size(), at, mouse);
    if (colorPoint_ < 0) {  // a click on the bar adds a point in the colour the map has there
      const double s = ax.s(mouse.x);
      TransferFunctionNodes n = nodes;
      colorPoint_ = int(addColorPoint(n, s, glm::clamp(glm::dvec3(tf.evaluate(s)), 0.0, 1.0)));
      out.changes |= state.setTfNodes(std::move(n));
      dragStarted_ = true;
    } else {
      dragStarted_ = false;
    }
    draggingColor_ = true;
  } else if (draggingColor_ && ImGui::IsMouseDown(ImGuiMouseButton_Left) && colorPoint_ >= 0) {
    const std::size_t i = std::size_t(colorPoint_);
    const double s = ax.s(mouse.x);
    if (s != nodes.colour[i].x) {
      TransferFunctionNodes n = nodes;
      moveColorPoint(n, i, s);
      out.changes |= state.setTfNodes(std::move(n), dragStarted_);
      dragStarted_ = true;
    }
  } else if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    draggingColor_ = false;
  }
  const int rightPick =
      hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) ? pick(nodes.colour.size(), at, mouse) : -1;
  const int remove = rightPick >= 0 ? rightPick : (colorPoint_ >= 0 && deletePressed() ? colorPoint_ : -1);
  if (remove >= 0) {
    TransferFunctionNodes n = nodes;
    removeColorPoint(n, std::size_t(remove));
    out.changes |= state.setTfNodes(std::move(n));
    colorPoint_ = -1;
  }
}

void TfEditorPanel::drawControls(ViewState& state, const TransferFunctionNodes& nodes, TfEditorRequests& out) {
  if (colorPoint_ >= 0) {
    const auto& c = nodes.colour[std::size_t(colorPoint_)];
    float rgb[3] = {float(c.rgb.r), float(c.rgb.g), float(c.rgb.b)};
    ImGui::Text("colour point %d at %.5g", colorPoint_, c.x);
    ImGui::SameLine();
    if (ImGui::ColorEdit3("##pointcolour", rgb, ImGuiColorEditFlags_NoInputs)) {
      TransferFunctionNodes n = nodes;
      setPointColor(n, std::size_t(colorPoint_), {rgb[0], rgb[1], rgb[2]});
      // The picker's drags are one history step, like a point's.
      out.changes |= state.setTfNodes(std::move(n), ImGui::IsItemActive() && !ImGui::IsItemActivated());
    }
  } else if (opacityPoint_ >= 0) {
    const auto& o = nodes.opacity[std::size_t(opacityPoint_)];
    ImGui::Text("opacity point %d: value %.5g, opacity %.4g", opacityPoint_, o.x, o.opacity);
  } else {
    ImGui::TextDisabled("%zu opacity, %zu colour points", nodes.opacity.size(), nodes.colour.size());
  }
  ImGui::Checkbox("log histogram", &logScale_);
  ImGui::SameLine();
  std::string space = colorSpaceName(nodes.space);
  if (ImGui::BeginCombo("colour space", space.c_str())) {
    for (const char* name : {"RGB", "HSV", "HSVWrap", "Lab", "CIELAB", "Diverging", "Step"})
      if (ImGui::Selectable(name, space == name) && space != name) {
        TransferFunctionNodes n = nodes;
        n.space = parseColorSpaceName(name);
        out.changes |= state.setTfNodes(std::move(n));
      }
    ImGui::EndCombo();
  }
  ImGui::BeginDisabled(!state.canUndoTf());
  if (ImGui::Button("undo")) out.changes |= state.undoTf();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!state.canRedoTf());
  if (ImGui::Button("redo")) out.changes |= state.redoTf();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("visible range")) out.changes |= state.setRangeToVisible();
  ImGui::InputTextWithHint("##loadpath", "preset file", loadPath_, sizeof loadPath_);
  ImGui::SameLine();
  if (ImGui::Button("load preset file") && loadPath_[0])
    out.load = std::pair<std::string, std::string>(loadPath_, loadName_);
  ImGui::InputTextWithHint("##loadname", "Name (list files; empty: first)", loadName_, sizeof loadName_);
  ImGui::InputText("##savepath", path_, sizeof path_);
  ImGui::SameLine();
  if (ImGui::Button("save preset") && path_[0]) {
    out.changes |= state.saveTf(path_);
    out.message = std::string("saved ") + path_;
  }
}

}  // namespace ptvr::viewer
