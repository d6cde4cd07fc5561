#include "cli/Options.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "sort/Sorter.h"

namespace ptvr::cli {

namespace {

std::vector<double> parseNumbers(const std::string& option, const std::string& text,
                                 std::size_t count) {
  std::vector<double> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw Error(option + ": '" + text + "' is not a list of " + std::to_string(count) +
                  " finite numbers separated by commas");
    out.push_back(v);
  }
  if (out.size() != count)
    throw Error(option + ": '" + text + "' has " + std::to_string(out.size()) + " numbers, expected " +
                std::to_string(count));
  return out;
}

}  // namespace

glm::dvec3 parseVec3(const std::string& option, const std::string& text) {
  const auto v = parseNumbers(option, text, 3);
  return {v[0], v[1], v[2]};
}

std::pair<double, double> parsePair(const std::string& option, const std::string& text) {
  const auto v = parseNumbers(option, text, 2);
  return {v[0], v[1]};
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text) {
  std::string t = text;
  for (auto& c : t)
    if (c == 'x' || c == 'X') c = ',';
  const auto v = parseNumbers(option, t, 2);
  for (double d : v)
    if (d < 1 || d > 16384 || d != std::floor(d))
      throw Error(option + ": '" + text + "': width and height must be whole numbers in 1..16384");
  return {int(v[0]), int(v[1])};
}

glm::dvec3 parseBackground(const std::string& text) {
  const auto c = parseVec3("--background", text);
  for (int k = 0; k < 3; ++k)
    if (c[k] < 0 || c[k] > 1) throw Error("--background: '" + text + "': components must lie in [0,1]");
  return c;
}

std::string defaultRenderer() {
  const auto names = RendererRegistry::instance().names();
  for (const char* preferred : {"hapt", "reference"})
    for (const auto& n : names)
      if (n == preferred) return n;
  return names.empty() ? std::string() : names.front();
}

void addMeshOptions(CLI::App& app, MeshOptions& mesh) {
  app.add_option("mesh", mesh.path,
                 "Mesh file (" + joinNames(supportedFormats()) + "); for PLOT3D the xyz file")
      ->required();
  app.add_option("--q", mesh.qFile, "PLOT3D solution (q) file; makes the mesh PLOT3D");
  app.add_option("--format", mesh.format, "Override the format guessed from the extension");
  app.add_option("--array", mesh.array, "Point scalar array to map (default: the first one)");
  app.add_option("--time-step", mesh.timeStep, "Time step to load from multi-step files")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--sanitize", mesh.sanitize,
               "Repair bad input instead of refusing it: drop cells using vertices with NaN/Inf "
               "coordinates or values, merge coincident vertices with equal values, drop cells "
               "that repeat a vertex or duplicate another, remove unused vertices (counts in "
               "`ptvr info`'s reader notes)");
}

void addViewOptions(CLI::App& app, ViewOptions& view) {
  addMeshOptions(app, view.mesh);
  auto& c = view.camera;
  const char* cam = "Camera (vtkCamera semantics)";
  app.add_option("--azimuth", c.azimuth, "Rotate about the view-up through the focal point (degrees)")
      ->group(cam);
  app.add_option("--elevation", c.elevation,
                 "Rotate about direction x view-up (degrees), then orthogonalize the view-up")
      ->group(cam);
  app.add_option("--zoom", c.zoom, "Divide the view angle (or parallel scale) by Z")
      ->check(CLI::PositiveNumber)->group(cam);
  app.add_option("--camera-position", c.position, "Explicit camera position x,y,z")->group(cam);
  app.add_option("--focal-point", c.focalPoint, "Explicit focal point x,y,z")->group(cam);
  app.add_option("--view-up", c.viewUp, "Explicit view-up x,y,z")->group(cam);
  app.add_option("--view-angle", c.viewAngle, "Vertical view angle in degrees (default 30)")
      ->check(CLI::Range(0.01, 179.0))->group(cam);
  app.add_flag("--parallel", c.parallel, "Orthographic projection")->group(cam);
  app.add_option("--parallel-scale", c.parallelScale,
                 "Half the view height in world units (default: bounds radius)")
      ->check(CLI::PositiveNumber)->group(cam);
  app.add_option("--clipping-range", c.clippingRange,
                 "near,far distances along the view direction (default: fit the bounds)")
      ->group(cam);

  auto& t = view.tf;
  const char* tfg = "Transfer function";
  app.add_option("--tf", t.tf,
                 "ParaView colour-map preset JSON file, or a shipped preset (" +
                     joinNames(TransferFunction::presetNames()) +
                     "); shipped presets are fitted to the array's range")
      ->capture_default_str()->group(tfg);
  app.add_option("--scalar-range", t.scalarRange, "lo,hi: rescale the transfer function to this range")
      ->group(tfg);
  app.add_option("--unit-distance", t.unitDistance,
                 "Opacity a means attenuation a/D per world unit (VTK's unstructured-grid "
                 "mappers); default: bounds diagonal / cbrt(cells)")
      ->check(CLI::PositiveNumber)->group(tfg);

  const char* isog = "Iso-surfaces";
  app.add_option("--iso", view.iso.iso,
                 "Iso-surfaces of the mapped array: v1[:colour[:opacity]],v2,... (any number; "
                 "colour a name or #rrggbb, default from a palette; opacity in [0,1], default 1)")
      ->group(isog);
  app.add_option("--light", view.iso.light,
                 "Light for the iso-surfaces: headlight (at the camera) or x,y,z (world "
                 "position), optionally :ambient,diffuse,specular,shininess; or none (the "
                 "surfaces' own colour, unshaded: no gradients are computed)")
      ->capture_default_str()->group(isog);
  app.add_option("--volume", view.iso.volume,
                 "on: the volume and the iso-surfaces; off: the iso-surfaces alone")
      ->capture_default_str()->check(CLI::IsMember({"on", "off"}))->group(isog);

  const char* out = "Output";
  app.add_option("--size", view.size, "Image size W,H")->capture_default_str()->group(out);
  app.add_option("--background", view.background, "Background r,g,b in [0,1] for PNG output")
      ->capture_default_str()->group(out);
  view.renderer = defaultRenderer();
  std::string renderers;
  for (const auto& [n, e] : RendererRegistry::instance().entries())
    renderers += "\n    " + n + ": " + e.description;
  app.add_option("--renderer", view.renderer, "Renderer:" + renderers)
      ->capture_default_str()->group(out);
  app.add_option("--backend", view.rendererOptions.backend, "Headless GL backend: egl or osmesa")
      ->capture_default_str()->group(out);
  std::vector<std::string> defaults;
  for (const auto& [n, e] : RendererRegistry::instance().entries())
    if (e.usesSorter()) defaults.push_back(e.defaultSorter + " for " + n);
  app.add_option("--sorter", view.rendererOptions.sorter,
                 "Visibility sorter for renderers that draw in order: " + joinNames(sorterNames()) +
                     " (default: " + (defaults.empty() ? "none" : joinNames(defaults)) + ")")
      ->group(out);
  app.add_option("--interp", view.interp,
                 "hapt: how the thick vertex's values reach each fragment: exact (per-pixel "
                 "ray through the tetrahedron, default) or hapt (interpolated as HAPT does)")
      ->group(out);
  app.add_option("--integrate", view.integrate,
                 "hapt: segment integration: ppi (partial pre-integration, Psi evaluated in "
                 "the shader, default), table (Psi from a 512x512 table), preint (classic "
                 "pre-integration table over front scalar, back scalar and length, rebuilt "
                 "when the transfer function changes), linear (average tau)")
      ->group(out);
  app.add_option("--cull", view.cull,
                 "hapt: on (default) leaves out, before sorting and drawing, cells whose "
                 "scalar range has zero opacity under the transfer function (and holds no "
                 "iso-value) and blocks of cells outside the view frustum; off draws all")
      ->group(out);
  app.add_option("--threads", view.rendererOptions.threads, "CPU threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)->group(out);
  app.add_flag("--stats", view.stats, "Print what the frame did (phases, counters)")->group(out);
}

RendererOptions makeRendererOptions(const ViewOptions& view) {
  RendererOptions ro = view.rendererOptions;
  for (const auto& [key, value] : {std::pair{"interp", &view.interp},
                                   std::pair{"integrate", &view.integrate},
                                   std::pair{"cull", &view.cull}})
    if (!value->empty()) ro.params[key] = *value;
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
  if (tfRange == "fixed" && TransferFunction::isPresetName(tf.tf) && !tf.scalarRange)
    throw Error("--tf-range fixed: the shipped preset '" + tf.tf +
                "' has no data range of its own; give --scalar-range lo,hi or a transfer-function file");
  if (tfRange == "global" && tf.scalarRange)
    throw Error("--tf-range global: contradicts --scalar-range (which fixes the range)");
}

Scene makeScene(const TetMesh& mesh, const ViewOptions& view) {
  Scene scene;
  scene.mesh = &mesh;
  scene.array = mesh.arrayIndex(view.mesh.array);
  std::tie(scene.width, scene.height) = parseSize("--size", view.size);

  // Transfer function: a shipped preset is defined on [0,1] and fitted to the data range
  // (as ParaView applies a preset); a file is in data units as written. --scalar-range
  // rescales either.
  const auto& t = view.tf;
  try {
    scene.tf = TransferFunction::load(t.tf);
  } catch (const Error& e) {
    throw Error(std::string("--tf: ") + e.what());
  }
  const bool isPreset = TransferFunction::isPresetName(t.tf);
  if (t.scalarRange) {
    const auto [lo, hi] = parsePair("--scalar-range", *t.scalarRange);
    if (!(lo <= hi)) throw Error("--scalar-range: '" + *t.scalarRange + "': lo must not exceed hi");
    scene.tf.rescale(lo, hi);
  } else if (isPreset) {
    const auto r = mesh.range(scene.array);
    scene.tf.rescale(r.lo, r.hi);
  }
  const Bounds& b = mesh.bounds();
  if (t.unitDistance) {
    scene.tf.setUnitDistance(*t.unitDistance);
  } else {
    const double cells = std::max<double>(1.0, double(mesh.cellCount()));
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

}  // namespace ptvr::cli
