// Hostile and broken mesh files, generated here into a scratch folder, through
// readMesh(): every one is an Error naming the file and the line, cell or vertex (or a
// warning note for quirks that render), nothing crashes or hangs; --sanitize repairs
// what can be repaired and says what it did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <type_traits>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "core/Error.h"
#include "io/MeshInfo.h"
#include "io/MeshReader.h"
#include "TestFiles.h"
#include "../common/StatsChecks.h"

namespace ptvr {
namespace {

using test::hasNote;

namespace fs = std::filesystem;
using test::scratchDir;
using test::writeFile;

const std::string kPng = std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x01\0\0\0\x01\x08\x02\0\0\0", 29);

// Four vertices and one positive tetrahedron, plus what a case appends.
const std::string kOffTet = "0 0 0 0\n1 0 0 1\n0 1 0 2\n0 0 1 3\n";

// An ASCII .vtu with `points` (x y z ...), `cells` (connectivity), `offsets`, `types`
// and a point array s.
std::string vtu(int np, int nc, const std::string& points, const std::string& conn,
                const std::string& offsets, const std::string& types, const std::string& s) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
         "<UnstructuredGrid><Piece NumberOfPoints=\"" + std::to_string(np) +
         "\" NumberOfCells=\"" + std::to_string(nc) + "\">\n"
         "<PointData Scalars=\"s\"><DataArray type=\"Float32\" Name=\"s\" format=\"ascii\">" + s +
         "</DataArray></PointData>\n"
         "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" + points +
         "</DataArray></Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + conn + "</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets + "</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types + "</DataArray>\n"
         "</Cells></Piece></UnstructuredGrid></VTKFile>\n";
}
const std::string kTetPoints = "0 0 0 1 0 0 0 1 0 0 0 1";

// The same file with its arrays as appended raw data, the layout VTK's writers use by
// default, which ptvr's own decoder reads (io/VtuAppendedReader.h) before VTK would.
std::string vtuAppended(int np, int nc, const std::string& points, const std::string& conn,
                        const std::string& offsets, const std::string& types, const std::string& s) {
  std::string blob, arrays;
  auto block = [&](const std::string& tag, auto sample, const std::string& text) {
    using T = decltype(sample);
    std::string bytes;
    std::istringstream in(text);
    for (std::string word; in >> word;) {
      const T v = std::is_floating_point_v<T> ? T(std::strtod(word.c_str(), nullptr)) : T(std::stoll(word));
      bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    const auto size = static_cast<std::uint32_t>(bytes.size());
    arrays += tag + " format=\"appended\" offset=\"" + std::to_string(blob.size()) + "\"/>\n";
    blob.append(reinterpret_cast<const char*>(&size), sizeof size).append(bytes);
  };
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\" header_type=\"UInt32\">\n<UnstructuredGrid><Piece NumberOfPoints=\"" +
                    std::to_string(np) + "\" NumberOfCells=\"" + std::to_string(nc) + "\">\n";
  block("<DataArray type=\"Float32\" Name=\"s\"", float{}, s);
  xml += "<PointData Scalars=\"s\">" + arrays + "</PointData>\n";
  arrays.clear();
  block("<DataArray type=\"Float64\" NumberOfComponents=\"3\"", double{}, points);
  xml += "<Points>" + arrays + "</Points>\n";
  arrays.clear();
  block("<DataArray type=\"Int64\" Name=\"connectivity\"", std::int64_t{}, conn);
  block("<DataArray type=\"Int64\" Name=\"offsets\"", std::int64_t{}, offsets);
  block("<DataArray type=\"UInt8\" Name=\"types\"", std::uint8_t{}, types);
  xml += "<Cells>" + arrays + "</Cells>\n</Piece></UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  return xml + blob + "\n</AppendedData>\n</VTKFile>\n";
}

std::string legacy(const std::string& body) {
  return "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET UNSTRUCTURED_GRID\n" + body;
}

const std::string kUcdHead = "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
// The same with one node data value per node announced.
const std::string kUcdHeadData = "4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";

struct Hostile {
  const char* file;                 // name in the scratch folder (its extension picks the reader)
  std::string content;
  std::vector<std::string> parts;   // substrings the Error must hold (the path is always checked)
};

// Every case must be an Error with the file's path and `parts` in the message.
std::vector<Hostile> errorCases() {
  return {
      // --- .off (our parser): line numbers ---------------------------------------------
      {"empty.off", "", {"file ends at line 0", "no header"}},
      {"only_comments.off", "# nothing\n\n", {"no header"}},
      {"zero_counts.off", "0 0\n", {"line 1", "the mesh is empty"}},
      {"no_cells.off", "4 0\n" + kOffTet, {"line 1", "the mesh is empty"}},
      {"truncated.off", "4 1\n0 0 0 0\n1 0 0 1\n", {"file ends at line 3", "expected 4 vertices, found 2"}},
      {"oversized_header.off", "4000000000 4000000000\n" + kOffTet,
       {"file ends at line 5", "expected 4,000,000,000 vertices, found 4"}},
      {"count_overflow.off", "99999999999999999999 1\n", {"line 1", "vertex count", "out of range"}},
      {"negative_count.off", "-4 1\n", {"line 1", "vertex count -4 is out of range"}},
      {"undercount.off", "4 1\n" + kOffTet + "0 1 2 3\n0 1 2 3\n", {"line 7", "unexpected data"}},
      {"index_out_of_range.off", "4 1\n" + kOffTet + "0 1 2 4\n", {"line 6", "tetrahedron 0 has vertex 4"}},
      {"index_huge.off", "4 1\n" + kOffTet + "0 1 2 99999999999999999999\n", {"line 6", "out of range"}},
      {"negative_index.off", "4 1\n" + kOffTet + "0 -1 2 3\n", {"line 6", "has vertex -1"}},
      {"nan_coordinate.off", "4 1\n0 0 0 0\nnan 0 0 1\n0 1 0 2\n0 0 1 3\n0 1 2 3\n",
       {"line 3", "x 'nan' is not finite", "--sanitize"}},
      {"inf_scalar.off", "4 1\n" "0 0 0 0\n1 0 0 -inf\n0 1 0 2\n0 0 1 3\n0 1 2 3\n",
       {"line 3", "scalar '-inf' is not finite"}},
      {"float_overflow.off", "4 1\n0 0 0 0\n1e300 0 0 1\n0 1 0 2\n0 0 1 3\n0 1 2 3\n", {"line 3", "not finite"}},
      {"png.off", kPng, {"not a tetrahedral .off file", "PNG image", "\\x89PNG"}},
      {"geomview.off", "OFF\n4 4 6\n0 0 0\n", {"line 1", "Geomview polygon (surface) OFF"}},
      {"binary_garbage.off", std::string("\x01\x02\x03 \x04\n", 6), {"line 1", "'\\x01\\x02\\x03' is not an integer"}},
      // --- AVS UCD ASCII (our parser): line numbers -------------------------------------
      {"truncated.inp", "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n", {"file ends at line 3", "expected 4 nodes, found 2"}},
      {"empty_counts.inp", "0 0 0 0 0\n", {"line 1", "the mesh is empty"}},
      {"oversized_header.inp", "4000000000 1 0 0 0\n1 0 0 0\n", {"file ends at line 2", "nodes, found 1"}},
      {"undefined_node.inp", kUcdHead + "1 1 tet 1 2 3 9\n", {"line 6", "has node 9, which the file does not define"}},
      {"duplicate_node_id.inp", "4 1 0 0 0\n1 0 0 0\n1 1 0 0\n", {"line 3", "node id 1 appears twice"}},
      {"nan_coordinate.inp", "4 1 0 0 0\n1 0 0 0\n2 nan 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n",
       {"line 3", "'nan' is not finite"}},
      {"wrong_node_count.inp", kUcdHead + "1 1 tet 1 2 3\n", {"line 6", "needs 4 nodes, found 3"}},
      {"unknown_cell_type.inp", kUcdHead + "1 1 blob 1 2 3 4\n", {"line 6", "type 'blob'"}},
      {"surface_cells.inp", kUcdHead + "1 1 tri 1 2 3\n", {"1 triangle", "first: cell 0"}},
      {"node_data_oversized.inp", "4 1 64 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 64\nv, u\n1 0\n",
       {"line 8", "node data of 64 values for each of 4 nodes cannot fit", "truncated file or a wrong header"}},
      {"node_data_twice.inp", kUcdHeadData + "1 1 tet 1 2 3 4\n1 1\nv, u\n1 0\n1 1\n3 2\n4 3\n",
       {"line 10", "node data for node 1 appears twice"}},
      {"node_data_missing.inp", kUcdHeadData + "1 1 tet 1 2 3 4\n1 1\nv, u\n1 0\n2 1\n3 2\n",
       {"file ends at line 11", "expected node data for 4 nodes, found 3"}},
      {"node_data_nan.inp", kUcdHeadData + "1 1 tet 1 2 3 4\n1 1\nv, u\n1 0\n2 nan\n3 2\n4 3\n",
       {"line 10", "value 'nan' is not finite"}},
      {"ncomp_overflow.inp", kUcdHeadData + "1 1 tet 1 2 3 4\n9223372036854775807 1\n", {"line 7", "node data header"}},
      {"png.inp", kPng, {"not an AVS UCD file", "PNG image"}},
      // --- VTK XML (.vtu): cell and vertex ------------------------------------------------
      {"png.vtu", kPng, {"readVtu", "not a VTK XML file", "PNG image"}},
      {"empty.vtu", "", {"the file is empty"}},
      {"text.vtu", "hello\n", {"not a VTK XML file", "\"hello"}},
      {"truncated.vtu", vtu(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 1 2 3").substr(0, 200),
       {"VTK could not read the file"}},
      {"index_out_of_range.vtu", vtu(4, 1, kTetPoints, "0 1 2 7", "4", "10", "0 1 2 3"),
       {"cell 0 has vertex 7, but the mesh has 4 vertices"}},
      {"negative_index.vtu", vtu(4, 1, kTetPoints, "0 1 -2 3", "4", "10", "0 1 2 3"), {"cell 0 has vertex -2"}},
      {"too_few_points.vtu", vtu(5, 1, kTetPoints, "0 1 2 3", "4", "10", "0 1 2 3 4"),
       {"VTK could not read the file"}},
      {"too_few_scalars.vtu", vtu(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 1"), {"VTK could not read the file"}},
      {"nan_scalar.vtu", vtu(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 nan 2 3"), {"vertex 1"}},
      {"triangle_cell.vtu", vtu(4, 1, kTetPoints, "0 1 2", "3", "5", "0 1 2 3"), {"1 triangle", "first: cell 0"}},
      {"no_cells.vtu", vtu(4, 0, kTetPoints, "", "", "", "0 1 2 3"), {"no cells"}},
      {"no_points.vtu", vtu(0, 0, "", "", "", "", ""), {"holds no"}},
      // The same through ptvr's own decoder (appended raw data): the same messages.
      {"appended_index_out_of_range.vtu", vtuAppended(4, 1, kTetPoints, "0 1 2 7", "4", "10", "0 1 2 3"),
       {"cell 0 has vertex 7"}},
      {"appended_negative_index.vtu", vtuAppended(4, 1, kTetPoints, "0 1 -2 3", "4", "10", "0 1 2 3"),
       {"cell 0 has vertex -2"}},
      {"appended_too_few_scalars.vtu", vtuAppended(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 1"),
       {"VTK could not read the file"}},
      {"appended_nan_scalar.vtu", vtuAppended(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 nan 2 3"), {"vertex 1"}},
      {"appended_nan_point.vtu", vtuAppended(4, 1, "0 0 0 1 nan 0 0 1 0 0 0 1", "0 1 2 3", "4", "10", "0 1 2 3"),
       {"vertex 1"}},
      {"appended_triangle_cell.vtu", vtuAppended(4, 1, kTetPoints, "0 1 2", "3", "5", "0 1 2 3"),
       {"1 triangle", "first: cell 0"}},
      {"appended_no_cells.vtu", vtuAppended(4, 0, kTetPoints, "", "", "", "0 1 2 3"), {"no cells"}},
      {"appended_truncated.vtu", vtuAppended(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 1 2 3").substr(0, 700), {}},
      {"huge_count.vtu", vtu(100000000, 1, kTetPoints, "0 1 2 3", "4", "10", "0 1 2 3"),
       {"NumberOfPoints=\"100000000\" asks for 300000000 values", "corrupt or hostile header"}},
      // --- VTK legacy (.vtk) ------------------------------------------------------------
      {"png.vtk", kPng, {"readVtk", "not a VTK legacy file", "PNG image"}},
      {"xml.vtk", vtu(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 1 2 3"), {"not a VTK legacy file", "XML"}},
      {"truncated.vtk", legacy("POINTS 4 float\n0 0 0 1 0 0\n"), {"VTK could not read the file"}},
      {"huge_points.vtk", legacy("POINTS 100000000000 float\n0 0 0\n"),
       {"line 5 (POINTS 100000000000 float) asks for 300000000000 values", "corrupt or hostile header"}},
      {"huge_cells.vtk", legacy("POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1000000000 5000000000\n4 0 1 2 3\n"),
       {"line 7 (CELLS 1000000000 5000000000) asks for 5000000000 values"}},
      {"huge_dimensions.vtk",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 100000 100000 100000\n",
       {"line 5 (DIMENSIONS 100000 100000 100000) asks for 1e+15 values"}},
      {"index_out_of_range.vtk", legacy("POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 9\nCELL_TYPES 1\n10\n"),
       {"cell 0 has vertex 9"}},
      {"cell_size_disagrees.vtk",
       legacy("POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n3 0 1 2\nCELL_TYPES 1\n10\n"),
       {"line 7 (CELLS 1 5) declares 5 numbers in the cell list, but 4 follow"}},
      {"empty_grid.vtk", legacy("POINTS 0 float\nCELLS 0 0\nCELL_TYPES 0\n"), {"holds no"}},
      // --- Exodus II and PLOT3D: magic and size -----------------------------------------
      {"png.ex2", kPng, {"readExodus", "not an Exodus II file", "PNG image"}},
      {"text.exo", "not exodus\n", {"not an Exodus II file"}},
      {"fake_netcdf.ex2", std::string("CDF\x01\0\0\0\0garbage garbage garbage", 29), {"VTK could not read the file"}},
      {"png.xyz", kPng, {"readPlot3d", "not a PLOT3D grid", "PNG image"}},
      {"odd_size.xyz", std::string(37, '\x01'), {"no layout", "37 bytes"}},
  };
}

TEST(BadInputTest, EveryHostileFileIsAnErrorNamingFileAndPlace) {
  const auto dir = scratchDir();
  for (const auto& c : errorCases()) {
    SCOPED_TRACE(c.file);
    const std::string path = writeFile(dir / c.file, c.content);
    try {
      const TetMesh mesh = readMesh(path);
      ADD_FAILURE() << c.file << ": expected an Error, read " << mesh.cellCount() << " cells";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      for (const auto& part : c.parts)
        EXPECT_NE(msg.find(part), std::string::npos) << msg << "\n  lacks: " << part;
      // The message is text for a terminal: no raw control bytes from the file.
      EXPECT_TRUE(std::none_of(msg.begin(), msg.end(), [](char ch) {
        return static_cast<unsigned char>(ch) < 0x20 && ch != '\n';
      })) << msg;
    }
  }
}

// Quirks that render: read without --sanitize, with a warning note naming the first one.
struct Quirk {
  const char* file;
  std::string content;
  std::string note;  // substring of one "warning: " reader note
};

std::vector<Quirk> quirkCases() {
  return {
      {"repeated_vertex.off", "5 2\n" + kOffTet + "0 0 -1 4\n0 1 2 3\n0 0 1 4\n",
       "warning: 1 cell repeats a vertex (first: cell 1 = 0 0 1 4)"},
      {"duplicate_vertex.off", "5 1\n" + kOffTet + "1 0 0 1\n0 1 2 3\n", "vertex 4 = vertex 1"},
      {"isolated_vertex.off", "5 1\n" + kOffTet + "5 5 5 5\n0 1 2 3\n",
       "warning: 1 vertex is used by no cell (first: vertex 4)"},
      {"non_manifold.off", "6 3\n" + kOffTet + "0 0 -1 4\n1 1 -1 5\n0 1 2 3\n0 2 1 4\n0 1 2 5\n",
       "warning: 1 face is shared by more than two cells (first: cells 0, 1, 2)"},
      {"duplicate_cell.vtu", vtu(4, 2, kTetPoints, "0 1 2 3 3 2 1 0", "4 8", "10 10", "0 1 2 3"),
       "warning: 1 cell has the same vertices as an earlier cell (first: cell 1 = cell 0)"},
      {"appended_duplicate_cell.vtu", vtuAppended(4, 2, kTetPoints, "0 1 2 3 3 2 1 0", "4 8", "10 10", "0 1 2 3"),
       "warning: 1 cell has the same vertices as an earlier cell (first: cell 1 = cell 0)"},
      {"repeated_vertex.inp", kUcdHead + "1 1 tet 1 2 2 4\n", "1 cell repeats a vertex"},
  };
}


std::string notes(const TetMesh& mesh) {
  std::string s;
  for (const auto& n : mesh.readerNotes) s += "\n  " + n;
  return s;
}

// The cell-list count check of ASCII legacy files reads good lists as good: a classic list
// over several lines with a blank one, VTK 5.1's OFFSETS and CONNECTIVITY, and a binary file
// (not counted).
TEST(BadInputTest, CellListCountAcceptsGoodLegacyFiles) {
  const auto dir = scratchDir();
  const std::string points = "POINTS 5 float\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 1\n";
  const std::string data = "POINT_DATA 5\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4\n";
  const std::string classic = legacy(points + "CELLS 2 10\n4 0 1 2 3\n\n4 1 2 3\n4\nCELL_TYPES 2\n10\n10\n" + data);
  const std::string v51 = "# vtk DataFile Version 5.1\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n" + points +
                          "CELLS 3 8\nOFFSETS vtktypeint64\n0 4 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 1 2 3 4\n"
                          "CELL_TYPES 2\n10\n10\n" + data;
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"classic.vtk", classic}, {"v51.vtk", v51}}) {
    SCOPED_TRACE(name);
    TetMesh mesh;
    ASSERT_NO_THROW(mesh = readMesh(writeFile(dir / name, text)));
    EXPECT_EQ(mesh.cellCount(), 2u);
  }
}

TEST(BadInputTest, QuirksThatRenderAreWarningsInInfo) {
  const auto dir = scratchDir();
  for (const auto& c : quirkCases()) {
    SCOPED_TRACE(c.file);
    const std::string path = writeFile(dir / c.file, c.content);
    TetMesh mesh;
    ASSERT_NO_THROW(mesh = readMesh(path));
    EXPECT_TRUE(hasNote(mesh, c.note)) << notes(mesh);
    if (std::string_view(c.file).starts_with("appended_")) {
      EXPECT_TRUE(hasNote(mesh, "decoder: ptvr's own")) << notes(mesh);
    }
    EXPECT_NE(describeMesh(mesh).find(c.note), std::string::npos) << describeMesh(mesh);
  }
}

TEST(BadInputTest, SanitizeDropsNonFiniteVerticesCells) {
  const auto dir = scratchDir();
  ReadOptions o;
  o.sanitize = true;
  // Vertex 4 has a NaN scalar and vertex 5 a NaN coordinate; cells 1 and 2 use them.
  const std::string path = writeFile(dir / "nan.off", "6 3\n" + kOffTet +
                                     "0 0 -1 nan\n1 1 nan 5\n0 1 2 3\n0 2 1 4\n0 1 2 5\n");
  const TetMesh mesh = readMesh(path, o);
  EXPECT_EQ(mesh.cellCount(), 1u);
  EXPECT_EQ(mesh.vertexCount(), 4u);
  EXPECT_TRUE(hasNote(mesh, "sanitize: dropped 2 cells using 1 vertex with a non-finite coordinate, "
                            "1 vertex with a non-finite value in 'scalar'")) << notes(mesh);
  EXPECT_TRUE(hasNote(mesh, "sanitize: removed 2 vertices no cell uses")) << notes(mesh);
  EXPECT_NO_THROW(mesh.validate());
  // The same file without --sanitize names the line.
  EXPECT_ERROR_WITH(readMesh(path), path, "line 6", "'nan' is not finite");

  // A .vtu with a NaN scalar, through VTK: the vertex, then the repair (its only cell goes).
  const std::string vtuPath = writeFile(dir / "nan.vtu", vtu(4, 1, kTetPoints, "0 1 2 3", "4", "10", "0 nan 2 3"));
  EXPECT_ERROR_WITH(readMesh(vtuPath), vtuPath, "point array 's' is not finite at vertex 1", "--sanitize");
  EXPECT_ERROR_WITH(readMesh(vtuPath, o), vtuPath, "no cells are left after --sanitize");
}

TEST(BadInputTest, SanitizeRepairsQuirksAndCountsThem) {
  const auto dir = scratchDir();
  ReadOptions o;
  o.sanitize = true;
  // Vertex 4 duplicates vertex 1 (same value), vertex 5 duplicates vertex 2 with another
  // value, vertex 6 is unused; cell 1 repeats a vertex, cell 2 duplicates cell 0 with
  // vertex 4 standing for 1 (merged: then the same cell), cell 3 uses vertex 5.
  const std::string path = writeFile(dir / "quirks.off", "8 4\n" + kOffTet +
                                     "1 0 0 1\n0 1 0 9\n7 7 7 7\n0 0 -1 4\n"
                                     "0 1 2 3\n0 1 1 3\n3 2 4 0\n0 5 1 7\n");
  const TetMesh mesh = readMesh(path, o);
  EXPECT_EQ(mesh.cellCount(), 2u) << notes(mesh);
  EXPECT_EQ(mesh.vertexCount(), 6u) << notes(mesh);
  EXPECT_TRUE(hasNote(mesh, "sanitize: merged 1 coincident vertex into the first at its position; "
                            "kept 1 coincident vertex apart (their values differ)")) << notes(mesh);
  EXPECT_TRUE(hasNote(mesh, "sanitize: dropped 1 cell that repeats a vertex")) << notes(mesh);
  EXPECT_TRUE(hasNote(mesh, "sanitize: dropped 1 cell with the same vertices as an earlier cell")) << notes(mesh);
  EXPECT_TRUE(hasNote(mesh, "sanitize: removed 2 vertices no cell uses (1 unused in the file)")) << notes(mesh);
  EXPECT_EQ(mesh.quality().repeatedVertexCells, 0u);
  EXPECT_EQ(mesh.quality().unusedVertices, 0u);
  // A clean file: one note that nothing needed repair.
  const std::string clean = writeFile(dir / "clean.off", "4 1\n" + kOffTet + "0 1 2 3\n");
  EXPECT_TRUE(hasNote(readMesh(clean, o), "sanitize: nothing to repair"));
  // Everything bad: nothing left is an Error.
  const std::string allBad = writeFile(dir / "allbad.off", "4 1\n" + kOffTet + "0 1 1 3\n");
  EXPECT_ERROR_WITH(readMesh(allBad, o), allBad, "no cells are left after --sanitize");
}

// Real files cut short or overwritten in the middle: errors, never a crash or a hang.
TEST(BadInputTest, TruncatedAndCorruptedRealFiles) {
  const auto dir = scratchDir();
  std::vector<std::string> sources = {std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk"};
  for (const char* rel : {"spx/spx.inp", "disk_out_ref/disk_out_ref.ex2", "bluntfin/bluntfinxyz.bin"})
    if (const auto p = test::sharedMesh(rel); !p.empty()) sources.push_back(p);
  for (const auto& src : sources) {
    std::ifstream in(src, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ReadOptions o;
    if (src.ends_with(".bin")) o.format = "plot3d";
    const std::string ext = fs::path(src).extension().string() == ".bin" ? ".xyz" : fs::path(src).extension().string();
    // Cut short: an Error naming the file, or (netCDF reads lazily: Exodus cut in its
    // last unused bytes still reads) a mesh that validates.
    for (double keep : {0.01, 0.5, 0.999}) {
      const std::string cut = writeFile(dir / ("cut_" + std::to_string(int(keep * 1000)) + "_" +
                                               fs::path(src).stem().string() + ext),
                                        data.substr(0, std::size_t(double(data.size()) * keep)));
      SCOPED_TRACE(cut);
      try {
        const TetMesh m = readMesh(cut, o);
        EXPECT_NO_THROW(m.validate());
        EXPECT_TRUE(src.ends_with(".ex2")) << "a cut text or VTK file must not read";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
      }
    }
    // Overwrite 64 bytes in the middle with 0xff: an Error or a mesh that validates.
    std::string bad = data;
    std::memset(bad.data() + bad.size() / 2, 0xff, std::min<std::size_t>(64, bad.size() / 2));
    const std::string corrupt = writeFile(dir / ("corrupt_" + fs::path(src).stem().string() + ext), bad);
    SCOPED_TRACE(corrupt);
    try {
      const TetMesh m = readMesh(corrupt, o);
      EXPECT_NO_THROW(m.validate());
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(corrupt), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ptvr
