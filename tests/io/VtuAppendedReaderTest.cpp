// io/VtuAppendedReader: the .vtu reader's own decoder against VTK's reader. Files are
// written here by VTK's own writer in every variant it offers; what the decoder handles
// must come out bit for bit as through VTK (positions, cells, arrays and their selection,
// notes), what it does not must be declined with the reason and read through VTK, and a
// bad file must give the very error message the VTK path gives.
#include "io/VtuAppendedReader.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/Error.h"
#include "io/InputChecks.h"
#include "io/MeshWriter.h"
#include "io/MappedFile.h"
#include "io/VtuAppendedData.h"
#include "io/VtuReader.h"
#include "TestFiles.h"
#include "../common/StatsChecks.h"

namespace ptvr {
namespace {

struct GridSpec {
  bool floatPoints = false;    // Float32 instead of Float64 coordinates
  bool stringFirst = false;    // a string array before the numeric ones
  bool hexahedron = false;     // one more cell: a hexahedron (VTK splits it)
};

// Five points, two tetrahedra sharing a face, arrays s (float), V (3 doubles), T (2 ints).
vtkNew<vtkUnstructuredGrid> grid(const GridSpec& spec) {
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> points;
  points->SetDataType(spec.floatPoints ? VTK_FLOAT : VTK_DOUBLE);
  const double xyz[][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.1}, {1, 1, 1.3},
                           {2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}, {2, 0, 1}, {3, 0, 1}, {3, 1, 1}, {2, 1, 1}};
  const int np = spec.hexahedron ? 13 : 5;
  for (int i = 0; i < np; ++i) points->InsertNextPoint(xyz[i][0] + 0.1 * i, xyz[i][1], xyz[i][2] * (1 + 1e-3 * i));
  g->SetPoints(points);
  const vtkIdType t0[4] = {0, 1, 2, 3}, t1[4] = {1, 2, 3, 4};
  g->InsertNextCell(VTK_TETRA, 4, t0);
  g->InsertNextCell(VTK_TETRA, 4, t1);
  if (spec.hexahedron) {
    const vtkIdType h[8] = {5, 6, 7, 8, 9, 10, 11, 12};
    g->InsertNextCell(VTK_HEXAHEDRON, 8, h);
  }
  if (spec.stringFirst) {
    vtkNew<vtkStringArray> names;
    names->SetName("label");
    for (int i = 0; i < np; ++i) names->InsertNextValue(std::string("p").append(std::to_string(i)));
    g->GetPointData()->AddArray(names);
  }
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  vtkNew<vtkDoubleArray> v;
  v->SetName("V");
  v->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> t;
  t->SetName("T");
  t->SetNumberOfComponents(2);
  for (int i = 0; i < np; ++i) {
    s->InsertNextValue(0.3f * float(i) - 0.1f);
    v->InsertNextTuple3(0.1 * i + 1.0 / 3.0, -0.7 * i, 1e-3 * i * i);
    t->InsertNextTuple2(i * 7, -i);
  }
  g->GetPointData()->AddArray(s);
  g->GetPointData()->AddArray(v);
  g->GetPointData()->AddArray(t);
  return g;
}

using Configure = std::function<void(vtkXMLUnstructuredGridWriter&)>;

// This test's scratch folder (emptied on the test's first call only).
const std::filesystem::path& scratch() {
  static std::string test;
  static std::filesystem::path dir;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  if (name != test) {
    test = name;
    dir = test::scratchDir();
  }
  return dir;
}

std::string write(const std::string& name, const GridSpec& spec, const Configure& configure) {
  const std::string path = (scratch() / name).string();
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.c_str());
  auto g = grid(spec);
  w->SetInputData(g);
  w->SetDataModeToAppended();
  w->SetEncodeAppendedData(0);
  w->SetCompressorTypeToZLib();
  configure(*w);
  EXPECT_EQ(w->Write(), 1) << path;
  return path;
}

std::vector<std::string> notesBut(const TetMesh& m, const std::string& skip) {
  std::vector<std::string> out;
  for (const auto& n : m.readerNotes)
    if (n.rfind(skip, 0) != 0) out.push_back(n);
  return out;
}

void expectSameMesh(const TetMesh& a, const TetMesh& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(a.positions[0])));
  EXPECT_EQ(a.tets, b.tets);
  ASSERT_EQ(a.arrays.size(), b.arrays.size());
  for (std::size_t i = 0; i < a.arrays.size(); ++i) {
    EXPECT_EQ(a.arrays[i].name, b.arrays[i].name);
    ASSERT_EQ(a.arrays[i].values.size(), b.arrays[i].values.size());
    EXPECT_EQ(0, std::memcmp(a.arrays[i].values.data(), b.arrays[i].values.data(),
                             a.arrays[i].values.size() * sizeof(float)))
        << "array " << a.arrays[i].name;
  }
  EXPECT_EQ(notesBut(a, "decoder:"), notesBut(b, "decoder:"));
}

// The array selections render, info and --array make.
std::vector<std::pair<std::string, ReadOptions>> selections() {
  std::vector<std::pair<std::string, ReadOptions>> out;
  out.push_back({"all arrays", {}});
  ReadOptions first;
  first.firstArrayOnly = true;
  out.push_back({"first array only", first});
  for (const char* a : {"s", "V", "V_Y", "T_1", "T"}) {
    ReadOptions o;
    o.arrays = {a};
    out.push_back({std::string("--array ") + a, o});
  }
  return out;
}

TEST(VtuAppendedReader, ReadsWhatVtkReadsBitForBit) {
  const std::vector<std::pair<std::string, Configure>> variants = {
      {"zlib, UInt64 headers", [](vtkXMLUnstructuredGridWriter& w) { w.SetHeaderTypeToUInt64(); }},
      {"zlib, UInt32 headers", [](vtkXMLUnstructuredGridWriter& w) { w.SetHeaderTypeToUInt32(); }},
      {"raw", [](vtkXMLUnstructuredGridWriter& w) { w.SetCompressorTypeToNone(); }},
      {"raw, Int32 ids", [](vtkXMLUnstructuredGridWriter& w) {
         w.SetCompressorTypeToNone();
         w.SetIdTypeToInt32();
       }},
      {"zlib, small blocks", [](vtkXMLUnstructuredGridWriter& w) { w.SetBlockSize(16); }},
  };
  int k = 0;
  for (const auto& [name, configure] : variants)
    for (bool floatPoints : {false, true}) {
      const std::string path = write(std::to_string(k++).append(".vtu"), {floatPoints}, configure);
      const io::MappedFile file(path);
      for (const auto& [label, options] : selections()) {
        const std::string what = name + (floatPoints ? ", Float32 points, " : ", Float64 points, ") + label;
        const auto fast = io::readVtuAppended(file.bytes(), path, options);
        ASSERT_TRUE(fast.mesh) << what << ": declined: " << fast.declined;
        expectSameMesh(*fast.mesh, io::readVtuWithVtk(path, options), what);
        EXPECT_TRUE(test::hasNote(io::readVtu(path, options), "decoder: ptvr's own")) << what;
      }
    }
}

TEST(VtuAppendedReader, DeclinesWhatItDoesNotHandleAndVtkReadsIt) {
  struct Case {
    std::string name;
    GridSpec spec;
    Configure configure;
    std::string reason;
    ReadOptions options;
  };
  ReadOptions first;
  first.firstArrayOnly = true;
  const std::vector<Case> cases = {
      {"ascii", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetDataModeToAscii(); }, "inline ascii data", {}},
      {"inline binary", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetDataModeToBinary(); }, "inline binary data", {}},
      {"base64 appended", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetEncodeAppendedData(1); },
       "appended data encoded as base64", {}},
      {"lz4", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetCompressorTypeToLZ4(); }, "vtkLZ4DataCompressor", {}},
      {"lzma", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetCompressorTypeToLZMA(); }, "vtkLZMADataCompressor", {}},
      {"big-endian", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetByteOrderToBigEndian(); }, "BigEndian", {}},
      {"two pieces", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetNumberOfPieces(2); }, "more than one piece", {}},
      {"a hexahedron", {false, false, true}, [](vtkXMLUnstructuredGridWriter&) {}, "not tetrahedra", {}},
      {"a first string array", {false, true}, [](vtkXMLUnstructuredGridWriter&) {}, "first point array of strings",
       first},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write("declined.vtu", c.spec, c.configure);
    const io::MappedFile file(path);
    const auto fast = io::readVtuAppended(file.bytes(), path, c.options);
    EXPECT_FALSE(fast.mesh);
    EXPECT_NE(fast.declined.find(c.reason), std::string::npos) << fast.declined;
    const TetMesh viaReadVtu = io::readVtu(path, c.options);
    EXPECT_TRUE(test::hasNote(viaReadVtu, "decoder: VTK")) << c.name;
    expectSameMesh(viaReadVtu, io::readVtuWithVtk(path, c.options), c.name);
  }
  // A string array that is not the first is skipped by both, as VTK's path skips it.
  const std::string path = write("string.vtu", {false, true}, [](vtkXMLUnstructuredGridWriter&) {});
  const io::MappedFile file(path);
  const auto fast = io::readVtuAppended(file.bytes(), path, {});
  ASSERT_TRUE(fast.mesh) << fast.declined;
  expectSameMesh(*fast.mesh, io::readVtuWithVtk(path, {}), "string array not first");
}

// readMesh's message, and the one readMesh gave before the decoder existed (VTK's
// reader, then the same finishMesh).
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string vtkPathError(const std::string& path, const ReadOptions& o) {
  return errorOf([&] {
    TetMesh m = io::readVtuWithVtk(path, o);
    io::finishMesh(m, o, "readMesh");
  });
}

// A raw appended file with bytes changed inside its blocks: the same errors as VTK's path.
TEST(VtuAppendedReader, BadFilesGetTheVtkPathsErrors) {
  const std::string good = write("good.vtu", {}, [](vtkXMLUnstructuredGridWriter& w) { w.SetCompressorTypeToNone(); });
  const auto bytes = *io::readFileBytes(good);
  const auto layout = *io::parseVtuLayout(bytes);
  const std::size_t word = layout.header64 ? 8 : 4;
  auto block = [&](const std::string& section, const std::string& name) -> const io::VtuBlock* {
    for (const auto& b : layout.blocks)
      if (b.section == section && (name.empty() || b.name == name)) return &b;
    return nullptr;
  };
  auto at = [&](const std::string& section, const std::string& name) {
    if (const auto* b = block(section, name)) return b->begin + word;  // past the block's size
    ADD_FAILURE() << "no block " << section << "/" << name;
    return std::size_t(0);
  };
  auto patched = [&](const std::string& name, std::size_t offset, const auto value) {
    std::string b = bytes;
    std::memcpy(b.data() + offset, &value, sizeof(value));
    return test::writeFile(scratch() / name, b);
  };
  // A NaN of the points' own type, so that exactly one coordinate changes.
  auto nanCoordinate = [&](const std::string& name) {
    const std::size_t offset = at("Points", "") + 4;
    return block("Points", "")->type == "Float32"
               ? patched(name, offset, std::numeric_limits<float>::quiet_NaN())
               : patched(name, offset + 4, std::numeric_limits<double>::quiet_NaN());
  };
  struct Case {
    std::string path, expect;
  };
  const std::vector<Case> cases = {
      {patched("index_out_of_range.vtu", at("Cells", "connectivity") + 8 * 5, std::int64_t(9)), "has vertex 9"},
      {patched("negative_index.vtu", at("Cells", "connectivity") + 8 * 2, std::int64_t(-2)), "has vertex -2"},
      {nanCoordinate("nan_coordinate.vtu"), "vertex 0 has a non-finite coordinate"},
      {patched("nan_scalar.vtu", at("PointData", "s") + 4 * 1, std::numeric_limits<float>::quiet_NaN()),
       "not finite at vertex 1"},
      {patched("triangle.vtu", at("Cells", "types"), std::uint8_t(VTK_TRIANGLE)), ""},
      {patched("bad_offsets.vtu", at("Cells", "offsets") + 8, std::int64_t(3)), ""},
      {layout.header64 ? patched("huge_block.vtu", at("PointData", "s") - 8, std::uint64_t(1) << 40)
                       : patched("huge_block.vtu", at("PointData", "s") - 4, std::uint32_t(0xfffffff0)),
       ""},
      {test::writeFile(scratch() / "truncated.vtu", bytes.substr(0, bytes.size() - 200)), ""},
      {test::writeFile(scratch() / "cut_header.vtu", bytes.substr(0, at("Points", "") - 4)), ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.path);
    for (bool sanitize : {false, true}) {
      ReadOptions o;
      o.sanitize = sanitize;
      const std::string expected = vtkPathError(c.path, o);
      EXPECT_EQ(errorOf([&] { (void)readMesh(c.path, o); }), expected);
      if (!sanitize && !c.expect.empty()) {
        EXPECT_NE(expected.find(c.expect), std::string::npos) << expected;
      }
    }
  }
}

TEST(VtuAppendedReader, MissingArrayIsTheSameError) {
  const std::string path = write("arrays.vtu", {}, [](vtkXMLUnstructuredGridWriter&) {});
  ReadOptions o;
  o.arrays = {"nope"};
  const std::string fast = errorOf([&] { (void)readMesh(path, o); });
  EXPECT_EQ(fast, vtkPathError(path, o));
  EXPECT_NE(fast.find("no point array 'nope'"), std::string::npos) << fast;
}

// The real meshes, converted to .vtu by writeVtu (VTK's writer: zlib, appended), read
// both ways: the decoder must handle them and give VTK's mesh.
TEST(VtuAppendedReader, RealMeshesBitForBit) {
  const std::vector<std::string> sources = {std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk",
                                            test::sharedMesh("disk_out_ref/disk_out_ref.ex2"),
                                            test::sharedMesh("spx/spx.inp")};
  int k = 0;
  for (const std::string& source : sources) {
    if (source.empty()) continue;
    const std::string path = (scratch() / ("real" + std::to_string(k++) + ".vtu")).string();
    writeVtu(readMesh(source), path);
    const io::MappedFile file(path);
    for (const auto& [label, options] : selections()) {
      if (!options.arrays.empty()) continue;
      const auto fast = io::readVtuAppended(file.bytes(), path, options);
      if (!fast.mesh) {
        ADD_FAILURE() << source << ": declined: " << fast.declined;
        continue;
      }
      expectSameMesh(*fast.mesh, io::readVtuWithVtk(path, options), source + ", " + label);
    }
  }
}

}  // namespace
}  // namespace ptvr
