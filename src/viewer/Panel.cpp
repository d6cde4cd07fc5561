#include "viewer/Panel.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "core/Error.h"
#include "sort/Sorter.h"
#include "viewer/Viewer.h"
#include "io/TransferFunctionFile.h"

namespace ptvr::viewer {

namespace {

bool combo(const char* label, std::string& value, const std::vector<std::string>& items,
           const char* emptyLabel = "(default)") {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.empty() ? emptyLabel : value.c_str())) {
    for (const auto& item : items) {
      const bool selected = item == value;
      if (ImGui::Selectable(item.empty() ? emptyLabel : item.c_str(), selected)) {
        changed = item != value;
        value = item;
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

std::string arrayName(const Scene& s) {
  return s.mesh->arrays.empty() ? std::string("(none)") : s.mesh->arrays[s.array].name;
}

}  // namespace

PanelRequests Panel::draw(ViewState& state, SeriesPlayback* series, const FrameScheduler& frames,
                          const FrameInfo& frame, const std::string& message) {
  PanelRequests out;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("ptvr view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushItemWidth(160);
  // First, so that it is seen: what failed (a preset that cannot be read, ...).
  if (!message.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 370.0f);  // the panel's width, not the message's
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.4f, 1.0f), "%s", message.c_str());
    ImGui::PopTextWrapPos();
  }
  if (series) drawTime(state, *series, out);
  drawRenderer(state, out);
  ImGui::Separator();
  drawTransferFunction(state, frames, out);
  if (ImGui::Button("reset camera (r)")) out.changes |= state.resetCamera();
  ImGui::SameLine();
  if (ImGui::Button("screenshot (s)")) out.screenshot = true;
  ImGui::PopItemWidth();
  drawIso(state, out);
  drawFrame(state, series, frames, frame, out);
  if (showHelp_ && ImGui::CollapsingHeader("keys (h)", ImGuiTreeNodeFlags_DefaultOpen))
    ImGui::TextUnformatted(keyBindings().c_str());
  ImGui::End();
  return out;
}

// The renderer, its sorter, and a combo for every parameter it declares.
void Panel::drawRenderer(const ViewState& state, PanelRequests& out) {
  std::vector<std::string> names;
  for (const auto& [n, e] : *state.choices().renderers) names.push_back(n);
  std::string name = state.renderer();
  if (combo("renderer", name, names)) out.sets.emplace_back("renderer", name);
  const RendererRegistry::Entry* entry = state.rendererEntry();
  if (!entry) return;
  if (entry->usesSorter()) {
    std::string sorter = state.sorter();
    if (combo("sorter", sorter, state.choices().sorters)) out.sets.emplace_back("sorter", sorter);
  }
  for (const auto& p : entry->params) {
    std::string v = state.param(p.key);
    if (combo(p.key.c_str(), v, p.values)) out.sets.emplace_back(p.key, v);
  }
}

// The transfer function (preset, opacity scale, scalar range, array), the background and
// the interactive scale.
void Panel::drawTransferFunction(ViewState& state, const FrameScheduler& frames, PanelRequests& out) {
  std::vector<std::string> presets = shippedPresetNames();
  if (!isShippedPreset(state.tfName())) presets.insert(presets.begin(), state.tfName());
  std::string tf = state.tfName();
  if (combo("tf", tf, presets)) out.sets.emplace_back("tf", tf);
  float opacity = float(state.opacityScale());
  if (ImGui::SliderFloat("opacity scale", &opacity, 0.01f, 100.0f, "%.3g", ImGuiSliderFlags_Logarithmic) &&
      opacity > 0)
    out.changes |= state.setOpacityScale(opacity);
  float range[2] = {float(state.rangeLo()), float(state.rangeHi())};
  const float speed = std::max(1e-6f, float(std::abs(state.rangeHi() - state.rangeLo())) * 0.002f);
  if (ImGui::DragFloat2("scalar range", range, speed, 0, 0, "%.4g") && range[0] <= range[1])
    out.changes |= state.setRange(range[0], range[1]);
  const Scene& scene = state.scene();
  if (ImGui::Button("data range")) out.changes |= state.setArray(scene.array);
  if (scene.mesh->arrays.size() > 1) {
    std::vector<std::string> arrays;
    for (const auto& a : scene.mesh->arrays) arrays.push_back(a.name);
    std::string array = arrays[scene.array];
    if (combo("array", array, arrays))
      out.changes |= state.setArray(std::size_t(std::find(arrays.begin(), arrays.end(), array) - arrays.begin()));
  } else {
    ImGui::Text("array: %s", arrayName(scene).c_str());
  }
  if (ImGui::CollapsingHeader("transfer-function editor", ImGuiTreeNodeFlags_DefaultOpen)) {
    TfEditorRequests e = tfEditor_.draw(state);
    out.changes |= e.changes;
    out.interacting = out.interacting || e.interacting;
    out.loadTf = e.load;
    if (!e.message.empty()) out.error = e.message;
  }
  float bg[3] = {state.background().r, state.background().g, state.background().b};
  if (ImGui::ColorEdit3("background", bg)) out.changes |= state.setBackground({bg[0], bg[1], bg[2]});
  float iscale = float(frames.interactiveScale());
  if (ImGui::SliderFloat("interactive scale", &iscale, 0.1f, 1.0f, "%.2f")) out.interactiveScale = iscale;
}

// Time controls: the step and its time, play/pause, step, loop, scrub, the rate cap.
void Panel::drawTime(ViewState& state, SeriesPlayback& series, PanelRequests& out) {
  if (!ImGui::CollapsingHeader("time", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::size_t n = series.size();
  ImGui::Text("step %zu of %zu (0..%zu), time %.6g", series.step(), n, n - 1, series.series().step(series.step()).time);
  if (ImGui::Button("|<")) {
    series.pause();
    series.goTo(0);
  }
  ImGui::SameLine();
  if (ImGui::Button("<")) series.stepBy(-1);
  ImGui::SameLine();
  if (ImGui::Button(series.playing() ? "pause" : "play ")) series.togglePlay();
  ImGui::SameLine();
  if (ImGui::Button(">")) series.stepBy(+1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) {
    series.pause();
    series.goTo(n - 1);
  }
  ImGui::SameLine();
  bool loop = state.loop();
  if (ImGui::Checkbox("loop", &loop)) out.sets.emplace_back("loop", loop ? "on" : "off");
  int k = int(series.position());
  if (ImGui::SliderInt("step", &k, 0, int(n - 1)) && k >= 0 && std::size_t(k) != series.position())
    series.goTo(std::size_t(k));
  float& rate = series.rate();
  ImGui::SliderFloat("rate", &rate, 0.0f, 60.0f, rate > 0 ? "%.1f steps/s" : "as fast as it renders");
  if (series.target()) ImGui::Text("decoding step %zu ...", *series.target());
  if (series.scanning()) ImGui::TextUnformatted("tf range: scanning every step ...");
  ImGui::Text("%s: %s", series.series().kindName().c_str(), series.series().spec().c_str());
  ImGui::Separator();
}

// Iso-surfaces: add, remove, drag the value; colour, opacity; the light; volume on/off.
void Panel::drawIso(ViewState& state, PanelRequests& out) {
  if (!ImGui::CollapsingHeader("iso-surfaces", isoOpen_ ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  const Scene& scene = state.scene();
  std::vector<IsoSurface> surfaces = scene.isoSurfaces;
  Light light = scene.light;
  bool changed = false;
  bool volume = scene.volume;
  if (ImGui::Checkbox("volume", &volume)) out.changes |= state.setVolume(volume);
  const auto range = scene.mesh->range(scene.array);
  const float speed = std::max(1e-6f, float(range.hi - range.lo) * 0.002f);
  int remove = -1;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    IsoSurface& iso = surfaces[i];
    ImGui::PushID(int(i));
    float value = float(iso.value);
    ImGui::PushItemWidth(110);
    if (ImGui::DragFloat("##value", &value, speed, range.lo, range.hi, "%.5g")) {
      iso.value = value;
      changed = true;
    }
    ImGui::SameLine();
    float rgb[3] = {float(iso.color.r), float(iso.color.g), float(iso.color.b)};
    if (ImGui::ColorEdit3("##colour", rgb, ImGuiColorEditFlags_NoInputs)) {
      iso.color = {rgb[0], rgb[1], rgb[2]};
      changed = true;
    }
    ImGui::SameLine();
    float opacity = float(iso.opacity);
    ImGui::PushItemWidth(70);
    if (ImGui::SliderFloat("##opacity", &opacity, 0.f, 1.f, "a %.2f")) {
      iso.opacity = opacity;
      changed = true;
    }
    ImGui::PopItemWidth();
    ImGui::PopItemWidth();
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = int(i);
    ImGui::PopID();
  }
  if (remove >= 0) {
    surfaces.erase(surfaces.begin() + remove);
    changed = true;
  }
  if (ImGui::Button("add iso-surface")) {
    IsoSurface iso;
    iso.value = 0.5 * (double(range.lo) + double(range.hi));
    iso.color = isoPaletteColor(surfaces.size());
    surfaces.push_back(iso);
    changed = true;
  }
  bool head = light.headlight;
  if (ImGui::Checkbox("headlight", &head)) {
    light.headlight = head;
    if (!head) light.position = scene.camera.position;
    changed = true;
  }
  if (!light.headlight) {
    float p[3] = {float(light.position.x), float(light.position.y), float(light.position.z)};
    const float step = std::max(1e-6f, float(scene.mesh->bounds().radius()) * 0.01f);
    if (ImGui::DragFloat3("light position", p, step)) {
      light.position = {p[0], p[1], p[2]};
      changed = true;
    }
    if (ImGui::Button("light at the camera")) {
      light.position = scene.camera.position;
      changed = true;
    }
  }
  if (surfaces.empty() && !scene.volume) ImGui::TextUnformatted("(nothing to draw)");
  if (changed) out.changes |= state.setIsoSurfaces(std::move(surfaces)) | state.setLight(light);
}

// What the last frame did: its size and scale, the renderer's phases and counters, the
// series' loading, and the visibility check of the current order.
void Panel::drawFrame(const ViewState& state, const SeriesPlayback* series, const FrameScheduler& frames,
                      const FrameInfo& frame, PanelRequests& out) {
  if (!ImGui::CollapsingHeader("frame", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Scene& scene = state.scene();
  ImGui::Text("%d x %d at scale %.2f%s", int(std::lround(scene.width * frame.scale)),
              int(std::lround(scene.height * frame.scale)), frame.scale, frames.interacting() ? " (moving)" : "");
  for (const auto& [phase, sec] : frame.stats.phases) ImGui::Text("%-10s %8.2f ms", phase.c_str(), sec * 1e3);
  ImGui::Text("%-10s %8.2f ms  (the renderer's wall time)", "render", frame.renderSeconds * 1e3);
  ImGui::Text("%-10s %8.2f ms  (composite + texture upload)", "present", frame.presentSeconds * 1e3);
  if (series) {
    ImGui::Text("%-10s %8.2f ms  (step %zu: shown late by, waiting for the loader)", "io wait",
                series->ioWait() * 1e3, series->step());
    ImGui::Text("%-10s %8.2f ms  (the loader thread's read + decode)", "decode", series->decode() * 1e3);
    if (series->topologyChanges() > 0) ImGui::Text("topology changes %d", series->topologyChanges());
  }
  for (const auto& [counter, v] : frame.stats.counters) ImGui::Text("%s: %.10g", counter.c_str(), v);
  ImGui::Text("frames rendered %d (%d reduced), window frames %d", frame.rendered, frame.reduced,
              frame.windowFrames);
  ImGui::Text("cells %zu", scene.mesh->cellCount());
  if (ImGui::Button("count visibility violations")) {
    try {
      countViolations(state);
    } catch (const Error& e) {
      out.error = e.what();
    }
  }
  if (!violations_.empty()) ImGui::TextUnformatted(violations_.c_str());
}

void Panel::countViolations(const ViewState& state) {
  const std::string name = state.sorter();
  if (name.empty()) {
    violations_ = "this renderer draws in no sorted order";
    return;
  }
  const auto v = countSorterViolations(name, *state.scene().mesh, sortViewFrom(state.scene().camera));
  violations_ = !v ? name + ": not counted (a GL sorter; it sorts the same centroid keys as radix)"
                   : name + ": " + std::to_string(v->faces) + " interior faces in the wrong order" +
                         (v->exact ? " (exact for this mesh and view)" : "");
}

}  // namespace ptvr::viewer
