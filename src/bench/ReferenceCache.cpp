#include "bench/ReferenceCache.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/Camera.h"
#include "core/Error.h"
#include "core/Hash.h"
#include "core/IsoSurface.h"
#include "image/ImageIO.h"
#include "scene/IsoOptionText.h"

namespace ptvr::bench {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The camera line of the key, as Camera::toOptions() wrote it when the cache began: keep
// it byte for byte, or every cached reference is rendered again. (scene::cameraArgs
// prints a view-up that reads back through makeScene, now and then an ulp off this one.)
std::string cameraKey(const Camera& c) {
  const glm::dvec3 up = c.transformUp();
  const auto vec = [](const glm::dvec3& v) { return num(v.x) + "," + num(v.y) + "," + num(v.z); };
  std::string s = "--camera-position " + vec(c.position) + " --focal-point " + vec(c.focalPoint) +
                  " --view-up " + vec(up) + " --view-angle " + num(c.viewAngle);
  if (c.parallel) s += " --parallel --parallel-scale " + num(c.parallelScale);
  s += " --clipping-range " + num(c.nearClip) + "," + num(c.farClip);
  return s;
}

std::string file(const FileIdentity& f) {
  return f.path + " size " + std::to_string(f.size) + " mtime_ns " + std::to_string(f.mtimeNs);
}

}  // namespace

std::string referenceKeyText(const ReferenceInputs& in, const Scene& scene) {
  std::string s;
  s += "version: " + std::to_string(kReferenceVersion) + "\n";
  s += "mesh: " + file(in.mesh) + "\n";
  s += "q: " + file(in.q) + "\n";
  s += "format: " + in.format + "\n";
  s += "time step: " + std::to_string(in.timeStep) + "\n";
  s += "array: " + in.array + "\n";
  s += "unit distance: " + num(scene.tf.unitDistance()) + "\n";
  for (const auto& n : scene.tf.nodes())
    s += "tf node: " + num(n.x) + " " + num(n.rgb.r) + " " + num(n.rgb.g) + " " + num(n.rgb.b) +
         " " + num(n.opacity) + "\n";
  s += "camera: " + cameraKey(scene.camera) + "\n";
  s += "size: " + std::to_string(scene.width) + "x" + std::to_string(scene.height) + "\n";
  // Iso-surface lines only when they shape the image, so the keys of scenes without
  // them (and their cached references) are what they were before iso-surfaces existed.
  if (!scene.isoSurfaces.empty()) {
    s += "iso: " + formatIsoSurfaces(scene.isoSurfaces) + "\n";
    // formatIsoSurfaces rounds colours to bytes (a palette colour is not byte-exact) and
    // values to 9 digits: the exact figures as well.
    for (const auto& iso : scene.isoSurfaces)
      s += "iso surface: " + num(iso.value) + " " + num(iso.color.r) + " " + num(iso.color.g) + " " +
           num(iso.color.b) + " " + num(iso.opacity) + "\n";
    const Light& l = scene.light;
    s += "light: " +
         (l.headlight ? std::string("headlight")
                      : "point " + num(l.position.x) + " " + num(l.position.y) + " " + num(l.position.z)) +
         " material " + num(l.ambient) + " " + num(l.diffuse) + " " + num(l.specular) + " " +
         num(l.shininess) + "\n";
  }
  if (!scene.volume) s += "volume: off\n";
  return s;
}

std::string referenceHash(const ReferenceInputs& inputs, const Scene& scene) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(fnv1a64(referenceKeyText(inputs, scene))));
  return buf;
}

std::string ReferenceCache::imagePath(const std::string& hash) const {
  return (fs::path(folder_) / (hash + ".exr")).string();
}

std::optional<CachedReference> ReferenceCache::load(const std::string& hash,
                                                    const std::string& keyText, int width,
                                                    int height) const {
  const fs::path image = imagePath(hash);
  const fs::path meta = fs::path(folder_) / (hash + ".json");
  std::error_code ec;
  if (!fs::exists(image, ec) || !fs::exists(meta, ec)) return std::nullopt;
  try {
    std::ifstream in(meta);
    const auto j = nlohmann::json::parse(in);
    if (j.at("key").get<std::string>() != keyText) return std::nullopt;
    CachedReference ref;
    ref.seconds = j.at("seconds").get<double>();
    ref.image = readImage(image.string());
    if (ref.image.width != width || ref.image.height != height) return std::nullopt;
    return ref;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged entry is remade
  }
}

void ReferenceCache::store(const std::string& hash, const std::string& keyText,
                           const CachedReference& ref) const {
  fs::create_directories(folder_);
  writeImage(ref.image, imagePath(hash));
  const fs::path meta = fs::path(folder_) / (hash + ".json");
  const fs::path tmp = meta.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << nlohmann::json{{"key", keyText}, {"seconds", ref.seconds}}.dump(2) << "\n";
    if (!out) throw Error("bench: cannot write " + tmp.string());
  }
  fs::rename(tmp, meta);
}

}  // namespace ptvr::bench
