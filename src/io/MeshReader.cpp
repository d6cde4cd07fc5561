#include "io/MeshReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <new>
#include <stdexcept>

#include "core/Error.h"
#include "io/NumberFormat.h"
#include "io/OffReader.h"
#include "io/VtkMeshReader.h"

namespace ptvr {
namespace {

struct FormatEntry {
  const char* name;
  std::vector<const char*> extensions;
};

// The closed list of formats; readMesh() and --help both read it.
const std::vector<FormatEntry>& formatTable() {
  static const std::vector<FormatEntry> kFormats = {
      {"vtu", {".vtu"}},
      {"vtk", {".vtk"}},
      {"inp", {".inp"}},
      {"plot3d", {".xyz", ".x", ".p3d"}},
      {"exodus", {".ex2", ".exo", ".e", ".exii", ".g"}},
      {"off", {".off"}},
  };
  return kFormats;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string formatList() {
  std::string s;
  for (const auto& f : supportedFormats()) io::appendItem(s, f);
  return s;
}

}  // namespace

std::vector<std::string> supportedFormats() {
  std::vector<std::string> out;
  for (const auto& f : formatTable()) {
    std::string exts;
    for (const char* e : f.extensions) io::appendItem(exts, e, " ");
    out.push_back(std::string(f.name) + " (" + exts + ")");
  }
  return out;
}

std::string detectFormat(const std::string& path, const ReadOptions& options) {
  if (!options.format.empty()) {
    const std::string want = lower(options.format);
    for (const auto& f : formatTable())
      if (want == f.name) return f.name;
    throw Error("readMesh: " + path + ": unknown format '" + options.format +
                "'; supported formats: " + formatList());
  }
  if (!options.qFile.empty()) return "plot3d";
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  for (const auto& f : formatTable())
    for (const char* e : f.extensions)
      if (ext == e) return f.name;
  throw Error("readMesh: " + path + ": unknown extension '" + ext +
              "'; supported formats: " + formatList() +
              " (name one with --format; a PLOT3D grid with a q file needs only --q)");
}

namespace {
TetMesh readChecked(const std::string& path, const ReadOptions& options);
}  // namespace

// A header that asks for more memory than there is (and that no check caught) is bad
// input too: an Error naming the file, not an internal error.
TetMesh readMesh(const std::string& path, const ReadOptions& options) {
  try {
    return readChecked(path, options);
  } catch (const std::bad_alloc&) {
    throw Error("readMesh: " + path + ": out of memory while reading: the file asks for more "
                "than this machine has (a corrupt or hostile header?)");
  } catch (const std::length_error&) {
    throw Error("readMesh: " + path + ": a count in the file is too large to hold (a corrupt or "
                "hostile header?)");
  }
}

namespace {
TetMesh readChecked(const std::string& path, const ReadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("readMesh: " + path + ": no such file");
  if (fs::is_directory(path, ec)) throw Error("readMesh: " + path + ": is a directory, not a mesh file");
  const std::string format = detectFormat(path, options);
  if (!options.qFile.empty()) {
    if (format != "plot3d")
      throw Error("readMesh: " + path + ": --q " + options.qFile + " is only for PLOT3D grids, "
                  "but the format is " + format);
    if (!fs::exists(options.qFile, ec))
      throw Error("readMesh: " + options.qFile + ": no such file (the PLOT3D q file of " + path + ")");
  }
  if (format == "off") {
    if (options.timeStep != 0)
      throw Error("readMesh: " + path + ": --time-step " + std::to_string(options.timeStep) +
                  ": this file has no time steps");
    for (const auto& a : options.arrays)
      if (a != "scalar")
        throw Error("readMesh: " + path + ": no point array '" + a + "'; the file has: scalar");
    return readOff(path, options);
  }
  return io::readWithVtk(path, format, options);
}
}  // namespace

}  // namespace ptvr
