#include "scene/ViewArgs.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "core/Error.h"
#include "core/IsoSurface.h"
#include "scene/OptionParse.h"
#include "scene/IsoOptionText.h"

namespace ptvr::scene {

namespace {

// For numbers CLI11 parses (strtold, then a cast to double): 17 significant digits, close
// enough to the double that the long double step cannot round them onto a tie.
std::string num17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// For numbers strtod parses: the shortest text that reads back to the same value.
template <class T>
std::string shortest(T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string vec3Text(const glm::dvec3& v) {
  return shortest(v.x) + "," + shortest(v.y) + "," + shortest(v.z);
}

// The colour field of iso-surface `index`: empty for its palette colour (the parser gives
// it back by position), #rrggbb when that is exact, else a colour name that parses to it
// (orange and gray are not byte-exact), else the nearest #rrggbb.
std::string isoColorText(const glm::dvec3& c, std::size_t index) {
  if (c == isoPaletteColor(index)) return "";
  int bytes[3];
  bool exact = true;
  for (int k = 0; k < 3; ++k) {
    bytes[k] = int(std::lround(std::clamp(c[k], 0.0, 1.0) * 255.0));
    exact = exact && double(bytes[k]) / 255.0 == c[k];
  }
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", bytes[0], bytes[1], bytes[2]);
  if (exact) return hex;
  for (const char* name : {"orange", "gray", "white", "black", "red", "green", "blue", "yellow", "cyan",
                           "magenta"})
    if (parseIsoSurfaces("", std::string("0:") + name)[0].color == c) return name;
  return hex;
}

// --iso text that parseIsoSurfaces reads back to the same surfaces (formatIsoSurfaces
// rounds values to 9 digits and colours to bytes: fine for a table, not for a replay).
std::string isoText(const std::vector<IsoSurface>& surfaces) {
  std::string out;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const IsoSurface& s = surfaces[i];
    if (i > 0) out += ',';
    out += shortest(s.value);
    const std::string colour = isoColorText(s.color, i);
    if (s.opacity != 1.0)
      out += ":" + colour + ":" + shortest(s.opacity);
    else if (!colour.empty())
      out += ":" + colour;
  }
  return out;
}

// --light text, or "" for the default light.
std::string lightText(const Light& l) {
  const Light defaults;
  const Light none = parseLight("--light", "none");
  const bool material = l.ambient != defaults.ambient || l.diffuse != defaults.diffuse ||
                        l.specular != defaults.specular || l.shininess != defaults.shininess;
  if (l.headlight && !material) return "";
  if (l.headlight && l.ambient == none.ambient && l.diffuse == none.diffuse && l.specular == none.specular &&
      l.shininess == none.shininess)
    return "none";
  std::string s = l.headlight ? std::string("headlight") : vec3Text(l.position);
  if (material) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on ":" + string.
    s += ':';
    s += shortest(l.ambient) + "," + shortest(l.diffuse) + "," + shortest(l.specular) + "," + shortest(l.shininess);
  }
  return s;
}

// The renderer's options: --renderer, --sorter, each declared parameter, --backend,
// --threads, the bricks' budget, where they differ from the defaults. A named renderer is always written
// (`auto` may choose another on another machine); under `auto` every option given is
// written, even at a renderer's default, since it steers the choice.
std::string rendererText(const ViewArgs& v) {
  const RendererOptions& ro = v.rendererOptions;
  std::string s;
  if (v.renderer == kAutoRenderer) {
    if (!ro.sorter.empty()) s += " --sorter " + shellQuote(ro.sorter);
    for (const auto& [key, value] : ro.params) s += " --" + key + " " + shellQuote(value);
  } else {
    const auto& entries = RendererRegistry::instance().entries();
    const auto it = entries.find(v.renderer);
    if (it == entries.end()) throw Error("formatViewArgs: unknown renderer '" + v.renderer + "'");
    const RendererRegistry::Entry& entry = it->second;
    s += " --renderer " + shellQuote(v.renderer);
    if (entry.usesSorter() && !ro.sorter.empty() && ro.sorter != entry.defaultSorter)
      s += " --sorter " + shellQuote(ro.sorter);
    // Parameters another renderer declares were set for that one; this one ignores them.
    for (const RendererParam& p : entry.params)
      if (const auto value = ro.params.find(p.key); value != ro.params.end() && value->second != p.defaultValue)
        s += " --" + p.key + " " + shellQuote(value->second);
  }
  if (ro.backend != RendererOptions{}.backend) s += " --backend " + shellQuote(ro.backend);
  if (ro.threads != 0) s += " --threads " + std::to_string(ro.threads);
  if (ro.bricks.brickCells) s += " --brick-cells " + std::to_string(*ro.bricks.brickCells);
  if (ro.bricks.gpuMemory) s += " --gpu-memory " + shellQuote(*ro.bricks.gpuMemory);
  return s;
}

// --array, --tf, --scalar-range, --unit-distance where they differ from what makeScene
// makes without them (computed by makeScene itself, so the rules live in one place).
std::string tfText(const ViewArgs& v) {
  const Scene& scene = *v.scene;
  const std::string arrayName = scene.mesh->arrays.empty() ? "" : scene.mesh->arrays.at(scene.array).name;
  ViewOptions plain;
  plain.mesh.array = arrayName;
  plain.tf.tf = v.tf;
  plain.size = std::to_string(scene.width) + "," + std::to_string(scene.height);
  const Scene defaults = makeScene(*scene.mesh, plain);
  std::string s;
  if (v.arrayGiven || scene.array != 0) s += " --array " + shellQuote(arrayName);
  if (v.tf != TfOptions{}.tf) s += " --tf " + shellQuote(v.tf);
  if (v.series || scene.tf.lo() != defaults.tf.lo() || scene.tf.hi() != defaults.tf.hi())
    s += " --scalar-range " + shortest(scene.tf.lo()) + "," + shortest(scene.tf.hi());
  if (v.series || scene.tf.unitDistance() != defaults.tf.unitDistance())
    s += " --unit-distance " + num17(scene.tf.unitDistance());
  return s;
}

// The view-up to write. makeScene orthogonalizes the view-up it reads (VTK's order), and
// on one that is orthogonal already that may come out an ulp off; so the one written is
// one that orthogonalizeViewUp() turns into this camera's, looked for among the
// neighbours of it (each component within two ulps), else this camera's own.
glm::dvec3 upToWrite(const Camera& camera) {
  const glm::dvec3 up = camera.transformUp();
  Camera probe = camera;
  const auto readsBack = [&](const glm::dvec3& v) {
    probe.elevatedUp.reset();
    probe.viewUp = v;
    probe.orthogonalizeViewUp();
    return probe.viewUp == up;
  };
  if (readsBack(up)) return up;
  const auto ulps = [](double v, int n) {
    for (; n > 0; --n) v = std::nextafter(v, HUGE_VAL);
    for (; n < 0; ++n) v = std::nextafter(v, -HUGE_VAL);
    return v;
  };
  for (int dx = -2; dx <= 2; ++dx)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dz = -2; dz <= 2; ++dz) {
        const glm::dvec3 v{ulps(up.x, dx), ulps(up.y, dy), ulps(up.z, dz)};
        if (readsBack(v)) return v;
      }
  return up;
}

}  // namespace

std::string shellQuote(const std::string& word) {
  bool plain = !word.empty();
  for (const char c : word)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_./,:=+@%-").find(c) !=
                                                                          std::string_view::npos);
  if (plain) return word;
  std::string q = "'";
  for (const char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string cameraArgs(const Camera& camera) {
  const glm::dvec3 up = upToWrite(camera);
  auto vec = [](const glm::dvec3& v) { return num17(v.x) + "," + num17(v.y) + "," + num17(v.z); };
  std::string s = "--camera-position " + vec(camera.position) + " --focal-point " + vec(camera.focalPoint) +
                  " --view-up " + vec(up) + " --view-angle " + num17(camera.viewAngle);
  if (camera.parallel) s += " --parallel --parallel-scale " + num17(camera.parallelScale);
  s += " --clipping-range " + num17(camera.nearClip) + "," + num17(camera.farClip);
  return s;
}

ViewArgs viewArgsOf(const Scene& scene, const ViewOptions& view) {
  ViewArgs v;
  v.scene = &scene;
  v.arrayGiven = !view.mesh.array.empty();
  v.tf = view.tf.tf;
  v.renderer = view.renderer;
  v.rendererOptions = makeRendererOptions(view);
  v.background = glm::vec3(parseBackground(view.background));
  return v;
}

std::string formatViewArgs(const ViewArgs& v) {
  if (!v.scene || !v.scene->mesh) throw Error("formatViewArgs: no scene");
  const Scene& scene = *v.scene;
  std::string s = cameraArgs(scene.camera);
  s += " --size " + std::to_string(scene.width) + "," + std::to_string(scene.height);
  s += tfText(v);
  if (!scene.isoSurfaces.empty()) s += " --iso " + shellQuote(isoText(scene.isoSurfaces));
  if (const std::string light = lightText(scene.light); !light.empty()) s += " --light " + shellQuote(light);
  if (!scene.volume) s += " --volume off";
  s += rendererText(v);
  if (v.background != glm::vec3(0.0f))
    s += " --background " + shortest(v.background.r) + "," + shortest(v.background.g) + "," +
         shortest(v.background.b);
  return s;
}

}  // namespace ptvr::scene
