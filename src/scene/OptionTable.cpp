#include "scene/OptionTable.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "bricks/BrickBudget.h"
#include "core/Error.h"
#include "core/JoinNames.h"
#include "io/MeshReader.h"
#include "io/TransferFunctionFile.h"
#include "scene/OptionParse.h"
#include "sort/Sorter.h"

namespace ptvr::scene {

namespace {

// --- the parsers a row is made of; each names `--key` in its errors ------------------

double number(const std::string& key, const std::string& text) {
  const std::optional<double> v = finiteNumber(text);
  if (!v) throw Error("--" + key + ": '" + text + "' is not a finite number");
  return *v;
}

double positive(const std::string& key, const std::string& text) {
  const double v = number(key, text);
  if (!(v > 0)) throw Error("--" + key + ": '" + text + "' must be positive");
  return v;
}

int count(const std::string& key, const std::string& text) {
  const double v = number(key, text);
  if (v < 0 || v != std::floor(v) || v > 1e9)
    throw Error("--" + key + ": '" + text + "' must be a whole number, 0 or more");
  return int(v);
}

bool flagValue(const std::string& key, const std::string& text) {
  if (text.empty() || text == "on" || text == "true" || text == "1") return true;
  if (text == "off" || text == "false" || text == "0") return false;
  throw Error("--" + key + ": '" + text + "': a flag is on or off");
}

template <class Target, class Field>
std::function<void(Target&, const std::string&)> text(Field field) {
  return [field](Target& t, const std::string& s) { field(t) = s; };
}

}  // namespace

std::vector<MeshOptionRow> meshOptionRows() {
  using M = MeshOptions;
  return {
      {"q", "Mesh", "PLOT3D solution (q) file; makes the mesh PLOT3D", false, "FILE", "",
       text<M>([](M& m) -> auto& { return m.qFile; })},
      {"format", "Mesh", "Override the format guessed from the extension (" + joinNames(supportedFormats()) + ")",
       false, "NAME", "", text<M>([](M& m) -> auto& { return m.format; })},
      {"array", "Mesh", "Point scalar array to map (default: the first one)", false, "NAME", "",
       text<M>([](M& m) -> auto& { return m.array; })},
      {"time-step", "Mesh", "Time step to load from multi-step files", false, "N", "0",
       [](M& m, const std::string& s) { m.timeStep = count("time-step", s); }},
      {"sanitize", "Mesh",
       "Repair bad input instead of refusing it: drop cells using vertices with NaN/Inf "
       "coordinates or values, merge coincident vertices with equal values, drop cells "
       "that repeat a vertex or duplicate another, remove unused vertices (counts in "
       "`ptvr info`'s reader notes)",
       true, "", "", [](M& m, const std::string& s) { m.sanitize = flagValue("sanitize", s); }},
  };
}

std::vector<BrickOptionRow> brickOptionRows() {
  using B = bricks::BudgetOptions;
  const std::string group = "Bricks";
  return {
      {"brick-cells", group,
       "Cut the mesh into bricks (disjoint boxes, cells clipped exactly at their faces) of at most N cells "
       "each, drawn one by one in visibility order",
       false, "N", "",
       [](B& b, const std::string& s) {
         const double v = number("brick-cells", s);
         if (!(v >= 1) || v != std::floor(v) || v > 1e15)
           throw Error("--brick-cells: '" + s + "' must be a whole number of cells, 1 or more");
         b.brickCells = std::size_t(v);
       }},
      {"gpu-memory", group,
       "GPU memory the mesh may keep resident (e.g. 256M, 1.5G; cells and vertices counted as the GL "
       "renderers store them): a larger mesh is cut into bricks of at most half of it, and the bricks "
       "that do not stay resident stream through every frame",
       false, "SIZE", "",
       [](B& b, const std::string& s) {
         (void)bricks::parseByteSize("--gpu-memory", s);  // refused here, not at the first frame
         b.gpuMemory = s;
       }},
  };
}

std::vector<ViewOptionRow> viewOptionRows() {
  using V = ViewOptions;
  const std::string cam = "Camera (vtkCamera semantics)";
  const std::string tfg = "Transfer function";
  const std::string isog = "Iso-surfaces";
  const std::string out = "Output";
  std::string renderers =
      "\n    auto: the fastest renderer that meets the accuracy bar on this GL device, from the "
      "options given (--stats says which and why; the default)";
  for (const auto& [n, e] : RendererRegistry::instance().entries()) renderers += "\n    " + n + ": " + e.description;
  std::vector<std::string> sorterDefaults;
  for (const auto& [n, e] : RendererRegistry::instance().entries())
    if (e.usesSorter()) sorterDefaults.push_back(e.defaultSorter + " for " + n);
  std::vector<ViewOptionRow> rows = {
      {"azimuth", cam, "Rotate about the view-up through the focal point (degrees)", false, "DEGREES", "0",
       [](V& v, const std::string& s) { v.camera.azimuth = number("azimuth", s); }},
      {"elevation", cam, "Rotate about direction x view-up (degrees), then orthogonalize the view-up", false,
       "DEGREES", "0", [](V& v, const std::string& s) { v.camera.elevation = number("elevation", s); }},
      {"zoom", cam, "Divide the view angle (or parallel scale) by Z", false, "Z", "1",
       [](V& v, const std::string& s) { v.camera.zoom = positive("zoom", s); }},
      {"camera-position", cam, "Explicit camera position x,y,z", false, "X,Y,Z", "",
       text<V>([](V& v) -> auto& { return v.camera.position; })},
      {"focal-point", cam, "Explicit focal point x,y,z", false, "X,Y,Z", "",
       text<V>([](V& v) -> auto& { return v.camera.focalPoint; })},
      {"view-up", cam, "Explicit view-up x,y,z", false, "X,Y,Z", "",
       text<V>([](V& v) -> auto& { return v.camera.viewUp; })},
      {"view-angle", cam, "Vertical view angle in degrees (default 30)", false, "DEGREES", "",
       [](V& v, const std::string& s) {
         const double a = number("view-angle", s);
         if (!(a >= 0.01 && a <= 179.0)) throw Error("--view-angle: '" + s + "' must lie in [0.01, 179] degrees");
         v.camera.viewAngle = a;
       }},
      {"parallel", cam, "Orthographic projection", true, "", "",
       [](V& v, const std::string& s) { v.camera.parallel = flagValue("parallel", s); }},
      {"parallel-scale", cam, "Half the view height in world units (default: bounds radius)", false, "S", "",
       [](V& v, const std::string& s) { v.camera.parallelScale = positive("parallel-scale", s); }},
      {"clipping-range", cam, "near,far distances along the view direction (default: fit the bounds)", false,
       "NEAR,FAR", "", text<V>([](V& v) -> auto& { return v.camera.clippingRange; })},

      {"tf", tfg,
       "ParaView colour-map preset JSON file, or a shipped preset (" + joinNames(shippedPresetNames()) +
           "); shipped presets are fitted to the array's range",
       false, "FILE|PRESET", "default", text<V>([](V& v) -> auto& { return v.tf.tf; })},
      {"scalar-range", tfg, "lo,hi: rescale the transfer function to this range", false, "LO,HI", "",
       text<V>([](V& v) -> auto& { return v.tf.scalarRange; })},
      {"unit-distance", tfg,
       "Opacity a means attenuation a/D per world unit (VTK's unstructured-grid mappers); default: bounds "
       "diagonal / cbrt(cells)",
       false, "D", "", [](V& v, const std::string& s) { v.tf.unitDistance = positive("unit-distance", s); }},

      {"iso", isog,
       "Iso-surfaces of the mapped array: v1[:colour[:opacity]],v2,... (any number; colour a name or "
       "#rrggbb, default from a palette; opacity in [0,1], default 1)",
       false, "LIST", "", text<V>([](V& v) -> auto& { return v.iso.iso; })},
      {"light", isog,
       "Light for the iso-surfaces: headlight (at the camera) or x,y,z (world position), optionally "
       ":ambient,diffuse,specular,shininess; or none (the surfaces' own colour, unshaded: no gradients are "
       "computed)",
       false, "LIGHT", "headlight", text<V>([](V& v) -> auto& { return v.iso.light; })},
      {"volume", isog, "on: the volume and the iso-surfaces; off: the iso-surfaces alone", false, "on|off", "on",
       [](V& v, const std::string& s) {
         if (s != "on" && s != "off") throw Error("--volume: '" + s + "': valid: on, off");
         v.iso.volume = s;
       }},

      {"size", out, "Image size W,H", false, "W,H", "512,512",
       [](V& v, const std::string& s) {
         parseSize("--size", s);  // refused here, not only when the scene is made
         v.size = s;
       }},
      {"background", out, "Background r,g,b in [0,1] for PNG output", false, "R,G,B", "0,0,0",
       [](V& v, const std::string& s) {
         parseBackground(s);
         v.background = s;
       }},
      {"renderer", out, "Renderer:" + renderers, false, "NAME", defaultRenderer(),
       text<V>([](V& v) -> auto& { return v.renderer; })},
      {"backend", out, "Headless GL backend: egl or osmesa", false, "NAME", "egl",
       text<V>([](V& v) -> auto& { return v.rendererOptions.backend; })},
      {"sorter", out,
       "Visibility sorter for renderers that draw in order: " + joinNames(sorterNames()) + " (default: " +
           (sorterDefaults.empty() ? std::string("none") : joinNames(sorterDefaults)) + ")",
       false, "NAME", "", text<V>([](V& v) -> auto& { return v.rendererOptions.sorter; })},
      {"threads", out, "CPU threads (0 = all cores)", false, "N", "0",
       [](V& v, const std::string& s) { v.rendererOptions.threads = count("threads", s); }},
      {"stats", out, "Print what the frame did (phases, counters)", true, "", "",
       [](V& v, const std::string& s) { v.stats = flagValue("stats", s); }},
  };
  for (BrickOptionRow& b : brickOptionRows())
    rows.push_back({b.key, b.group, b.help, b.flag, b.typeName, b.defaultText,
                    [set = std::move(b.set)](V& v, const std::string& s) { set(v.rendererOptions.bricks, s); }});
  return rows;
}

std::vector<std::string> optionKeys() {
  std::vector<std::string> keys;
  for (const auto& row : meshOptionRows()) keys.push_back(row.key);
  for (const auto& row : viewOptionRows()) keys.push_back(row.key);
  for (const auto& [renderer, entry] : RendererRegistry::instance().entries())
    for (const RendererParam& p : entry.params)
      if (std::find(keys.begin(), keys.end(), p.key) == keys.end()) keys.push_back(p.key);
  return keys;
}

void setOption(ViewOptions& view, const std::string& key, const std::string& text) {
  for (const auto& row : meshOptionRows())
    if (row.key == key) return row.set(view.mesh, text);
  for (const auto& row : viewOptionRows())
    if (row.key == key) return row.set(view, text);
  // A renderer parameter: kept as given, checked against the chosen renderer's
  // declaration when the renderer is made (RendererRegistry::create), as on the command line.
  for (const auto& [renderer, entry] : RendererRegistry::instance().entries())
    if (findParam(entry.params, key)) {
      view.rendererParams[key] = text;
      return;
    }
  throw Error("unknown option '" + key + "'; valid: " + joinNames(optionKeys()));
}

}  // namespace ptvr::scene
