#pragma once
// The mesh formats readMesh() reads: a closed table, one row per format. Adding a format
// is adding its row (MeshFormats.cpp) and its reader; readMesh(), the check of --format,
// supportedFormats() (--help, the unknown-extension and unknown-format errors) and
// detectFormat() (`ptvr info`) all read the table. Internal to ptvr_io.
#include <string>
#include <string_view>
#include <vector>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// The test of a file's first bytes before its reader sees them: the readers VTK provides
// are not made for hostile input, so a PNG renamed .vtu is refused here, naming both. A
// refusal reads "<function>: <path>: not <what>: it starts like a PNG image ("..."),
// <expected>".
struct Sniff {
  bool (*fits)(std::string_view head) = nullptr;  // the first 64 bytes (fewer in a short
                                                  // file); null: the reader tests itself
  const char* function = "";                      // "readVtu"
  const char* what = "";                          // "a VTK XML file"
  const char* expected = "";                      // "not with \"<?xml\" or \"<VTKFile\""
};

struct MeshFormat {
  const char* name;                     // as --format takes it (lower case)
  std::vector<const char*> extensions;  // lower case, with the dot
  Sniff sniff;
  // Refuses a header whose counts the file cannot hold (VTK would allocate them before
  // noticing), given the file's size and its first MiB (`head`); null: no such check.
  void (*checkHeader)(const std::string& path, double size, const std::string& head) = nullptr;
  // Reads the file and runs the checks every mesh gets (io/InputChecks.h: finishMesh).
  TetMesh (*read)(const std::string& path, const ReadOptions& options) = nullptr;
  bool takesQFile = false;  // --q (ReadOptions::qFile) makes a mesh of this format
};

// Every row, in the order --help lists them.
const std::vector<MeshFormat>& meshFormats();

// The row called `name` (any case), or null.
const MeshFormat* findMeshFormat(std::string_view name);

// readMesh() after it found the format: the sniff (an empty file is an Error here too),
// the header check, then the reader.
TetMesh readFormat(const MeshFormat& format, const std::string& path, const ReadOptions& options);

// For checkHeader: the Error "readMesh: <path>: <what> asks for <values> values, but the
// file (<size> bytes) can hold at most <room>: a corrupt or hostile header".
[[noreturn]] void refuseHeaderCount(const std::string& path, double size, const std::string& what,
                                    double values, double room);

}  // namespace ptvr::io
