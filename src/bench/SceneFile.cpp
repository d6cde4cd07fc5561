#include "bench/SceneFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/IsoSurface.h"
#include "core/JoinNames.h"
#include "io/TransferFunctionFile.h"
#include "scene/IsoOptionText.h"
#include "scene/OptionTable.h"

namespace ptvr::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Where in the file a value sits, for messages: "bench/default.json: scene 'spx': key 'zoom'".
struct Where {
  const std::string& source;
  std::string scene;
  std::string at(const std::string& key) const {
    return source + ": " + scene + ": key '" + key + "'";
  }
};

std::string typeName(const json& v) { return v.type_name(); }

double number(const Where& w, const std::string& key, const json& v) {
  if (!v.is_number()) throw Error(w.at(key) + ": expected a number, got " + typeName(v));
  return v.get<double>();
}

std::string string(const Where& w, const std::string& key, const json& v) {
  if (!v.is_string()) throw Error(w.at(key) + ": expected a string, got " + typeName(v));
  return v.get<std::string>();
}

// [a, b, ...] of `count` numbers (or the CLI's "a,b,..." string) -> "a,b,..." for the
// CLI parsers, which then check the values with the option's own message.
std::string numberList(const Where& w, const std::string& key, const json& v, std::size_t count) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_array() || v.size() != count)
    throw Error(w.at(key) + ": expected a list of " + std::to_string(count) + " numbers");
  std::string out;
  for (const auto& e : v) {
    if (!e.is_number())
      throw Error(w.at(key) + ": expected a list of " + std::to_string(count) +
                  " numbers, got an element of type " + typeName(e));
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", e.get<double>());
    out += (out.empty() ? "" : ",") + std::string(buf);
  }
  return out;
}

std::string resolvePath(const std::string& value, const std::string& baseDir,
                        const std::string& sharedDir) {
  std::string p = value;
  const std::string token = "${shared}";
  for (std::size_t at; (at = p.find(token)) != std::string::npos;)
    p.replace(at, token.size(), sharedDir);
  fs::path path(p);
  if (path.is_relative() && !baseDir.empty()) path = fs::path(baseDir) / path;
  return path.lexically_normal().string();
}


const std::set<std::string>& knownKeys() {
  static const std::set<std::string> keys{
      "name",          "mesh",       "q",           "format",        "array",
      "time_step",     "tf",         "scalar_range", "unit_distance", "size",
      "azimuth",       "elevation",  "zoom",        "parallel",      "parallel_scale",
      "camera_position", "focal_point", "view_up",  "view_angle",    "clipping_range",
      "iso",           "light",      "volume",      "modes",         "series",
      "prefetch",      "static_frames", "orbit",      "brick_cells",   "gpu_memory"};
  return keys;
}

std::string formatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// One "iso" list item (a number or {"value", "color", "opacity"}) as CLI text.
std::string isoItemText(const std::string& where, const json& item) {
  if (item.is_number()) return formatNumber(item.get<double>());
  if (!item.is_object())
    throw Error(where + ": expected a number or an object {\"value\", \"color\", \"opacity\"}, got " +
                typeName(item));
  std::string value, color, opacity;
  for (const auto& [k, v] : item.items()) {
    if (k == "value") {
      if (!v.is_number()) throw Error(where + ": 'value': expected a number, got " + typeName(v));
      value = formatNumber(v.get<double>());
    } else if (k == "color" || k == "colour") {
      if (v.is_string()) {
        color = v.get<std::string>();
      } else if (v.is_array() && v.size() == 3 &&
                 std::all_of(v.begin(), v.end(), [](const json& c) { return c.is_number(); })) {
        char buf[8];
        int rgb[3];
        for (int c = 0; c < 3; ++c) {
          const double x = v[std::size_t(c)].get<double>();
          if (!(x >= 0 && x <= 1)) throw Error(where + ": '" + k + "': components must lie in [0, 1]");
          rgb[c] = int(std::lround(x * 255.0));
        }
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
        color = buf;
      } else {
        throw Error(where + ": '" + k + "': expected a name, #rrggbb or [r, g, b]");
      }
    } else if (k == "opacity") {
      if (!v.is_number()) throw Error(where + ": 'opacity': expected a number, got " + typeName(v));
      opacity = formatNumber(v.get<double>());
    } else {
      throw Error(where + ": '" + k + "': unknown key; valid: value, color, opacity");
    }
  }
  if (value.empty()) throw Error(where + ": 'value': missing");
  if (color.find_first_of(",:") != std::string::npos)
    throw Error(where + ": 'color': '" + color + "' is not a colour");
  std::string text = value;
  if (!color.empty() || !opacity.empty()) text += ":" + color;
  if (!opacity.empty()) text += ":" + opacity;
  return text;
}

// "iso" as the --iso text, checked by the CLI's own parser.
std::string isoText(const Where& w, const std::string& key, const json& v) {
  std::string text;
  if (v.is_string()) {
    text = v.get<std::string>();
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      text += (i ? "," : "") + isoItemText(w.at(key) + ": item " + std::to_string(i + 1), v[i]);
  } else {
    throw Error(w.at(key) + ": expected the --iso text or a list of surfaces, got " + typeName(v));
  }
  parseIsoSurfaces(w.at(key), text);
  return text;
}

// "light" as the --light text, checked by the CLI's own parser.
std::string lightText(const Where& w, const std::string& key, const json& v) {
  std::string text;
  if (v.is_string()) {
    text = v.get<std::string>();
  } else if (v.is_array()) {
    text = numberList(w, key, v, 3);
  } else if (v.is_object()) {
    std::string position = "headlight", material;
    for (const auto& [k, m] : v.items()) {
      const std::string at = w.at(key) + ": '" + k + "'";
      if (k == "position") {
        if (m.is_string() && m.get<std::string>() == "headlight") position = "headlight";
        else if (m.is_array()) position = numberList(w, key + "." + k, m, 3);
        else throw Error(at + ": expected \"headlight\" or [x, y, z]");
      } else if (k == "material") {
        if (m.is_array()) {
          material = numberList(w, key + "." + k, m, 4);
        } else if (m.is_object()) {
          const char* names[] = {"ambient", "diffuse", "specular", "shininess"};
          Light defaults;
          double values[] = {defaults.ambient, defaults.diffuse, defaults.specular, defaults.shininess};
          for (const auto& [mk, mv] : m.items()) {
            const auto it = std::find(std::begin(names), std::end(names), mk);
            if (it == std::end(names))
              throw Error(at + ": '" + mk + "': unknown key; valid: ambient, diffuse, specular, shininess");
            if (!mv.is_number()) throw Error(at + ": '" + mk + "': expected a number, got " + typeName(mv));
            values[it - std::begin(names)] = mv.get<double>();
          }
          for (double x : values) material += (material.empty() ? "" : ",") + formatNumber(x);
        } else {
          throw Error(at + ": expected [ambient, diffuse, specular, shininess] or an object");
        }
      } else {
        throw Error(at + ": unknown key; valid: position, material");
      }
    }
    text = position + (material.empty() ? "" : ":" + material);
  } else {
    throw Error(w.at(key) + ": expected \"headlight\", [x, y, z] or an object, got " + typeName(v));
  }
  parseLight(w.at(key), text);
  return text;
}

std::size_t wholeNumber(const Where& w, const std::string& key, const json& v, long long max) {
  if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > max)
    throw Error(w.at(key) + ": expected a whole number in 0.." + std::to_string(max));
  return std::size_t(v.get<long long>());
}

void apply(const Where& w, const std::string& key, const json& v, BenchScene& s,
           const std::string& baseDir, const std::string& sharedDir) {
  auto& view = s.view;
  auto& cam = view.camera;
  if (key == "name") {
    s.name = string(w, key, v);
  } else if (key == "mesh") {
    view.mesh.path = resolvePath(string(w, key, v), baseDir, sharedDir);
  } else if (key == "q") {
    view.mesh.qFile = resolvePath(string(w, key, v), baseDir, sharedDir);
  } else if (key == "format") {
    view.mesh.format = string(w, key, v);
  } else if (key == "array") {
    view.mesh.array = string(w, key, v);
  } else if (key == "time_step") {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1'000'000'000)
      throw Error(w.at(key) + ": expected a whole number in 0..1000000000");
    view.mesh.timeStep = v.get<int>();
  } else if (key == "tf") {
    const std::string tf = string(w, key, v);
    view.tf.tf = isShippedPreset(tf) ? tf : resolvePath(tf, baseDir, sharedDir);
  } else if (key == "scalar_range") {
    view.tf.scalarRange = numberList(w, key, v, 2);
  } else if (key == "unit_distance") {
    const double d = number(w, key, v);
    if (!(d > 0)) throw Error(w.at(key) + ": must be positive");
    view.tf.unitDistance = d;
  } else if (key == "size") {
    view.size = numberList(w, key, v, 2);
  } else if (key == "azimuth") {
    cam.azimuth = number(w, key, v);
  } else if (key == "elevation") {
    cam.elevation = number(w, key, v);
  } else if (key == "zoom") {
    cam.zoom = number(w, key, v);
    if (!(cam.zoom > 0)) throw Error(w.at(key) + ": must be positive");
  } else if (key == "parallel") {
    if (!v.is_boolean()) throw Error(w.at(key) + ": expected true or false, got " + typeName(v));
    cam.parallel = v.get<bool>();
  } else if (key == "parallel_scale") {
    cam.parallelScale = number(w, key, v);
    if (!(*cam.parallelScale > 0)) throw Error(w.at(key) + ": must be positive");
  } else if (key == "camera_position") {
    cam.position = numberList(w, key, v, 3);
  } else if (key == "focal_point") {
    cam.focalPoint = numberList(w, key, v, 3);
  } else if (key == "view_up") {
    cam.viewUp = numberList(w, key, v, 3);
  } else if (key == "view_angle") {
    cam.viewAngle = number(w, key, v);
    if (!(*cam.viewAngle > 0 && *cam.viewAngle < 180))
      throw Error(w.at(key) + ": must lie in (0, 180) degrees");
  } else if (key == "clipping_range") {
    cam.clippingRange = numberList(w, key, v, 2);
  } else if (key == "iso") {
    view.iso.iso = isoText(w, key, v);
  } else if (key == "light") {
    view.iso.light = lightText(w, key, v);
  } else if (key == "volume") {
    if (!v.is_boolean()) throw Error(w.at(key) + ": expected true or false, got " + typeName(v));
    view.iso.volume = v.get<bool>() ? "on" : "off";
  } else if (key == "modes") {
    s.modes = string(w, key, v);
  } else if (key == "series") {
    s.series = resolvePath(string(w, key, v), baseDir, sharedDir);
  } else if (key == "prefetch") {
    s.prefetch.clear();
    if (v.is_array()) {
      for (const auto& e : v) s.prefetch.push_back(wholeNumber(w, key, e, 1000));
      if (s.prefetch.empty()) throw Error(w.at(key) + ": expected at least one depth");
    } else {
      s.prefetch.push_back(wholeNumber(w, key, v, 1000));
    }
  } else if (key == "static_frames") {
    s.staticFrames = int(wholeNumber(w, key, v, 1000));
  } else if (key == "brick_cells" || key == "gpu_memory") {
    // Read and checked by the command line's rows (scene/OptionTable.h), named here.
    const std::string text =
        key == "brick_cells" ? std::to_string(wholeNumber(w, key, v, 1'000'000'000'000'000)) : string(w, key, v);
    std::string option = key;
    std::replace(option.begin(), option.end(), '_', '-');
    for (const scene::BrickOptionRow& row : scene::brickOptionRows())
      if (row.key == option) {
        try {
          row.set(view.rendererOptions.bricks, text);
        } catch (const Error& e) {
          throw Error(w.at(key) + ": " + e.what());
        }
      }
  } else if (key == "orbit") {
    s.orbit = number(w, key, v);
    if (!(std::abs(s.orbit) <= 180))
      throw Error(w.at(key) + ": expected degrees in [-180, 180], got " + v.dump());
  } else {
    throw Error(w.at(key) + ": unknown key; valid: " + joinNames(knownKeys()));
  }
}

void applyObject(const Where& w, const json& obj, BenchScene& s, const std::string& baseDir,
                 const std::string& sharedDir) {
  for (const auto& [key, v] : obj.items()) apply(w, key, v, s, baseDir, sharedDir);
}

}  // namespace

std::vector<BenchScene> parseSceneFileText(const std::string& text, const std::string& source,
                                           const std::string& baseDir,
                                           const std::string& sharedDir) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(source + ": not valid JSON: " + e.what());
  } catch (const json::exception& e) {  // e.g. a number that overflows a double (1e999)
    throw Error(source + ": not valid JSON: " + e.what());
  }
  const json* scenes = &doc;
  const json* defaults = nullptr;
  if (doc.is_object()) {
    for (const auto& [key, v] : doc.items())
      if (key != "scenes" && key != "defaults")
        throw Error(source + ": key '" + key + "': unknown top-level key; valid: defaults, scenes");
    if (!doc.contains("scenes")) throw Error(source + ": key 'scenes': missing");
    scenes = &doc["scenes"];
    if (doc.contains("defaults")) {
      defaults = &doc["defaults"];
      if (!defaults->is_object()) throw Error(source + ": key 'defaults': expected an object");
      for (const char* k : {"name", "mesh", "series"})
        if (defaults->contains(k))
          throw Error(source + ": defaults: key '" + std::string(k) + "': belongs to each scene");
    }
  }
  if (!scenes->is_array())
    throw Error(source + ": key 'scenes': expected a list of scenes, got " + typeName(*scenes));

  std::vector<BenchScene> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < scenes->size(); ++i) {
    const json& item = (*scenes)[i];
    const std::string label = "scene " + std::to_string(i + 1);
    if (!item.is_object())
      throw Error(source + ": " + label + ": expected an object, got " + typeName(item));
    const std::string sceneLabel =
        item.contains("name") && item["name"].is_string()
            ? "scene '" + item["name"].get<std::string>() + "'"
            : label;
    BenchScene s;
    if (defaults) applyObject(Where{source, "defaults"}, *defaults, s, baseDir, sharedDir);
    const Where w{source, sceneLabel};
    applyObject(w, item, s, baseDir, sharedDir);
    if (s.name.empty()) throw Error(w.at("name") + ": missing");
    if (s.isPlayback()) {
      if (!s.view.mesh.path.empty())
        throw Error(w.at("series") + ": give either mesh (a static scene) or series (playback), not both");
      if (s.view.mesh.timeStep != 0)
        throw Error(w.at("time_step") + ": a series plays all its steps; time_step is for a mesh");
    } else {
      if (s.view.mesh.path.empty()) throw Error(w.at("mesh") + ": missing");
      for (const char* k : {"prefetch", "static_frames"})
        if (item.contains(k))  // in "defaults" it serves the playback scenes only
          throw Error(w.at(k) + ": only for a playback scene (one with series)");
    }
    if (s.isPlayback() && item.contains("orbit"))
      throw Error(w.at("orbit") + ": only for a static scene (one with mesh)");
    if (s.view.iso.volume == "off" && s.view.iso.iso.empty())
      throw Error(w.at("volume") + ": false draws nothing without iso-surfaces (key 'iso')");
    if (!names.insert(s.name).second) throw Error(w.at("name") + ": the name is used twice");
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<BenchScene> readSceneFile(const std::string& path, const std::string& sharedDir) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("bench: cannot open scene file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string base = fs::path(path).parent_path().string();
  return parseSceneFileText(text.str(), path, base.empty() ? "." : base, sharedDir);
}

std::vector<std::string> missingFiles(const BenchScene& scene) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto* p : {&scene.view.mesh.path, &scene.view.mesh.qFile})
    if (!p->empty() && !fs::exists(*p, ec)) out.push_back(*p);
  if (scene.isPlayback()) {
    // A printf pattern names no file itself: its folder must exist (Series::open then
    // reports missing steps).
    const bool pattern = scene.series.find('%') != std::string::npos;
    const fs::path need = pattern ? fs::path(scene.series).parent_path() : fs::path(scene.series);
    if (!need.empty() && !fs::exists(need, ec)) out.push_back(need.string());
  }
  return out;
}

}  // namespace ptvr::bench
