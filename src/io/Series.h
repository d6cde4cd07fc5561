#pragma once
// A time series of one scalar field on a tetrahedral mesh, opened from
//   - a ParaView collection (.pvd): <VTKFile type="Collection"><Collection>
//     <DataSet timestep="t" file="step.vtu"/>... (files relative to the .pvd's folder);
//   - a numbered file series: a printf pattern with one integer conversion
//     ("run_%04d.vtu", "%d", "%5d") or a file whose name holds digits ("run_0000.vtu":
//     the last run of digits before the extension numbers the siblings). Indices run
//     from the smallest to the largest found, by their greatest common step; a hole in
//     that sequence is a missing step (loadStep reports it);
//   - one file with one point array per step: SeriesOptions::array is a glob over array
//     names ("temp_*"; the dialect of core/Glob.h), the matches sorted naturally
//     (temp_2 < temp_10);
//   - any other mesh file: a series of one step.
//
// Same topology is the common case: loadStep(k) then returns only the scalars. For .vtu
// steps whose Points and Cells blocks are stored byte for byte as in the base's file (the
// same writer wrote the same mesh), only the scalar block is decoded (zlib or raw,
// appended, little-endian: io/VtuAppendedData.h); anything else goes through readMesh. A step's
// topology equals the base's when the vertex and cell counts, the origin, and every
// position and cell are identical (TopologyKey says so cheaply: counts and 64-bit
// hashes; equality is confirmed against the base bytes). The base is the first step
// that loads when the series is opened (step 0 unless that one is missing or corrupt).
//
// Thread safety: loadStep may be called from any thread, also concurrently; readMesh is
// not thread-safe, so every read goes through one process-wide mutex.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/Glob.h"  // globMatch: the --array glob
#include "core/TetMesh.h"
#include "io/FilePattern.h"  // NumberPattern, parseNumberPattern, naturalLess
#include "io/MeshReader.h"
#include "io/PvdScanner.h"  // parsePvd
#include "io/SeriesStep.h"

namespace ptvr {

struct SeriesOptions {
  ReadOptions read;   // format, qFile (arrays, firstArrayOnly and timeStep are set per step)
  std::string array;  // the point array to map ("" = the first); a glob selects one
                      // array per step from a single file
};

// What identifies a topology cheaply: counts and hashes of the positions (with the
// origin) and the cells.
struct TopologyKey {
  std::size_t vertices = 0, cells = 0;
  std::uint64_t positionHash = 0, cellHash = 0;
  bool operator==(const TopologyKey&) const = default;
};
TopologyKey topologyKey(const TetMesh& mesh);
// Exact: counts, origin, positions and cells byte for byte.
bool sameTopology(const TetMesh& a, const TetMesh& b);

// One decoded step.
struct StepData {
  std::size_t step = 0;
  double time = 0;
  PointArray scalars;              // the mapped array of this step
  std::shared_ptr<TetMesh> mesh;   // only when the topology differs from the base: the
                                   // whole mesh, its only array = `scalars`
  TopologyKey topology;
  double decodeSeconds = 0;        // reading and decoding the file (or the array)
  // The step's .vtu holds the base file's topology byte for byte (its Points and Cells
  // blocks as stored): only its scalar block was decoded, not its mesh.
  bool scalarsOnly = false;
  std::size_t bytes() const;       // memory held
};

class Series {
public:
  enum class Kind { Collection, Numbered, ArrayGlob, Single };

  // Throws Error naming the file (and the .pvd line) at fault.
  static Series open(const std::string& spec, const SeriesOptions& options = {});

  Kind kind() const { return kind_; }
  std::string kindName() const;
  const std::string& spec() const { return spec_; }
  std::size_t size() const { return steps_.size(); }
  const SeriesStep& step(std::size_t k) const { return steps_.at(k); }
  std::vector<double> times() const;

  // The base mesh: its topology, and its one array (the mapped one) at step baseStep().
  const TetMesh& base() const { return *base_; }
  std::size_t baseStep() const { return baseStep_; }
  const TopologyKey& baseTopology() const { return baseKey_; }

  // Decodes step k. Throws Error naming the step and its file when the file is missing,
  // unreadable, lacks the array, or its array has the wrong size for its mesh.
  StepData loadStep(std::size_t k) const;

  // What open() noticed (holes in a numbered series, steps that failed at open, ...).
  const std::vector<std::string>& notes() const { return notes_; }

private:
  Series() = default;
  TetMesh readStepMesh(std::size_t k) const;
  void loadBase();

  Kind kind_ = Kind::Single;
  std::string spec_;
  SeriesOptions options_;
  std::vector<SeriesStep> steps_;
  std::shared_ptr<const TetMesh> base_;
  std::size_t baseStep_ = 0;
  TopologyKey baseKey_;
  // ArrayGlob: the one file, read once with every array (the steps are copies).
  std::shared_ptr<const TetMesh> whole_;
  // .vtu steps: the base file's Points and Cells blocks as stored (empty: no fast path).
  std::string baseTopologyBytes_;
  bool tryScalarsOnly(std::size_t k, StepData& d) const;
  std::vector<std::string> notes_;
};

}  // namespace ptvr
