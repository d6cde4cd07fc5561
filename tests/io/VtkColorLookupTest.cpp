// ptvr's colour lookup against VTK's own vtkColorTransferFunction, over ParaView 5.11
// presets in every colour space ParaView uses (tests/io/data/README.md says where they
// come from): RGB, HSV (with and without HSVWrap), Lab, CIELAB (VTK's Lab/CIEDE2000),
// Diverging and Step. Only this test links VTK's rendering module; the core stays
// VTK-free.
//
// Diverging: ptvr turns the Msh hue the short way round (VTK since its change "Consider
// Hue is circular for diverging interpolation"; the VTK 9.7 wheel does). An older linked
// VTK (Debian's 9.1) interpolates the hue linearly, so across a piece whose ends' hues
// lie either side of ±π it passes through every hue in between (a thin band of wrong
// colour, e.g. in "Viridis (matplotlib)"). With such a VTK, the samples of those pieces
// alone are left out and counted; every other sample is compared.
//
// With PTVR_TF_SAMPLES_OUT=FILE set, ptvr's samples are written there (a JSON object:
// preset name -> [[x, r, g, b], ...]) for tools/compare_tf_with_vtk_wheel.py, which
// compares them with another VTK (the Python wheel's).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkVersion.h>

#include "core/ColorConversion.h"
#include "io/TransferFunctionFile.h"

namespace ptvr {
namespace {

std::string presetsFile() { return std::string(PTVR_SOURCE_DIR) + "/tests/io/data/paraview-5.11-presets.json"; }

nlohmann::json presets() {
  std::ifstream in(presetsFile());
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

// The vtkColorTransferFunction ParaView builds from a preset (vtkSMTransferFunctionProxy:
// the ColorSpace enumeration, HSVWrap 0 unless the preset says 1).
void configure(vtkColorTransferFunction& ctf, const nlohmann::json& p) {
  const std::string space = p.value("ColorSpace", "RGB");
  if (space == "RGB") ctf.SetColorSpaceToRGB();
  else if (space == "HSV") ctf.SetColorSpaceToHSV();
  else if (space == "Lab") ctf.SetColorSpaceToLab();
  else if (space == "CIELAB" || space == "Lab/CIEDE2000") ctf.SetColorSpaceToLabCIEDE2000();
  else if (space == "Diverging") ctf.SetColorSpaceToDiverging();
  else if (space == "Step") ctf.SetColorSpaceToStep();
  else FAIL() << "unexpected ColorSpace " << space;
  ctf.SetHSVWrap(p.value("HSVWrap", 0));
  // ParaView's lookup tables keep two nodes at one x (a step, as in "Cool to Warm
  // (Extended)" at 0.5); a bare vtkColorTransferFunction would let the second replace the
  // first.
  ctf.AllowDuplicateScalarsOn();
  const auto& pts = p["RGBPoints"];
  for (std::size_t i = 0; i + 3 < pts.size(); i += 4)
    ctf.AddRGBPoint(pts[i].get<double>(), pts[i + 1].get<double>(), pts[i + 2].get<double>(),
                    pts[i + 3].get<double>());
}

// The Msh hue of a colour (VTK's vtkColorTransferFunctionLabToMsh: atan2(b, a)).
double mshHue(const glm::dvec3& rgb) {
  const glm::dvec3 lab = color::rgbToLab(rgb);
  return std::atan2(lab.z, lab.y);
}

// Whether the linked VTK turns the Diverging hue linearly (older VTK), probed on two
// saturated colours whose hues lie either side of ±π: the short way stays blue-green,
// the linear way passes through red.
bool vtkDivergingHueIsLinear() {
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToDiverging();
  ctf->AddRGBPoint(0, 0.0, 0.5, 0.45);
  ctf->AddRGBPoint(1, 0.0, 0.5, 0.40);
  const glm::dvec3 ours = TransferFunction::interpolateColor(TransferFunction::ColorSpace::Diverging,
                                                             {0.0, 0.5, 0.45}, {0.0, 0.5, 0.40}, 0.5);
  double vtk[3];
  ctf->GetColor(0.5, vtk);
  return std::abs(vtk[0] - ours.r) > 0.1;
}

struct Worst {
  double difference = 0;  // the largest over the channels, in 1/255
  double x = 0;
  int skipped = 0;        // Diverging samples left out (see the file's comment)
};

// ptvr against VTK at `samples` x values across the preset's range (cell centres, so
// that no sample sits on a node, where VTK's Lab/CIEDE2000 jumps between a node's exact
// and its snapped colour) and two beyond each end. VTK's GetTable samples them in one
// call: it finds each CIEDE2000 path once per piece, GetColor once per sample.
Worst worstDifference(const nlohmann::json& p, int samples, bool skipWrappingHue, nlohmann::json& out) {
  vtkNew<vtkColorTransferFunction> ctf;
  configure(*ctf, p);
  const TransferFunction tf = parseParaViewPreset(p.dump(), p["Name"].get<std::string>());
  const auto& pts = p["RGBPoints"];
  const double lo = pts.front().get<double>();
  const double hi = pts[pts.size() - 4].get<double>();
  const int n = samples + 4;
  auto xAt = [&](int i) { return lo + (hi - lo) * (i - 2 + 0.5) / samples; };
  std::vector<double> table(3 * std::size_t(n));
  ctf->GetTable(xAt(0), xAt(n - 1), n, table.data());
  const bool diverging = p.value("ColorSpace", "RGB") == "Diverging";
  Worst w;
  for (int i = 0; i < n; ++i) {
    const double x = xAt(i);
    const glm::dvec4 ours = tf.evaluate(x);
    out.push_back({x, ours.r, ours.g, ours.b});
    if (diverging && skipWrappingHue) {
      std::size_t k = 4;  // the piece holding x: nodes k-4 and k
      while (k + 4 < pts.size() && pts[k].get<double>() < x) k += 4;
      const auto rgb = [&](std::size_t j) {
        return glm::dvec3(pts[j + 1].get<double>(), pts[j + 2].get<double>(), pts[j + 3].get<double>());
      };
      if (x > lo && x < hi && std::abs(mshHue(rgb(k - 4)) - mshHue(rgb(k))) > std::numbers::pi) {
        ++w.skipped;
        continue;
      }
    }
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(ours[c] - table[3 * std::size_t(i) + std::size_t(c)]) * 255.0;
      if (d > w.difference) {
        w.difference = d;
        w.x = x;
      }
    }
  }
  return w;
}

// Every colour space, every preset of it in the test file: within 1/255 of VTK (the
// resampling's 1e-3 plus VTK's own 8-bit rounding of the CIEDE2000 path).
TEST(VtkColorLookupTest, EveryColorSpaceMatchesVtk) {
  const nlohmann::json all = presets();
  ASSERT_TRUE(all.is_array()) << presetsFile();
  std::set<std::string> spaces;
  bool wrapped = false;
  const bool linearHue = vtkDivergingHueIsLinear();
  nlohmann::json samplesOut = nlohmann::json::object();
  std::cout << "VTK " << vtkVersion::GetVTKVersion()
            << (linearHue ? ": Diverging hue linear (older VTK); pieces across ±π left out\n" : "\n");
  for (const auto& p : all) {
    const std::string name = p["Name"];
    SCOPED_TRACE(name + " (" + p.value("ColorSpace", "RGB") + ")");
    spaces.insert(p.value("ColorSpace", "RGB"));
    wrapped = wrapped || p.value("HSVWrap", 0) == 1;
    const Worst w = worstDifference(p, 2000, linearHue, samplesOut[name]);
    EXPECT_LE(w.difference, 1.0) << "worst at x = " << w.x;
    EXPECT_LT(w.skipped, 2000 / 50) << "too many samples left out";
    std::cout << name << " (" << p.value("ColorSpace", "RGB") << (p.value("HSVWrap", 0) ? ", HSVWrap" : "")
              << "): max " << w.difference << "/255"
              << (w.skipped ? " (" + std::to_string(w.skipped) + " samples left out)" : std::string()) << "\n";
  }
  EXPECT_EQ(spaces, (std::set<std::string>{"RGB", "HSV", "Lab", "CIELAB", "Diverging", "Step"}));
  if (const char* path = std::getenv("PTVR_TF_SAMPLES_OUT")) std::ofstream(path) << samplesOut.dump();
  EXPECT_TRUE(wrapped) << "no HSVWrap preset in " << presetsFile();
}

}  // namespace
}  // namespace ptvr
