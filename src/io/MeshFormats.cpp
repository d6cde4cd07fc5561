#include "io/MeshFormats.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.h"
#include "io/AvsUcdReader.h"
#include "io/ExodusReader.h"
#include "io/InputChecks.h"
#include "io/LegacyVtkReader.h"
#include "io/NumberFormat.h"
#include "io/OffReader.h"
#include "io/Plot3dReader.h"
#include "io/PvtuReader.h"
#include "io/VtuReader.h"

namespace ptvr::io {
namespace {

// Sniffs, on what sniffFormat() (io/InputChecks.h) recognises in the first bytes.
bool xmlFile(std::string_view head) { return sniffFormat(head).rfind("an XML file", 0) == 0; }
bool legacyVtkFile(std::string_view head) { return sniffFormat(head) == "a VTK legacy file"; }
bool netcdfOrHdf5(std::string_view head) {
  const std::string other = sniffFormat(head);
  return other.find("netCDF") != std::string::npos || other.find("HDF5") != std::string::npos;
}
// Formats without a signature: refuse what starts like another known format. XML gets
// through to the readers, which refuse it themselves (the ASCII UCD parser by its first
// bytes, PLOT3D by its size).
bool noOtherFormat(std::string_view head) {
  const std::string other = sniffFormat(head);
  return other.empty() || other.rfind("an XML", 0) == 0;
}

// The VTK-based readers leave the checks every mesh gets to their caller: run them here,
// in readMesh's name.
template <TetMesh (*Read)(const std::string&, const ReadOptions&)>
TetMesh finished(const std::string& path, const ReadOptions& options) {
  TetMesh mesh = Read(path, options);
  finishMesh(mesh, options, "readMesh");
  return mesh;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

void checkContent(const Sniff& sniff, const std::string& path) {
  if (!sniff.fits) return;
  std::ifstream in(path, std::ios::binary);
  char buf[64] = {};
  in.read(buf, sizeof buf);
  const std::string_view head(buf, std::size_t(in.gcount()));
  if (head.empty()) throw Error("readMesh: " + path + ": the file is empty");
  if (sniff.fits(head)) return;
  const std::string other = sniffFormat(head);
  throw Error(std::string(sniff.function) + ": " + path + ": not " + sniff.what + ": it starts " +
              (other.empty() ? std::string("with \"") + printable(head.substr(0, 16)) + "\""
                             : "like " + other + " (\"" + printable(head.substr(0, 16)) + "\")") +
              ", " + sniff.expected);
}

void checkHeader(const MeshFormat& format, const std::string& path) {
  if (!format.checkHeader) return;
  std::error_code ec;
  const auto size = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec) return;
  std::ifstream in(path, std::ios::binary);
  std::string head(std::size_t(std::min<double>(size, 1 << 20)), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  format.checkHeader(path, size, head);
}

}  // namespace

const std::vector<MeshFormat>& meshFormats() {
  static const std::vector<MeshFormat> kFormats = {
      // VTK XML unstructured grid
      {"vtu", {".vtu"},
       {xmlFile, "readVtu", "a VTK XML file", "not with \"<?xml\" or \"<VTKFile\""},
       checkVtuHeader, finished<readVtu>},
      // VTK XML parallel unstructured grid: a header and its .vtu pieces, welded
      {"pvtu", {".pvtu"},
       {xmlFile, "readPvtu", "a VTK XML file", "not with \"<?xml\" or \"<VTKFile\""},
       nullptr, finished<readPvtu>},
      // VTK legacy data set: unstructured or structured grids
      {"vtk", {".vtk"},
       {legacyVtkFile, "readVtk", "a VTK legacy file", "not with \"# vtk DataFile Version\""},
       checkLegacyVtkHeader, finished<readLegacyVtk>},
      // AVS UCD: ASCII through our own parser (VTK 9.1's vtkAVSucdReader misreads SPX's
      // node-data label and can crash), binary through vtkAVSucdReader
      {"inp", {".inp"},
       {noOtherFormat, "readInp", "an AVS UCD file", "not like the format's data"},
       nullptr, finished<readAvsUcd>},
      // PLOT3D grid, any name with --q; its layout comes from the header and the size
      {"plot3d", {".xyz", ".x", ".p3d"},
       {noOtherFormat, "readPlot3d", "a PLOT3D grid", "not like the format's data"},
       nullptr, finished<readPlot3d>, /*takesQFile=*/true},
      // Exodus II, netCDF or HDF5 based
      {"exodus", {".ex2", ".exo", ".e", ".exii", ".g"},
       {netcdfOrHdf5, "readExodus", "an Exodus II file", "not with the netCDF (\"CDF\") or HDF5 signature"},
       nullptr, finished<readExodus>},
      // The tetrahedral .off of the projected-tetrahedra literature. No sniff here:
      // parseOffText tests the first bytes itself (the fuzz target goes through it), and
      // readOff runs the common checks.
      {"off", {".off"}, {}, nullptr, readOff},
  };
  return kFormats;
}

const MeshFormat* findMeshFormat(std::string_view name) {
  const std::string want = lower(name);
  for (const auto& f : meshFormats())
    if (want == f.name) return &f;
  return nullptr;
}

TetMesh readFormat(const MeshFormat& format, const std::string& path, const ReadOptions& options) {
  checkContent(format.sniff, path);
  checkHeader(format, path);
  return format.read(path, options);
}

void refuseHeaderCount(const std::string& path, double size, const std::string& what, double values,
                       double room) {
  std::ostringstream os;
  os.precision(15);
  os << "readMesh: " << path << ": " << what << " asks for " << values << " values, but the file ("
     << withCommas(std::size_t(size)) << " bytes) can hold at most " << room << ": a corrupt or hostile header";
  throw Error(os.str());
}

}  // namespace ptvr::io
