// io/MeshFormats: the table is well formed, and what readMesh does with a row (--format
// by name, the sniff, the header check) holds for every row, so a new row is tested too.
#include "io/MeshFormats.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "TestFiles.h"

namespace ptvr {
namespace {

using test::errorOf;
using test::scratchDir;
using test::writeFile;

TEST(MeshFormats, NamesAndExtensionsAreUniqueAndLowerCase) {
  std::set<std::string> names, extensions;
  for (const auto& f : io::meshFormats()) {
    SCOPED_TRACE(f.name);
    EXPECT_TRUE(names.insert(f.name).second);
    EXPECT_EQ(std::string(f.name).find_first_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ "), std::string::npos);
    EXPECT_NE(f.read, nullptr);
    EXPECT_FALSE(f.extensions.empty());
    for (const std::string e : f.extensions) {
      EXPECT_TRUE(extensions.insert(e).second) << e << " belongs to two formats";
      EXPECT_EQ(e[0], '.');
      EXPECT_EQ(e.find_first_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ"), std::string::npos) << e;
    }
    if (f.sniff.fits) {
      EXPECT_STRNE(f.sniff.function, "");
      EXPECT_STRNE(f.sniff.what, "");
    }
  }
  // One format takes --q, or readMesh could not tell which.
  int q = 0;
  for (const auto& f : io::meshFormats()) q += f.takesQFile;
  EXPECT_EQ(q, 1);
}

TEST(MeshFormats, FindByNameInAnyCase) {
  for (const auto& f : io::meshFormats()) {
    std::string upper = f.name;
    for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(io::findMeshFormat(f.name), &f);
    EXPECT_EQ(io::findMeshFormat(upper), &f);
  }
  EXPECT_EQ(io::findMeshFormat("stl"), nullptr);
  EXPECT_EQ(io::findMeshFormat(""), nullptr);
}

TEST(MeshFormats, EveryRowIsListedAndDetectedByItsExtensions) {
  const auto listed = supportedFormats();
  ASSERT_EQ(listed.size(), io::meshFormats().size());
  const std::string unknown = errorOf([] {
    ReadOptions o;
    o.format = "nope";
    (void)detectFormat("x.vtu", o);
  });
  for (std::size_t i = 0; i < listed.size(); ++i) {
    const auto& f = io::meshFormats()[i];
    EXPECT_EQ(listed[i].rfind(std::string(f.name) + " (", 0), 0u) << listed[i];
    EXPECT_NE(unknown.find(listed[i]), std::string::npos) << unknown;
    for (const std::string e : f.extensions) {
      EXPECT_EQ(detectFormat("mesh" + e), f.name);
      std::string upper = e;
      for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
      EXPECT_EQ(detectFormat("MESH" + upper), f.name);
    }
  }
}

TEST(MeshFormats, EverySniffRefusesAPngAndAnEmptyFile) {
  const auto dir = scratchDir();
  for (const auto& f : io::meshFormats()) {
    if (!f.sniff.fits) continue;
    SCOPED_TRACE(f.name);
    ReadOptions o;
    o.format = f.name;
    const std::string png = writeFile(dir / (std::string("png.") + f.name), "\x89PNG\r\n\x1a\nIHDR0000");
    EXPECT_EQ(errorOf([&] { readMesh(png, o); }).rfind(std::string(f.sniff.function) + ": " + png + ": not " +
                                                           f.sniff.what + ": it starts like a PNG image",
                                                       0),
              0u)
        << errorOf([&] { readMesh(png, o); });
    const std::string empty = writeFile(dir / (std::string("empty.") + f.name), "");
    EXPECT_EQ(errorOf([&] { readMesh(empty, o); }), "readMesh: " + empty + ": the file is empty");
  }
}

TEST(MeshFormats, HeaderChecksRefuseCountsTheFileCannotHold) {
  const auto dir = scratchDir();
  const std::string vtk = writeFile(dir / "huge.vtk",
                                    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                    "POINTS 9999999999 float\n");
  EXPECT_EQ(errorOf([&] { readMesh(vtk); }),
            "readMesh: " + vtk + ": line 5 (POINTS 9999999999 float) asks for 29999999997 values, but the file "
            "(85 bytes) can hold at most 85: a corrupt or hostile header");
  const std::string vtu = writeFile(dir / "huge.vtu",
                                    "<?xml version=\"1.0\"?><VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>"
                                    "<Piece NumberOfPoints=\"99999999999\" NumberOfCells=\"1\"></Piece>"
                                    "</UnstructuredGrid></VTKFile>");
  EXPECT_NE(errorOf([&] { readMesh(vtu); }).find(": NumberOfPoints=\"99999999999\" asks for 299999999997 values"),
            std::string::npos)
      << errorOf([&] { readMesh(vtu); });
}

TEST(MeshFormats, QFileOnlyForTheFormatThatTakesIt) {
  const auto dir = scratchDir();
  const std::string off = writeFile(dir / "t.off", "4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 3\n");
  ReadOptions o;
  o.qFile = off;
  EXPECT_EQ(detectFormat("anything.bin", o), "plot3d");
  o.format = "off";
  EXPECT_EQ(errorOf([&] { readMesh(off, o); }),
            "readMesh: " + off + ": --q " + off + " is only for PLOT3D grids, but the format is off");
}

}  // namespace
}  // namespace ptvr
