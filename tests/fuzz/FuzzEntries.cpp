#include "FuzzEntries.h"

#include <cmath>
#include <stdexcept>

#include "bench/SceneFile.h"
#include "core/Error.h"
#include "io/AvsUcdReader.h"
#include "io/InputChecks.h"
#include "io/MeshInfo.h"
#include "io/OffReader.h"
#include "io/Series.h"
#include "io/TransferFunctionFile.h"
#include "io/VtuAppendedReader.h"
#include "scene/IsoOptionText.h"

namespace ptvr::fuzz {
namespace {

// What a renderer asks of a mesh after reading: the derived data, on hostile meshes too.
void exercise(const TetMesh& mesh) {
  (void)describeMesh(mesh);  // quality, boundary, convexity, seams
  if (!mesh.arrays.empty()) (void)mesh.vertexGradients(0);
}

// The mesh readers, without and with --sanitize.
template <class Parse>
void readBoth(std::string_view data, Parse parse) {
  for (bool sanitize : {false, true}) {
    try {
      ReadOptions options;
      options.sanitize = sanitize;
      TetMesh mesh = parse(std::string(data), options);
      io::finishMesh(mesh, options, "fuzz");
      exercise(mesh);
    } catch (const Error&) {
    }
  }
}

void runOff(std::string_view data) {
  readBoth(data, [](std::string text, const ReadOptions& o) { return io::parseOffText(std::move(text), "fuzz.off", o); });
}

void runUcd(std::string_view data) {
  readBoth(data, [](std::string text, const ReadOptions& o) {
    return io::parseAvsUcdAsciiText(std::move(text), "fuzz.inp", o);
  });
}

// The .vtu fast path on hostile bytes: a file it accepts must come out a mesh that
// finishMesh() takes or refuses with an Error; whatever it declines goes to VTK, which is
// not fuzzed here (VTK's reader is not ours to harden).
void runVtu(std::string_view data) {
  for (bool sanitize : {false, true}) {
    ReadOptions options;
    options.sanitize = sanitize;
    io::VtuFastRead read = io::readVtuAppended(data, "fuzz.vtu", options);
    if (!read.mesh) {
      if (read.declined.empty()) throw std::logic_error("fuzz vtu: declined without a reason");
      continue;
    }
    try {
      io::finishMesh(*read.mesh, options, "fuzz");
      exercise(*read.mesh);
    } catch (const Error&) {
    }
  }
}

void runTf(std::string_view data) {
  TransferFunction tf = parseParaViewPreset(std::string(data), "fuzz.json");
  double sum = 0;
  for (double s : {tf.lo(), tf.hi(), 0.5 * (tf.lo() + tf.hi()), -1e30, 1e30}) sum += tf.evaluate(s).a;
  if (!std::isfinite(sum)) throw std::logic_error("fuzz tf: non-finite opacity from a valid preset");
  tf.rescale(0.0, 1.0);
  (void)tf.evaluate(0.25);
}

void runPvd(std::string_view data) { (void)parsePvd(std::string(data), "fuzz.pvd"); }

void runIso(std::string_view data) {
  const std::string text(data);
  try {
    const auto surfaces = parseIsoSurfaces("--iso", text);
    // What formatIsoSurfaces writes must read back.
    if (parseIsoSurfaces("--iso", formatIsoSurfaces(surfaces)).size() != surfaces.size())
      throw std::logic_error("fuzz iso: formatIsoSurfaces does not read back");
  } catch (const Error&) {
  }
  (void)parseLight("--light", text);
}

void runScene(std::string_view data) {
  (void)bench::parseSceneFileText(std::string(data), "fuzz.json", "/base", "/shared");
}

}  // namespace

const std::vector<Target>& targets() {
  static const std::vector<Target> kTargets = {
      {"off", "tetrahedral .off reader (io::parseOffText + finishMesh, with and without --sanitize)", runOff},
      {"ucd", "ASCII AVS UCD reader (io::parseAvsUcdAsciiText + finishMesh, both modes)", runUcd},
      {"vtu", "appended-data .vtu fast path (io::readVtuAppended + finishMesh, both modes)", runVtu},
      {"tf", "ParaView transfer-function JSON (parseParaViewPreset)", runTf},
      {"pvd", "ParaView .pvd series list (parsePvd)", runPvd},
      {"iso", "--iso and --light parsers (parseIsoSurfaces, parseLight)", runIso},
      {"scene", "bench scene file (bench::parseSceneFileText)", runScene},
  };
  return kTargets;
}

const Target& target(const std::string& name) {
  for (const auto& t : targets())
    if (name == t.name) return t;
  throw std::invalid_argument("no fuzz target '" + name + "'");
}

void runOne(const Target& t, std::string_view data) {
  try {
    t.run(data);
  } catch (const Error&) {
  }
}

}  // namespace ptvr::fuzz
