#include "io/MeshReader.h"

#include <cctype>
#include <filesystem>
#include <new>
#include <stdexcept>

#include "core/Error.h"
#include "core/OutOfMemory.h"
#include "io/MeshFormats.h"
#include "io/NumberFormat.h"

namespace ptvr {
namespace {

std::string formatList() {
  std::string s;
  for (const auto& f : supportedFormats()) io::appendItem(s, f);
  return s;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The row readMesh() reads `path` with; Error listing the supported formats when there
// is none.
const io::MeshFormat& formatOf(const std::string& path, const ReadOptions& options) {
  if (!options.format.empty()) {
    if (const io::MeshFormat* f = io::findMeshFormat(options.format)) return *f;
    throw Error("readMesh: " + path + ": unknown format '" + options.format +
                "'; supported formats: " + formatList());
  }
  if (!options.qFile.empty())
    for (const auto& f : io::meshFormats())
      if (f.takesQFile) return f;
  const std::string ext = lowerExtension(path);
  for (const auto& f : io::meshFormats())
    for (const char* e : f.extensions)
      if (ext == e) return f;
  throw Error("readMesh: " + path + ": unknown extension '" + ext +
              "'; supported formats: " + formatList() +
              " (name one with --format; a PLOT3D grid with a q file needs only --q)");
}

TetMesh readChecked(const std::string& path, const ReadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("readMesh: " + path + ": no such file");
  if (fs::is_directory(path, ec)) throw Error("readMesh: " + path + ": is a directory, not a mesh file");
  const io::MeshFormat& format = formatOf(path, options);
  if (!options.qFile.empty()) {
    if (!format.takesQFile)
      throw Error("readMesh: " + path + ": --q " + options.qFile + " is only for PLOT3D grids, "
                  "but the format is " + format.name);
    if (!fs::exists(options.qFile, ec))
      throw Error("readMesh: " + options.qFile + ": no such file (the PLOT3D q file of " + path + ")");
  }
  return io::readFormat(format, path, options);
}

}  // namespace

std::vector<std::string> supportedFormats() {
  std::vector<std::string> out;
  for (const auto& f : io::meshFormats()) {
    std::string exts;
    for (const char* e : f.extensions) io::appendItem(exts, e, " ");
    out.push_back(std::string(f.name) + " (" + exts + ")");
  }
  return out;
}

std::string detectFormat(const std::string& path, const ReadOptions& options) {
  return formatOf(path, options).name;
}

// A header that asks for more memory than there is (and that no check caught) is bad
// input too: an Error naming the file, not an internal error.
TetMesh readMesh(const std::string& path, const ReadOptions& options) {
  try {
    return readChecked(path, options);
  } catch (const std::bad_alloc&) {
    throw Error("readMesh: " + path + ": " + outOfMemoryMessage("reading") +
                ": a mesh this large, or a corrupt or hostile header that asks for more than there is");
  } catch (const std::length_error&) {
    throw Error("readMesh: " + path + ": a count in the file is too large to hold (a corrupt or "
                "hostile header?)");
  }
}

}  // namespace ptvr
