#include "io/Series.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>

#include "core/Clock.h"
#include "core/Error.h"
#include "core/Glob.h"
#include "core/Hash.h"
#include "core/JoinNames.h"
#include "io/NumberFormat.h"
#include "io/VtuAppendedData.h"

namespace ptvr {

namespace fs = std::filesystem;

namespace {

// readMesh swaps VTK's global output window while it reads: one read at a time.
TetMesh lockedRead(const std::string& path, const ReadOptions& options) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  return readMesh(path, options);
}

}  // namespace

TopologyKey topologyKey(const TetMesh& mesh) {
  TopologyKey k;
  k.vertices = mesh.vertexCount();
  k.cells = mesh.cellCount();
  k.positionHash = fnv1aWords64(&mesh.origin, sizeof mesh.origin);
  k.positionHash = fnv1aWords64(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3), k.positionHash);
  k.cellHash = fnv1aWords64(mesh.tets.data(), mesh.tets.size() * sizeof(Tet));
  return k;
}

bool sameTopology(const TetMesh& a, const TetMesh& b) {
  return a.vertexCount() == b.vertexCount() && a.cellCount() == b.cellCount() && a.origin == b.origin &&
         std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)) == 0 &&
         std::memcmp(a.tets.data(), b.tets.data(), a.tets.size() * sizeof(Tet)) == 0;
}

std::size_t StepData::bytes() const {
  std::size_t b = scalars.values.size() * sizeof(float);
  if (mesh)
    b += mesh->positions.size() * sizeof(glm::vec3) + mesh->tets.size() * sizeof(Tet);
  return b;
}

// --- Series -----------------------------------------------------------------------------

std::string Series::kindName() const {
  switch (kind_) {
    case Kind::Collection: return "pvd collection";
    case Kind::Numbered: return "numbered files";
    case Kind::ArrayGlob: return "arrays of one file";
    case Kind::Single: return "one file";
  }
  return "?";
}

std::vector<double> Series::times() const {
  std::vector<double> t;
  for (const auto& s : steps_) t.push_back(s.time);
  return t;
}

namespace {

// Steps from the smallest index found to the largest, by the greatest common difference;
// a hole is a step whose file is missing (loadStep reports it).
std::vector<SeriesStep> numberedSteps(const std::map<long long, std::string>& found, const NumberPattern& pattern,
                                      const std::string& array, std::vector<std::string>& notes) {
  long long stride = 0;
  for (auto it = std::next(found.begin()); it != found.end(); ++it)
    stride = std::gcd(stride, it->first - std::prev(it)->first);
  if (stride == 0) stride = 1;
  std::vector<SeriesStep> steps;
  std::vector<long long> holes;
  for (long long i = found.begin()->first; i <= found.rbegin()->first; i += stride) {
    const auto it = found.find(i);
    if (it == found.end()) holes.push_back(i);
    steps.push_back({double(i), it != found.end() ? it->second : pattern.format(i), array, 0});
  }
  if (!holes.empty()) {
    std::string list;
    for (std::size_t h = 0; h < holes.size() && h < 10; ++h) list += (h ? ", " : "") + std::to_string(holes[h]);
    if (holes.size() > 10) list += ", ...";
    notes.push_back(std::to_string(holes.size()) + " missing file(s) in the numbered series " + pattern.prefix +
                    "<n>" + pattern.suffix + ": index " + list);
  }
  return steps;
}

}  // namespace

Series Series::open(const std::string& spec, const SeriesOptions& options) {
  Series s;
  s.spec_ = spec;
  s.options_ = options;
  const std::string ext = fs::path(spec).extension().string();
  std::error_code ec;
  if (hasGlobChars(options.array)) {
    // One file, one array per step.
    if (!fs::is_regular_file(spec, ec)) throw Error("Series::open: " + spec + ": no such file");
    s.kind_ = Kind::ArrayGlob;
    ReadOptions ro = options.read;
    ro.arrays.clear();
    ro.firstArrayOnly = false;  // every array may be a step
    auto whole = std::make_shared<TetMesh>(lockedRead(spec, ro));
    std::vector<std::string> names;
    for (const auto& a : whole->arrays)
      if (globMatch(options.array, a.name)) names.push_back(a.name);
    if (names.empty()) {
      std::vector<std::string> all;
      for (const auto& a : whole->arrays) all.push_back(a.name);
      throw Error("Series::open: " + spec + ": no point array matches '" + options.array +
                  "'; the file has: " + (all.empty() ? std::string("none") : joinNames(all)));
    }
    std::sort(names.begin(), names.end(), naturalLess);
    for (std::size_t k = 0; k < names.size(); ++k) s.steps_.push_back({double(k), spec, names[k], 0});
    s.whole_ = std::move(whole);
  } else if (ext == ".pvd" || ext == ".PVD") {
    s.kind_ = Kind::Collection;
    const auto text = io::readFileBytes(spec);
    if (!text) throw Error("pvd: " + spec + ": " + (fs::exists(spec, ec) ? "cannot be read" : "no such file"));
    s.steps_ = parsePvd(*text, spec);
    const fs::path dir = fs::path(spec).parent_path();
    for (auto& st : s.steps_) {
      if (fs::path(st.path).is_relative()) st.path = (dir / st.path).lexically_normal().string();
      st.array = options.array;
    }
  } else if (auto pattern = parseNumberPattern(spec); pattern || !fs::exists(spec, ec)) {
    if (!pattern) throw Error("Series::open: " + spec + ": no such file (nor a printf pattern like run_%04d.vtu)");
    s.kind_ = Kind::Numbered;
    const auto found = io::findNumbered(*pattern, spec);
    if (found.empty()) throw Error("Series::open: '" + spec + "': no file matches the pattern");
    s.steps_ = numberedSteps(found, *pattern, options.array, s.notes_);
  } else {
    // A file: with digits in its name, its numbered siblings; else a series of one.
    s.kind_ = Kind::Single;
    if (const auto np = io::siblingPattern(spec)) {
      const auto found = io::findNumbered(*np, spec);
      if (found.size() > 1) {
        s.kind_ = Kind::Numbered;
        s.steps_ = numberedSteps(found, *np, options.array, s.notes_);
      }
    }
    if (s.kind_ == Kind::Single) s.steps_.push_back({0.0, spec, options.array, 0});
  }
  s.loadBase();
  return s;
}

TetMesh Series::readStepMesh(std::size_t k) const {
  const SeriesStep& st = steps_.at(k);
  std::error_code ec;
  if (!fs::exists(st.path, ec)) throw Error(st.path + ": no such file");
  ReadOptions ro = options_.read;
  ro.arrays.clear();
  if (!st.array.empty()) ro.arrays = {st.array};
  // No name yet (the base of a series opened without --array): the step keeps only the
  // first array (takeArray), so only that one is read from the file.
  ro.firstArrayOnly = st.array.empty();
  return lockedRead(st.path, ro);
}

namespace {

std::string stepLabel(const Series& s, std::size_t k) {
  return "step " + std::to_string(k) + " (t = " + io::formatTime(s.step(k).time) + ")";
}

// Keeps only the array called `name` (or the first, for ""), as the mesh's one array.
PointArray takeArray(TetMesh& mesh, const std::string& name) {
  const std::size_t a = mesh.arrayIndex(name);
  PointArray out = std::move(mesh.arrays[a]);
  if (out.values.size() != mesh.vertexCount())
    throw Error(mesh.sourcePath + ": array '" + out.name + "' has " + std::to_string(out.values.size()) +
                " values for " + std::to_string(mesh.vertexCount()) + " vertices");
  mesh.arrays.clear();
  return out;
}

// readMesh would change nothing of a plain tetrahedral .vtu: no other format, no repairs.
bool scalarsOnlyAllowed(const SeriesOptions& o, const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return (o.read.format.empty() || o.read.format == "vtu") && o.read.qFile.empty() && !o.read.sanitize &&
         ext == ".vtu";
}

}  // namespace

bool Series::tryScalarsOnly(std::size_t k, StepData& d) const {
  if (baseTopologyBytes_.empty() || !scalarsOnlyAllowed(options_, steps_[k].path)) return false;
  const auto bytes = io::readFileBytes(steps_[k].path);
  if (!bytes) return false;
  const auto layout = io::parseVtuLayout(*bytes);
  if (!layout || layout->points != base_->vertexCount() || io::storedTopology(*layout, *bytes) != baseTopologyBytes_)
    return false;
  for (const auto& b : layout->blocks)
    if (b.section == "PointData" && b.name == steps_[k].array) {
      auto values = io::decodeScalars(*layout, b, *bytes);
      if (!values) return false;
      d.scalars = PointArray{b.name, std::move(*values)};
      d.topology = baseKey_;
      d.scalarsOnly = true;
      return true;
    }
  return false;
}

void Series::loadBase() {
  std::vector<std::string> failures;
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    try {
      TetMesh mesh;
      if (whole_) {
        mesh = *whole_;
        mesh.arrays.clear();
        mesh.arrays.push_back(whole_->arrays[whole_->arrayIndex(steps_[k].array)]);
      } else {
        mesh = readStepMesh(k);
        PointArray a = takeArray(mesh, steps_[k].array);
        // "" picked the first array: from now on every step maps that name.
        if (options_.array.empty())
          for (auto& st : steps_) st.array = a.name;
        mesh.arrays.push_back(std::move(a));
      }
      baseStep_ = k;
      baseKey_ = topologyKey(mesh);
      if (!whole_ && scalarsOnlyAllowed(options_, steps_[k].path))
        if (const auto bytes = io::readFileBytes(steps_[k].path))
          if (const auto layout = io::parseVtuLayout(*bytes)) baseTopologyBytes_ = io::storedTopology(*layout, *bytes);
      base_ = std::make_shared<const TetMesh>(std::move(mesh));
      break;
    } catch (const Error& e) {
      failures.push_back(stepLabel(*this, k) + ": " + e.what());
    }
  }
  if (!base_) {
    std::string all;
    for (const auto& f : failures) all += "\n  " + f;
    throw Error("Series::open: " + spec_ + ": no step could be read:" + all);
  }
  for (const auto& f : failures) notes_.push_back("could not read " + f);
}

StepData Series::loadStep(std::size_t k) const {
  if (k >= steps_.size())
    throw Error("Series::loadStep: step " + std::to_string(k) + " of a series of " + std::to_string(steps_.size()));
  const auto t0 = Clock::now();
  StepData d;
  d.step = k;
  d.time = steps_[k].time;
  try {
    if (whole_) {
      d.scalars = whole_->arrays[whole_->arrayIndex(steps_[k].array)];
      d.topology = baseKey_;
    } else if (!tryScalarsOnly(k, d)) {
      TetMesh mesh = readStepMesh(k);
      d.scalars = takeArray(mesh, steps_[k].array);
      d.topology = topologyKey(mesh);
      // Hashes decide quickly; equal hashes are confirmed byte for byte.
      if (!(d.topology == baseKey_ && sameTopology(mesh, *base_))) {
        mesh.arrays.push_back(d.scalars);
        d.mesh = std::make_shared<TetMesh>(std::move(mesh));
      }
    }
  } catch (const Error& e) {
    throw Error("Series::loadStep: " + stepLabel(*this, k) + ": " + e.what());
  }
  d.decodeSeconds = secondsSince(t0);
  return d;
}

}  // namespace ptvr
