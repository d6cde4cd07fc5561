#include "viewer/ViewState.h"

#include <algorithm>
#include <cmath>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "viewer/CameraControl.h"
#include "io/TransferFunctionFile.h"
#include "render/RendererParams.h"
#include "scene/IsoOptionText.h"

namespace ptvr::viewer {

ViewState::ViewState(const ViewStart& start, ViewChoices choices)
    : scene_(start.scene), defaultCamera_(start.defaultCamera), tfName_(start.tfName),
      nodes_(start.tfNodes ? *start.tfNodes : loadTransferFunctionNodes(start.tfName)),
      baseTf_(start.scene.tf), unitDistance_(start.scene.tf.unitDistance()), rangeLo_(start.scene.tf.lo()),
      rangeHi_(start.scene.tf.hi()), background_(start.background), renderer_(start.renderer),
      rendererOptions_(start.rendererOptions), arrayGiven_(start.arrayGiven), choices_(std::move(choices)) {
  if (!choices_.renderers) throw Error("ViewState: no renderer declaration");
  if (!scene_.mesh) throw Error("ViewState: no mesh");
}

Changes ViewState::set(const std::string& key, const std::string& value) {
  checkSet(*choices_.renderers, key, value);
  if (key == "tf") return setTf(value);
  if (key == "sorter") return setSorter(value);
  if (key == "renderer") return setRenderer(value);
  if (key == "opacity") return setOpacityScale(parseOpacityScale(value));
  if (key == "moving") return setMoving(parseOnOff(key, value));
  if (key == "volume") return setVolume(parseOnOff(key, value));
  if (key == "loop") return setLoop(parseOnOff(key, value));
  if (key == "iso")
    return setIsoSurfaces(value == "none" ? std::vector<IsoSurface>{} : parseIsoSurfaces("set iso", value));
  if (key == "light") return setLight(parseLight("set light", value));
  return setParam(key, value);  // checkSet knows no other keys
}

Changes ViewState::applyTf() {
  TransferFunction tf = baseTf_;
  tf.rescale(rangeLo_, rangeHi_);
  // The opacity scale multiplies every attenuation a / D, i.e. divides D.
  tf.setUnitDistance(unitDistance_ / opacityScale_);
  scene_.tf = std::move(tf);
  return kImage;
}

Changes ViewState::setTf(const std::string& nameOrFile) {
  TransferFunctionNodes nodes = loadTransferFunctionNodes(nameOrFile);  // Error names the preset
  if (nodes.name.empty()) nodes.name = nameOrFile;
  return adoptTf(std::move(nodes), nameOrFile, false);
}

Changes ViewState::loadTf(const std::string& path, const std::string& presetName) {
  if (presetName.empty()) return setTf(path);
  // --tf reads a list file's first preset: another one counts as an edit, which
  // camera-out saves to a file of its own.
  return adoptTf(readParaViewPresetNodes(path, presetName), path, true);
}

Changes ViewState::adoptTf(TransferFunctionNodes nodes, const std::string& tfName, bool edited) {
  TransferFunction tf = nodes.build();  // Error: nothing changes
  undo_.push_back(snapshot());
  redo_.clear();
  nodes_ = std::move(nodes);
  baseTf_ = std::move(tf);
  tfName_ = tfName;
  tfEdited_ = edited;
  return applyTf();
}

TransferFunctionNodes ViewState::tfNodes() const {
  TransferFunctionNodes n = nodes_;
  n.rescale(rangeLo_, rangeHi_);
  return n;
}

Changes ViewState::commitTf(TransferFunctionNodes dataNodes) {
  TransferFunction tf = dataNodes.build();  // Error: nothing changes
  nodes_ = std::move(dataNodes);
  baseTf_ = std::move(tf);
  rangeLo_ = nodes_.lo();
  rangeHi_ = nodes_.hi();
  tfEdited_ = true;
  return applyTf();
}

Changes ViewState::setTfNodes(TransferFunctionNodes nodes, bool continues) {
  const TfSnapshot before = snapshot();
  const Changes c = commitTf(std::move(nodes));
  if (!continues || undo_.empty()) undo_.push_back(before);
  redo_.clear();
  return c;
}

Changes ViewState::editTf(const TfEdit& edit) {
  using Op = TfEdit::Op;
  if (edit.op == Op::Undo) return undoTf();
  if (edit.op == Op::Redo) return redoTf();
  if (edit.op == Op::Save) return saveTf(edit.path);
  if (edit.op == Op::Load) return loadTf(edit.path, edit.name);
  TransferFunctionNodes nodes = tfNodes();
  applyTfEdit(nodes, edit);
  return setTfNodes(std::move(nodes));
}

void ViewState::restore(const TfSnapshot& s) {
  TransferFunction tf = s.nodes.build();
  nodes_ = s.nodes;
  baseTf_ = std::move(tf);
  rangeLo_ = s.lo;
  rangeHi_ = s.hi;
  tfEdited_ = true;
}

Changes ViewState::undoTf() {
  if (undo_.empty()) throw Error("tf undo: nothing to undo");
  redo_.push_back(snapshot());
  restore(undo_.back());
  undo_.pop_back();
  return applyTf();
}

Changes ViewState::redoTf() {
  if (redo_.empty()) throw Error("tf redo: nothing to redo");
  undo_.push_back(snapshot());
  restore(redo_.back());
  redo_.pop_back();
  return applyTf();
}

Changes ViewState::saveTf(const std::string& path) {
  writeParaViewPreset(tfNodes(), path);  // Error names the file
  tfName_ = path;
  tfEdited_ = false;
  return kNoChange;
}

Changes ViewState::setRangeToVisible() {
  const TetMesh& mesh = *scene_.mesh;
  const auto r = mesh.range(scene_.array);
  if (mesh.arrays.empty() || mesh.arrays[scene_.array].values.empty()) return setRange(r.lo, r.hi);
  const glm::dmat4 clip = scene_.camera.projectionMatrix(double(scene_.width) / double(scene_.height)) *
                          scene_.camera.viewMatrix();
  const auto& values = mesh.arrays[scene_.array].values;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::dvec4 p = clip * glm::dvec4(mesh.worldPosition(std::uint32_t(v)), 1.0);
    if (p.w <= 0 || std::abs(p.x) > p.w || std::abs(p.y) > p.w || std::abs(p.z) > p.w) continue;
    lo = std::min(lo, double(values[v]));
    hi = std::max(hi, double(values[v]));
  }
  return lo <= hi ? setRange(lo, hi) : setRange(r.lo, r.hi);
}

Changes ViewState::setOpacityScale(double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw Error("set opacity: the scale must be a positive finite number, got " + std::to_string(scale));
  opacityScale_ = scale;
  return applyTf();
}

Changes ViewState::setRange(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
    throw Error("scalar range: [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "] is not a finite range with lo <= hi");
  rangeLo_ = lo;
  rangeHi_ = hi;
  return applyTf();
}

Changes ViewState::setArray(std::size_t index) {
  if (index >= scene_.mesh->arrays.size())
    throw Error("array: index " + std::to_string(index) + " out of range; the mesh has " +
                std::to_string(scene_.mesh->arrays.size()) + " arrays");
  scene_.array = index;
  const auto r = scene_.mesh->range(index);
  return setRange(r.lo, r.hi);
}

const RendererRegistry::Entry* ViewState::rendererEntry() const {
  const auto it = choices_.renderers->find(renderer_);
  return it == choices_.renderers->end() ? nullptr : &it->second;
}

Changes ViewState::setRenderer(const std::string& name) {
  if (!choices_.renderers->count(name)) {
    std::vector<std::string> names;
    for (const auto& [n, e] : *choices_.renderers) names.push_back(n);
    throw Error("renderer: unknown renderer '" + name + "'; valid: " + joinNames(names));
  }
  renderer_ = name;
  return kRenderer;
}

Changes ViewState::setSorter(const std::string& name) {
  if (std::find(choices_.sorters.begin(), choices_.sorters.end(), name) == choices_.sorters.end())
    throw Error("sorter: unknown sorter '" + name + "'; valid: " + joinNames(choices_.sorters));
  rendererOptions_.sorter = name;
  return kRenderer;
}

Changes ViewState::setParam(const std::string& key, const std::string& value) {
  std::vector<std::string> valid = declaredValues(*choices_.renderers, key);
  std::string owner;
  if (const auto* entry = rendererEntry())
    if (const RendererParam* p = findParam(entry->params, key)) {
      valid = p->values;
      owner = " for renderer " + renderer_;
    }
  if (valid.empty())
    throw Error("set: '" + key + "' is no renderer parameter; valid: " +
                joinNames(declaredKeys(*choices_.renderers)));
  if (std::find(valid.begin(), valid.end(), value) == valid.end())
    throw Error("set " + key + ": unknown value '" + value + "'" + owner + "; valid: " + joinNames(valid));
  rendererOptions_.params[key] = value;
  return kRenderer;
}

Changes ViewState::setIsoSurfaces(std::vector<IsoSurface> surfaces) {
  scene_.isoSurfaces = std::move(surfaces);
  return kImage;
}

Changes ViewState::setLight(const Light& light) {
  scene_.light = light;
  return kImage;
}

Changes ViewState::setVolume(bool on) {
  scene_.volume = on;
  return kImage;
}

Changes ViewState::setBackground(glm::vec3 rgb) {
  for (int k = 0; k < 3; ++k)
    if (!(rgb[k] >= 0.0f && rgb[k] <= 1.0f)) throw Error("background: components must lie in [0,1]");
  background_ = rgb;
  return kComposite;
}

Changes ViewState::setLoop(bool on) {
  loop_ = on;
  return kLoop;
}

Changes ViewState::setMoving(bool on) {
  moving_ = on;
  return kMoving;
}

Changes ViewState::cameraChanged() {
  scene_.camera.resetClippingRange(scene_.mesh->bounds());
  return kImage;
}

Changes ViewState::orbit(double azimuthDegrees, double elevationDegrees) {
  viewer::orbit(scene_.camera, azimuthDegrees, elevationDegrees);
  return cameraChanged();
}

Changes ViewState::pan(double dx, double dy) {
  viewer::pan(scene_.camera, dx, dy, double(scene_.width) / double(scene_.height));
  return cameraChanged();
}

Changes ViewState::zoom(double factor) {
  viewer::zoom(scene_.camera, factor);
  return cameraChanged();
}

Changes ViewState::resetCamera() {
  scene_.camera = defaultCamera_;
  return cameraChanged();
}

Changes ViewState::setSize(int width, int height) {
  if (width == scene_.width && height == scene_.height) return kNoChange;
  scene_.width = width;
  scene_.height = height;
  return kImage;
}

Changes ViewState::showMesh(const TetMesh& mesh, bool topologyChanged) {
  scene_.mesh = &mesh;
  return topologyChanged ? cameraChanged() : kImage;
}

std::string ViewState::sorter() const {
  const auto* entry = rendererEntry();
  if (!entry || !entry->usesSorter()) return "";
  return rendererOptions_.sorter.empty() ? entry->defaultSorter : rendererOptions_.sorter;
}

std::string ViewState::param(const std::string& key) const {
  const auto* entry = rendererEntry();
  if (!entry) throw Error("ViewState::param: unknown renderer '" + renderer_ + "'");
  return paramValue(renderer_, entry->params, rendererOptions_.params, key);
}

RendererOptions ViewState::rendererOptionsToCreate() const {
  RendererOptions ro = rendererOptions_;
  if (const auto* entry = rendererEntry()) {
    std::map<std::string, std::string> params;
    for (const auto& p : entry->params)
      if (const auto v = ro.params.find(p.key); v != ro.params.end()) params[p.key] = v->second;
    ro.params = params;
    if (!entry->usesSorter()) ro.sorter.clear();
  }
  return ro;
}

scene::ViewArgs ViewState::viewArgs(bool series) const {
  scene::ViewArgs v;
  v.scene = &scene_;
  v.arrayGiven = arrayGiven_;
  v.tf = tfName_;
  v.renderer = renderer_;
  v.rendererOptions = rendererOptions_;
  v.background = background_;
  v.series = series;
  return v;
}

}  // namespace ptvr::viewer
