#include "bench/SceneFile.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "core/TransferFunction.h"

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

bool isPreset(const std::string& tf) {
  for (const auto& p : TransferFunction::presetNames())
    if (tf == p || tf == p + ".json") return true;
  return false;
}

const std::set<std::string>& knownKeys() {
  static const std::set<std::string> keys{
      "name",          "mesh",       "q",           "format",        "array",
      "time_step",     "tf",         "scalar_range", "unit_distance", "size",
      "azimuth",       "elevation",  "zoom",        "parallel",      "parallel_scale",
      "camera_position", "focal_point", "view_up",  "view_angle",    "clipping_range"};
  return keys;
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
    view.tf.tf = isPreset(tf) ? tf : resolvePath(tf, baseDir, sharedDir);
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
      for (const char* k : {"name", "mesh"})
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
    if (s.view.mesh.path.empty()) throw Error(w.at("mesh") + ": missing");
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
  return out;
}

}  // namespace ptvr::bench
