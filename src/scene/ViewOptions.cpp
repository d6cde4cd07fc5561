#include "scene/ViewOptions.h"

#include <cmath>
#include <functional>

#include "core/Error.h"
#include "io/TransferFunctionFile.h"
#include "scene/IsoOptionText.h"
#include "scene/OptionParse.h"

namespace ptvr::scene {

std::string defaultRenderer() { return kAutoRenderer; }

void resolveRenderer(ViewOptions& view) {
  if (view.renderer != kAutoRenderer) return;
  const RendererChoice choice = RendererRegistry::instance().choose(makeRendererOptions(view));
  view.renderer = choice.renderer;
  view.rendererChoice = choice.why;
}

RendererOptions makeRendererOptions(const ViewOptions& view) {
  RendererOptions ro = view.rendererOptions;
  for (const auto& [key, value] : view.rendererParams) ro.params[key] = value;
  return ro;
}

TetMesh loadMesh(const MeshOptions& mesh, ArraysNeeded needed) {
  ReadOptions ro;
  ro.firstArrayOnly = needed == ArraysNeeded::Mapped;
  ro.format = mesh.format;
  ro.qFile = mesh.qFile;
  ro.timeStep = mesh.timeStep;
  ro.sanitize = mesh.sanitize;
  if (!mesh.array.empty()) ro.arrays = {mesh.array};
  return readMesh(mesh.path, ro);
}

SeriesOptions seriesOptions(const MeshOptions& mesh) {
  SeriesOptions so;
  so.read.format = mesh.format;
  so.read.qFile = mesh.qFile;
  so.read.sanitize = mesh.sanitize;
  so.array = mesh.array;
  return so;
}

void checkTfRange(const std::string& tfRange, const TfOptions& tf) {
  if (tfRange == "fixed" && isShippedPreset(tf.tf) && !tf.scalarRange)
    throw Error("--tf-range fixed: the shipped preset '" + tf.tf +
                "' has no data range of its own; give --scalar-range lo,hi or a transfer-function file");
  if (tfRange == "global" && tf.scalarRange)
    throw Error("--tf-range global: contradicts --scalar-range (which fixes the range)");
}

namespace {

// The scene for a mesh of these bounds and cells whose mapped array (scene.array, set by
// the caller) has the range `range()` (asked only when a preset is fitted to the data).
Scene makeSceneFor(Scene scene, const Bounds& b, std::size_t cellCount, const std::function<ScalarRange()>& range,
                   const ViewOptions& view) {
  std::tie(scene.width, scene.height) = parseSize("--size", view.size);

  // Transfer function: a shipped preset is defined on [0,1] and fitted to the data range
  // (as ParaView applies a preset); a file is in data units as written. --scalar-range
  // rescales either.
  const auto& t = view.tf;
  if (t.function) {
    scene.tf = *t.function;
  } else {
    try {
      scene.tf = loadTransferFunction(t.tf);
    } catch (const Error& e) {
      throw Error(std::string("--tf: ") + e.what());
    }
  }
  const bool isPreset = t.function ? t.fitToData : isShippedPreset(t.tf);
  if (t.scalarRange) {
    const auto [lo, hi] = parsePair("--scalar-range", *t.scalarRange);
    if (!(lo <= hi)) throw Error("--scalar-range: '" + *t.scalarRange + "': lo must not exceed hi");
    scene.tf.rescale(lo, hi);
  } else if (isPreset) {
    const auto r = range();
    // A constant array (lo = hi) would put every breakpoint of the preset on its one value:
    // a step there, which rounding of the interpolated scalar crosses at random (speckle).
    // The preset is centred on the value instead, ±1% of it (or of 1), so that float
    // rounding of the scalar (~1e-7 of it) moves it by ~1e-5 of the preset: the volume
    // shows the preset's middle.
    if (r.lo == r.hi) {
      const double half = std::max(std::abs(double(r.lo)), 1.0) * 1e-2;
      scene.tf.rescale(double(r.lo) - half, double(r.hi) + half);
    } else {
      scene.tf.rescale(r.lo, r.hi);
    }
  }
  if (t.unitDistance) {
    scene.tf.setUnitDistance(*t.unitDistance);
  } else {
    const double cells = std::max<double>(1.0, double(cellCount));
    const double diag = 2.0 * b.radius();
    scene.tf.setUnitDistance(diag > 0 ? diag / std::cbrt(cells) : 1.0);
  }

  // Camera: explicit position/focal point/view-up replace the reset view; azimuth,
  // elevation (+ orthogonalize) and zoom then apply in vtkCamera's order.
  const auto& c = view.camera;
  for (const auto& [option, value] : {std::pair{"--azimuth", c.azimuth}, std::pair{"--elevation", c.elevation},
                                      std::pair{"--zoom", c.zoom}})
    if (!std::isfinite(value)) throw Error(std::string(option) + ": the value is not a finite number");
  if (!(c.zoom > 0)) throw Error("--zoom: " + std::to_string(c.zoom) + " must be positive");
  if (c.viewAngle && !(*c.viewAngle > 0 && *c.viewAngle < 180))
    throw Error("--view-angle: must lie in (0, 180) degrees");
  if (c.parallelScale && !(std::isfinite(*c.parallelScale) && *c.parallelScale > 0))
    throw Error("--parallel-scale: must be a positive finite number");
  Camera cam = Camera::reset(b, double(scene.width) / double(scene.height));
  if (c.position) cam.position = parseVec3("--camera-position", *c.position);
  if (c.focalPoint) cam.focalPoint = parseVec3("--focal-point", *c.focalPoint);
  if (c.viewUp) cam.viewUp = parseVec3("--view-up", *c.viewUp);
  if (c.viewAngle) cam.viewAngle = *c.viewAngle;
  cam.parallel = c.parallel;
  if (c.parallelScale) cam.parallelScale = *c.parallelScale;
  if (glm::length(cam.focalPoint - cam.position) == 0)
    throw Error("--camera-position: the camera position equals the focal point");
  if (glm::length(glm::cross(cam.focalPoint - cam.position, cam.viewUp)) == 0)
    throw Error("--view-up: the view-up is parallel to the direction of projection");
  if (c.azimuth != 0) cam.azimuth(c.azimuth);
  if (c.elevation != 0) cam.elevation(c.elevation);
  if (c.zoom != 1) cam.zoom(c.zoom);
  // VTK's OrthogonalizeViewUp after Elevation (zoom leaves the view-up alone); also makes
  // an explicit --view-up perpendicular to the direction of projection.
  cam.orthogonalizeViewUp();
  if (c.clippingRange) {
    const auto [n, f] = parsePair("--clipping-range", *c.clippingRange);
    if (!(n > 0 && n < f)) throw Error("--clipping-range: '" + *c.clippingRange + "': need 0 < near < far");
    cam.nearClip = n;
    cam.farClip = f;
  } else {
    cam.resetClippingRange(b);
  }
  scene.camera = cam;

  scene.isoSurfaces = parseIsoSurfaces("--iso", view.iso.iso);
  scene.light = parseLight("--light", view.iso.light);
  scene.volume = view.iso.volume != "off";
  if (!scene.volume && scene.isoSurfaces.empty())
    throw Error("--volume off: there is nothing to draw without --iso");
  return scene;
}

}  // namespace

Scene makeScene(const TetMesh& mesh, const ViewOptions& view) {
  Scene scene;
  scene.mesh = &mesh;
  scene.array = mesh.arrayIndex(view.mesh.array);
  const std::size_t array = scene.array;
  return makeSceneFor(std::move(scene), mesh.bounds(), mesh.cellCount(), [&] { return mesh.range(array); }, view);
}

Scene makeScene(const MeshSummary& summary, const ViewOptions& view) {
  Scene scene;
  scene.array = summary.arrayIndex(view.mesh.array);
  const std::size_t array = scene.array;
  return makeSceneFor(std::move(scene), summary.bounds, summary.cells, [&] { return summary.ranges.at(array); },
                      view);
}

}  // namespace ptvr::scene
