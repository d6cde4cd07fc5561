// readMesh() on the team's real meshes (counts and quirks), on generated grids
// (conforming splits, PLOT3D layouts, iblank) and on hand-made bad files.
#include "io/MeshReader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "io/MeshInfo.h"
#include "TestFiles.h"
#include "../common/StatsChecks.h"

namespace ptvr {
namespace {

using test::hasNote;

using test::scratchDir;
using test::timed;
using test::writeFile;

const PointArray* findArray(const TetMesh& mesh, const std::string& name) {
  for (const auto& a : mesh.arrays)
    if (a.name == name) return &a;
  return nullptr;
}

std::vector<std::string> names(const TetMesh& mesh) {
  std::vector<std::string> out;
  for (const auto& a : mesh.arrays) out.push_back(a.name);
  return out;
}


// Loads once and prints the time: the figures quoted in reports come from here.
TetMesh loadTimed(const std::string& path, const ReadOptions& options, const char* label) {
  TetMesh mesh;
  const double s = timed([&] { mesh = readMesh(path, options); });
  std::printf("[ load time ] %-13s %7.3f s  (%zu vertices, %zu tets)\n", label, s,
              mesh.vertexCount(), mesh.cellCount());
  return mesh;
}

ReadOptions withQ(const char* q) {
  ReadOptions o;
  o.qFile = test::sharedMesh(q);
  return o;
}

// --- the shared real meshes --------------------------------------------------------

TEST(MeshReaderTest, SpxCountsAndQuirks) {
  PTVR_REQUIRE_SHARED(path, "spx/spx.inp");
  const TetMesh mesh = loadTimed(path, {}, "spx");
  EXPECT_EQ(mesh.vertexCount(), 2896u);
  EXPECT_EQ(mesh.cellCount(), 12936u);
  const auto& q = mesh.quality();
  EXPECT_EQ(q.negative, 12924u);
  EXPECT_EQ(q.positive, 11u);
  EXPECT_EQ(q.degenerate, 1u);
  EXPECT_EQ(q.repeatedVertexCells, 1u);  // cell 1 is "tet 1 1 2 21"
  EXPECT_EQ(mesh.tets[0][0], mesh.tets[0][1]);
  EXPECT_EQ(q.nonManifoldFaces, 0u);
  // SOURCE.txt counts 2,764 with the repeated-vertex cell's faces; TetMesh leaves a
  // cell that repeats a vertex out of the adjacency, which removes two of them.
  EXPECT_EQ(mesh.boundaryFaces().size(), 2762u);
  EXPECT_FALSE(mesh.boundaryConvex());
  const PointArray* density = findArray(mesh, "density");
  ASSERT_NE(density, nullptr) << "arrays: " << ::testing::PrintToString(names(mesh));
  const auto r = mesh.range(mesh.arrayIndex("density"));
  EXPECT_FLOAT_EQ(r.lo, 0.2f);
  EXPECT_FLOAT_EQ(r.hi, 1.0f);
  const std::string info = describeMesh(mesh);
  EXPECT_NE(info.find("12,924 negative"), std::string::npos) << info;
  EXPECT_NE(info.find("MIXED orientation"), std::string::npos) << info;
}

TEST(MeshReaderTest, PostVtkCounts) {
  PTVR_REQUIRE_SHARED(path, "vtkdata-post-tets/post.vtk");
  const TetMesh mesh = loadTimed(path, {}, "post.vtk");
  EXPECT_EQ(mesh.vertexCount(), 2288u);
  EXPECT_EQ(mesh.cellCount(), 8750u);
  EXPECT_EQ(mesh.boundaryFaces().size(), 1980u);
  EXPECT_EQ(mesh.quality().positive, 8750u);
  const auto r = mesh.range(mesh.arrayIndex("Pressure"));
  EXPECT_NEAR(r.lo, 0.35537, 1e-5);
  EXPECT_NEAR(r.hi, 1.64124, 1e-5);
  const Bounds& b = mesh.bounds();
  EXPECT_NEAR(b.lo.x, -2.840, 1e-3);
  EXPECT_NEAR(b.hi.z, 1.1255, 1e-3);
}

TEST(MeshReaderTest, BundledDefaultMeshIsPostVtk) {
  const std::string path = std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk";
  const TetMesh mesh = readMesh(path);
  EXPECT_EQ(mesh.vertexCount(), 2288u);
  EXPECT_EQ(mesh.cellCount(), 8750u);
  EXPECT_NO_THROW(mesh.arrayIndex("Pressure"));
}

TEST(MeshReaderTest, BluntFinSplitsConformingWith77FlatTets) {
  PTVR_REQUIRE_SHARED(path, "bluntfin/bluntfinxyz.bin");
  const TetMesh mesh = loadTimed(path, withQ("bluntfin/bluntfinq.bin"), "bluntfin");
  EXPECT_EQ(mesh.vertexCount(), 40960u);
  EXPECT_EQ(mesh.cellCount(), 187395u);
  // Boundary quads of a 40x32x32 block: 2 (39*31 + 39*31 + 31*31) = 6,758.
  EXPECT_EQ(mesh.boundaryFaces().size(), 2u * 6758u);
  EXPECT_EQ(mesh.quality().nonManifoldFaces, 0u);
  EXPECT_EQ(mesh.quality().degenerate, 77u);
  EXPECT_TRUE(hasNote(mesh, "37,479 hexahedra split into 187,395 tetrahedra"));
  for (const char* name : {"Density", "StagnationEnergy", "Momentum", "Momentum_X", "Momentum_Y",
                           "Momentum_Z", "Pressure"})
    EXPECT_NE(findArray(mesh, name), nullptr) << name;
  const auto d = mesh.range(mesh.arrayIndex("Density"));
  EXPECT_NEAR(d.lo, 0.1926, 1e-4);
  EXPECT_NEAR(d.hi, 4.9775, 1e-4);
  const auto p = mesh.range(mesh.arrayIndex("Pressure"));
  EXPECT_NEAR(p.lo, 0.2595, 1e-3);
  EXPECT_NEAR(p.hi, 10.013, 1e-2);
  const auto m = mesh.range(mesh.arrayIndex("Momentum"));
  EXPECT_NEAR(m.hi, 6.256, 1e-3);
}

TEST(MeshReaderTest, CombustionCountsAndConstantEnergy) {
  PTVR_REQUIRE_SHARED(path, "combustion/combxyz.bin");
  const TetMesh mesh = loadTimed(path, withQ("combustion/combq.bin"), "combustion");
  EXPECT_EQ(mesh.vertexCount(), 47025u);
  EXPECT_EQ(mesh.cellCount(), 215040u);
  EXPECT_EQ(mesh.boundaryFaces().size(), 15616u);
  EXPECT_EQ(mesh.quality().nonManifoldFaces, 0u);
  EXPECT_EQ(mesh.quality().degenerate, 0u);
  EXPECT_TRUE(mesh.range(mesh.arrayIndex("StagnationEnergy")).constant());
  const auto d = mesh.range(mesh.arrayIndex("Density"));
  EXPECT_NEAR(d.lo, 0.19781, 1e-4);
  EXPECT_NEAR(d.hi, 0.71042, 1e-4);
  EXPECT_NE(describeMesh(mesh).find("CONSTANT"), std::string::npos);
}

TEST(MeshReaderTest, OxygenPostIblankAndPeriodicSeam) {
  PTVR_REQUIRE_SHARED(path, "oxygen-post/postxyz.bin");
  const TetMesh mesh = loadTimed(path, withQ("oxygen-post/postq.bin"), "oxygen-post");
  // The -1 iblank fringe points are kept: only 0 blanks.
  EXPECT_EQ(mesh.vertexCount(), 109744u);
  EXPECT_EQ(mesh.cellCount(), 513375u);
  EXPECT_TRUE(hasNote(mesh, "iblank"));
  EXPECT_EQ(mesh.boundaryFaces().size(), 27676u);
  EXPECT_EQ(mesh.quality().nonManifoldFaces, 0u);
  EXPECT_TRUE(mesh.range(mesh.arrayIndex("Density")).constant());
  EXPECT_FLOAT_EQ(mesh.range(mesh.arrayIndex("Density")).lo, 1.0f);
  const SeamInfo seams = findSeams(mesh);
  EXPECT_EQ(seams.duplicateVertices, 38u * 38u);  // the j=75 plane repeats j=0
  EXPECT_EQ(seams.seamBoundaryFaces, 5476u);      // 2 sides x 37 x 37 quads x 2 triangles
  const std::string info = describeMesh(mesh);
  EXPECT_NE(info.find("1,444 coincident"), std::string::npos) << info;
  EXPECT_NE(info.find("5,476 boundary faces lie on such a seam"), std::string::npos) << info;
  EXPECT_NE(info.find("Density"), std::string::npos);
}

TEST(MeshReaderTest, DiskOutRefExodus) {
  PTVR_REQUIRE_SHARED(path, "disk_out_ref/disk_out_ref.ex2");
  const TetMesh mesh = loadTimed(path, {}, "disk_out_ref");
  EXPECT_EQ(mesh.vertexCount(), 8499u);
  EXPECT_EQ(mesh.cellCount(), 44832u);
  EXPECT_EQ(mesh.quality().nonManifoldFaces, 0u);
  EXPECT_EQ(mesh.quality().degenerate, 0u);
  EXPECT_EQ(mesh.times.size(), 1u);
  for (const char* name : {"Temp", "Pres", "AsH3", "GaMe3", "CH4", "H2", "V", "V_X", "V_Y", "V_Z"})
    EXPECT_NE(findArray(mesh, name), nullptr) << name << " in " << ::testing::PrintToString(names(mesh));
  const auto t = mesh.range(mesh.arrayIndex("Temp"));
  EXPECT_NEAR(t.lo, 293.15, 1e-3);
  EXPECT_NEAR(t.hi, 913.15, 1e-3);
  EXPECT_TRUE(hasNote(mesh, "7,472 hexahedra split into 44,832 tetrahedra"));
}

TEST(MeshReaderTest, ArraySelection) {
  PTVR_REQUIRE_SHARED(path, "disk_out_ref/disk_out_ref.ex2");
  ReadOptions o;
  o.arrays = {"Temp", "V_Z"};
  const TetMesh mesh = readMesh(path, o);
  EXPECT_EQ(names(mesh), (std::vector<std::string>{"Temp", "V_Z"}));
  o.arrays = {"Nope"};
  EXPECT_ERROR_WITH(readMesh(path, o), path, "no point array 'Nope'", "Temp");
  o.arrays = {};
  o.timeStep = 3;
  EXPECT_ERROR_WITH(readMesh(path, o), path, "--time-step 3", "1 time step");
}

TEST(MeshReaderTest, Plot3dArraySelectionSkipsPressure) {
  PTVR_REQUIRE_SHARED(path, "bluntfin/bluntfinxyz.bin");
  ReadOptions o = withQ("bluntfin/bluntfinq.bin");
  o.arrays = {"Density"};
  const TetMesh mesh = readMesh(path, o);
  EXPECT_EQ(names(mesh), (std::vector<std::string>{"Density"}));
  o.arrays = {"Vorticity"};
  EXPECT_ERROR_WITH(readMesh(path, o), "no point array 'Vorticity'", "Pressure");
  // Format by name: the grid alone (no q file) has geometry and no arrays.
  ReadOptions g;
  g.format = "plot3d";
  EXPECT_TRUE(readMesh(path, g).arrays.empty());
}

// --- generated grids: conforming splits ----------------------------------------------

// A legacy ASCII unstructured grid of n^3 hexahedra (VTK vertex order) on a unit-spaced
// lattice; `jitter` moves interior points so the cells are not cubes.
std::string hexGridVtk(int n, double jitter) {
  std::ostringstream os;
  os << "# vtk DataFile Version 3.0\nhexes\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  const int m = n + 1;
  os << "POINTS " << m * m * m << " double\n";
  auto id = [m](int i, int j, int k) { return i + m * (j + m * k); };
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const bool interior = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
        const double d = interior ? jitter * std::sin(1.7 * i + 2.3 * j + 3.1 * k) : 0.0;
        os << i + d << " " << j - d << " " << k + 0.5 * d << "\n";
      }
  os << "CELLS " << n * n * n << " " << 9 * n * n * n << "\n";
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        os << "8 " << id(i, j, k) << " " << id(i + 1, j, k) << " " << id(i + 1, j + 1, k) << " "
           << id(i, j + 1, k) << " " << id(i, j, k + 1) << " " << id(i + 1, j, k + 1) << " "
           << id(i + 1, j + 1, k + 1) << " " << id(i, j + 1, k + 1) << "\n";
  os << "CELL_TYPES " << n * n * n << "\n";
  for (int c = 0; c < n * n * n; ++c) os << "12\n";
  os << "POINT_DATA " << m * m * m << "\nSCALARS s float 1\nLOOKUP_TABLE default\n";
  for (int p = 0; p < m * m * m; ++p) os << p << "\n";
  return os.str();
}

double totalVolume(const TetMesh& mesh) {
  double v = 0;
  for (double x : mesh.signedVolumes()) v += std::abs(x);
  return v;
}

TEST(MeshReaderTest, UnstructuredHexesSplitConforming) {
  const auto dir = scratchDir();
  for (double jitter : {0.0, 0.2}) {
    const int n = 4;
    const std::string path = writeFile(dir / ("hex" + std::to_string(int(jitter * 10)) + ".vtk"),
                                       hexGridVtk(n, jitter));
    const TetMesh mesh = readMesh(path);
    SCOPED_TRACE(path);
    EXPECT_EQ(mesh.vertexCount(), std::size_t((n + 1) * (n + 1) * (n + 1)));
    EXPECT_EQ(mesh.cellCount() % std::size_t(n * n * n), 0u);
    // Conforming: every boundary quad becomes exactly two triangles and no interior
    // face is left unmatched or shared by three cells.
    EXPECT_EQ(mesh.boundaryFaces().size(), 2u * 6u * std::size_t(n * n));
    EXPECT_EQ(mesh.quality().nonManifoldFaces, 0u);
    EXPECT_EQ(mesh.quality().degenerate, 0u);
    EXPECT_NEAR(totalVolume(mesh), double(n * n * n), 1e-9);
    EXPECT_TRUE(hasNote(mesh, "64 hexahedra split into"));
    EXPECT_NE(findArray(mesh, "s"), nullptr);
  }
}

TEST(MeshReaderTest, StructuredGridFiveTetSplit) {
  const auto dir = scratchDir();
  const int ni = 3, nj = 4, nk = 5;
  std::ostringstream os;
  os << "# vtk DataFile Version 3.0\nsg\nASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS " << ni << " "
     << nj << " " << nk << "\nPOINTS " << ni * nj * nk << " float\n";
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) os << i << " " << j + 0.1 * i << " " << k << "\n";
  const std::string path = writeFile(dir / "grid.vtk", os.str());
  const TetMesh mesh = readMesh(path);
  const std::size_t hexes = std::size_t((ni - 1) * (nj - 1) * (nk - 1));
  EXPECT_EQ(mesh.cellCount(), 5 * hexes);
  const std::size_t quads = 2 * std::size_t((ni - 1) * (nj - 1) + (nj - 1) * (nk - 1) + (ni - 1) * (nk - 1));
  EXPECT_EQ(mesh.boundaryFaces().size(), 2 * quads);
  EXPECT_EQ(mesh.quality().nonManifoldFaces, 0u);
  EXPECT_NEAR(totalVolume(mesh), double(hexes), 1e-5);
}

TEST(MeshReaderTest, WedgesAndPyramidsSplit) {
  // One hexahedron's volume as a wedge (prism) beside a pyramid and a tetrahedron that
  // fill the unit cube x in [1,2] ... keep it simple: a unit wedge and a unit pyramid.
  const auto dir = scratchDir();
  const std::string path = writeFile(dir / "mixed.vtk",
      "# vtk DataFile Version 3.0\nmixed\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 11 double\n"
      "0 0 0  1 0 0  0 1 0  0 0 1  1 0 1  0 1 1\n"   // wedge 0..5
      "3 0 0  4 0 0  4 1 0  3 1 0  3.5 0.5 1\n"     // pyramid 6..10
      "CELLS 2 13\n6 0 1 2 3 4 5\n5 6 7 8 9 10\n"
      "CELL_TYPES 2\n13\n14\n");
  const TetMesh mesh = readMesh(path);
  EXPECT_EQ(mesh.cellCount(), 3u + 2u);  // a wedge -> 3 tets, a pyramid -> 2
  EXPECT_EQ(mesh.quality().degenerate, 0u);
  EXPECT_NEAR(totalVolume(mesh), 0.5 + 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(hasNote(mesh, "1 wedge, 1 pyramid split into 5 tetrahedra"));
}

// --- PLOT3D layouts and iblank --------------------------------------------------------

void putInt(std::string& s, std::int32_t v, bool big) {
  auto u = static_cast<std::uint32_t>(v);
  for (int b = 0; b < 4; ++b) {
    const int shift = big ? 24 - 8 * b : 8 * b;
    s += static_cast<char>((u >> shift) & 0xFF);
  }
}
void putFloat(std::string& s, float v, bool big) { putInt(s, std::bit_cast<std::int32_t>(v), big); }

// A 3x3x3 PLOT3D grid (unit lattice); iblank values given when `iblank` is non-empty.
std::string plot3dGrid(bool big, const std::vector<int>& iblank) {
  std::string s;
  for (int d = 0; d < 3; ++d) putInt(s, 3, big);
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) putFloat(s, float(axis == 0 ? i : axis == 1 ? j : k), big);
  for (int v : iblank) putInt(s, v, big);
  return s;
}

TEST(MeshReaderTest, Plot3dDetectsByteOrderAndIblank) {
  const auto dir = scratchDir();
  ReadOptions o;
  o.format = "plot3d";
  const TetMesh little = readMesh(writeFile(dir / "little.xyz", plot3dGrid(false, {})), o);
  EXPECT_EQ(little.vertexCount(), 27u);
  EXPECT_EQ(little.cellCount(), 40u);
  EXPECT_NEAR(totalVolume(little), 8.0, 1e-6);
  EXPECT_TRUE(hasNote(little, "little-endian"));

  // Fortran unformatted: each record wrapped in its byte count.
  const std::string plain = plot3dGrid(false, {});
  std::string fortran;
  putInt(fortran, 12, false);
  fortran += plain.substr(0, 12);
  putInt(fortran, 12, false);
  putInt(fortran, int(plain.size() - 12), false);
  fortran += plain.substr(12);
  putInt(fortran, int(plain.size() - 12), false);
  const TetMesh records = readMesh(writeFile(dir / "fortran.p3d", fortran));
  EXPECT_EQ(records.cellCount(), 40u);
  EXPECT_NEAR(totalVolume(records), 8.0, 1e-6);
  EXPECT_TRUE(hasNote(records, "Fortran records"));

  // Only iblank 0 blanks: point 0 (a corner, in one hexahedron) goes; the -1 and 2
  // points stay.
  std::vector<int> ib(27, 1);
  ib[0] = 0;
  ib[13] = -1;
  ib[26] = 2;
  const TetMesh blanked = readMesh(writeFile(dir / "blanked.x", plot3dGrid(true, ib)));
  EXPECT_EQ(blanked.vertexCount(), 26u);
  EXPECT_EQ(blanked.cellCount(), 35u);
  EXPECT_TRUE(hasNote(blanked, "1 point blanked"));
  EXPECT_TRUE(hasNote(blanked, "big-endian"));
}

TEST(MeshReaderTest, Plot3dBadSizeIsRefused) {
  const auto dir = scratchDir();
  std::string s = plot3dGrid(true, {});
  s.resize(s.size() - 7);
  const std::string path = writeFile(dir / "cut.xyz", s);
  EXPECT_ERROR_WITH(readMesh(path), path, "not a 3-D whole-file binary PLOT3D grid", "329 bytes");
}

// --- bad files ----------------------------------------------------------------------

TEST(MeshReaderTest, MissingFileAndUnknownExtension) {
  const auto dir = scratchDir();
  const std::string missing = (dir / "nothere.vtu").string();
  EXPECT_ERROR_WITH(readMesh(missing), "readMesh: " + missing + ": no such file");
  const std::string odd = writeFile(dir / "mesh.xyzw", "hello");
  EXPECT_ERROR_WITH(readMesh(odd), odd, "unknown extension '.xyzw'", "vtu (.vtu)", "off (.off)",
                    "exodus");
  ReadOptions o;
  o.format = "stl";
  EXPECT_ERROR_WITH(readMesh(odd, o), odd, "unknown format 'stl'", "plot3d");
  o = {};
  o.qFile = (dir / "noq.q").string();
  const std::string xyz = writeFile(dir / "g.xyz", plot3dGrid(true, {}));
  EXPECT_ERROR_WITH(readMesh(xyz, o), o.qFile, "no such file", "q file");
  EXPECT_FALSE(supportedFormats().empty());
}

TEST(MeshReaderTest, RefusesTrianglesAndQuadsWithCounts) {
  const auto dir = scratchDir();
  const std::string path = writeFile(dir / "surface.vtk",
      "# vtk DataFile Version 3.0\nsurface\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 5 float\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1\n"
      "CELLS 4 18\n3 0 1 2\n3 0 2 3\n4 0 1 2 3\n4 0 1 2 4\n"
      "CELL_TYPES 4\n5\n5\n9\n10\n");
  EXPECT_ERROR_WITH(readMesh(path), path, "2 triangles", "1 quad", "first: cell 0");
}

TEST(MeshReaderTest, RefusesOutOfRangeIndex) {
  const auto dir = scratchDir();
  const std::string path = writeFile(dir / "range.vtk",
      "# vtk DataFile Version 3.0\nrange\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n"
      "CELLS 2 10\n4 0 1 2 3\n4 0 1 2 99\nCELL_TYPES 2\n10\n10\n");
  EXPECT_ERROR_WITH(readMesh(path), path, "cell 1 has vertex 99", "4 vertices");
  // The same through the splitting path (a hexahedron with a bad vertex).
  const std::string hex = writeFile(dir / "hexrange.vtk",
      "# vtk DataFile Version 3.0\nrange\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 8 float\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n"
      "CELLS 1 9\n8 0 1 2 3 4 5 6 80\nCELL_TYPES 1\n12\n");
  EXPECT_ERROR_WITH(readMesh(hex), hex, "cell 0 has vertex 80", "8 vertices");
}

TEST(MeshReaderTest, TruncatedVtkIsAnErrorNotStderr) {
  const auto dir = scratchDir();
  const std::string path = writeFile(dir / "short.vtk",
      "# vtk DataFile Version 3.0\nshort\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 4 float\n0 0 0 1 0 0\n");
  const std::string garbage = writeFile(dir / "garbage.vtu", "this is not XML\n");
  ::testing::internal::CaptureStderr();
  EXPECT_ERROR_WITH(readMesh(path), path, "VTK could not read the file");
  EXPECT_ERROR_WITH(readMesh(garbage), garbage, "not a VTK XML file", "this is not XML");
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "") << "VTK printed to stderr";
}

// A legacy BINARY file (big-endian floats), so NaN and Inf can be spelled exactly.
std::string binaryTetVtk(float badCoordinate, float badScalar) {
  std::string s = "# vtk DataFile Version 3.0\nbinary\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n";
  const float p[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, badCoordinate};
  for (float f : p) putFloat(s, f, true);
  s += "\nCELLS 1 5\n";
  for (int v : {4, 0, 1, 2, 3}) putInt(s, v, true);
  s += "\nCELL_TYPES 1\n";
  putInt(s, 10, true);
  s += "\nPOINT_DATA 4\nSCALARS s float 1\nLOOKUP_TABLE default\n";
  for (float f : {0.f, badScalar, 2.f, 3.f}) putFloat(s, f, true);
  s += "\n";
  return s;
}

TEST(MeshReaderTest, RefusesNanAndInf) {
  const auto dir = scratchDir();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::string good = writeFile(dir / "good.vtk", binaryTetVtk(1.f, 1.f));
  EXPECT_EQ(readMesh(good).cellCount(), 1u);
  const std::string badPoint = writeFile(dir / "nanpoint.vtk", binaryTetVtk(nan, 1.f));
  EXPECT_ERROR_WITH(readMesh(badPoint), badPoint, "vertex 3 has a non-finite coordinate");
  const std::string infPoint = writeFile(dir / "infpoint.vtk", binaryTetVtk(inf, 1.f));
  EXPECT_ERROR_WITH(readMesh(infPoint), infPoint, "vertex 3 has a non-finite coordinate");
  const std::string badScalar = writeFile(dir / "nanscalar.vtk", binaryTetVtk(1.f, nan));
  EXPECT_ERROR_WITH(readMesh(badScalar), badScalar, "point array 's' is not finite at vertex 1");
  const std::string infScalar = writeFile(dir / "infscalar.vtk", binaryTetVtk(1.f, -inf));
  EXPECT_ERROR_WITH(readMesh(infScalar), infScalar, "point array 's' is not finite at vertex 1");
}

TEST(MeshReaderTest, AvsUcdErrorsNameTheLine) {
  const auto dir = scratchDir();
  const std::string header = "# comment\n4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
  const std::string good = writeFile(dir / "good.inp", header + "1 1 tet 1 2 3 4\n");
  EXPECT_EQ(readMesh(good).cellCount(), 1u);
  const std::string badNode = writeFile(dir / "badnode.inp", header + "1 1 tet 1 2 3 9\n");
  EXPECT_ERROR_WITH(readMesh(badNode), badNode, "line 7", "node 9");
  const std::string cut = writeFile(dir / "cut.inp", "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n");
  EXPECT_ERROR_WITH(readMesh(cut), cut, "file ends at line 3", "expected 4 nodes, found 2");
  const std::string tri = writeFile(dir / "tri.inp", header + "1 1 tri 1 2 3\n");
  EXPECT_ERROR_WITH(readMesh(tri), tri, "1 triangle");
}

}  // namespace
}  // namespace ptvr
