#pragma once
// Plays a Series: for each step, the new scalars go into the player's one TetMesh
// (PointArray::values replaced, PointArray::revision bumped: the HAPT renderer then
// uploads only the scalars, into the buffer the last draw did not read), the scene is
// rendered with any Renderer, and the frame goes to a sink (PlayCommand writes it as an
// image), on a writer thread of its own unless told otherwise.
//
// Steps are decoded ahead by a Prefetcher (PlayerConfig::prefetch). When a step's
// topology differs from the mesh on screen, the player builds a new TetMesh (a new object,
// so every renderer sees a new mesh and re-uploads everything) and says so in the frame's
// record. The camera and transfer function stay those of the scene given (one view for
// the whole series, so a renderer may keep its order when the visible cells do not
// change).
//
// Per frame: I/O wait (the render loop waiting for the reader), decode (the reader's
// time for the step, hidden when prefetching), upload, sort, draw and the renderer's other
// phases (from FrameStats), and write.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/Image.h"
#include "io/Series.h"
#include "play/StepMesh.h"
#include "render/Renderer.h"
#include "render/Scene.h"

namespace ptvr {

enum class OnError { Skip, Stop };

struct PlayerConfig {
  std::size_t prefetch = 2;      // steps decoded ahead; 0 = read synchronously
  OnError onError = OnError::Skip;
  bool writerThread = true;      // the sink runs on a thread of its own
  std::size_t writeQueue = 2;    // frames waiting for the writer, at most
  // Called once, after the reader has started and before the first frame is rendered,
  // with the scene to edit (e.g. to wait for a background range scan and set the TF).
  std::function<void(Scene&)> beforeFirstFrame;
  // Processes that play the same steps together (MPI ranks, mpi/RankRenderer.h) must
  // render and skip the same steps: when set, it is called for every step, after the step
  // is read, with this process's reason not to play it ("" when it loaded, or that a frame
  // could not be written) and returns the reason they agree on ("" : play it). The step
  // is then skipped (or the playback stopped) on every process alike.
  std::function<std::string(const std::string& error)> agreeOnStep;
};

struct FrameTimes {
  double ioWait = 0, decode = 0, upload = 0, sort = 0, draw = 0, other = 0, write = 0;
  double render = 0;  // upload + sort + draw + other, as the renderer timed them
  FrameTimes& operator+=(const FrameTimes& o);
};

struct FrameRecord {
  std::size_t step = 0;
  double time = 0;
  bool rendered = false, written = false;
  bool topologyChange = false;  // everything was uploaded again for this frame
  std::string error;            // why the step was skipped (or the frame not written)
  std::string note;             // what the player did (the topology change, ...)
  FrameTimes t;
  double scalarBytes = 0;       // what the renderer says it uploaded, when it says
  double doneAt = 0;            // seconds from the start of play() to the end of its render
};

struct PlayReport {
  std::vector<FrameRecord> frames;
  double wallSeconds = 0;       // from the start of play() to the last frame handed on
  std::size_t prefetchDepth = 0;
  std::size_t peakPrefetchBytes = 0, peakPrefetchSteps = 0;
  std::size_t topologyChanges = 0;
  bool stopped = false;         // OnError::Stop ended the playback early
  std::size_t rendered() const;
  std::size_t written() const;
  std::size_t failed() const;
  FrameTimes totals() const;    // over the frames rendered
  // Frames per second once running: rendered frames after the first, over the time from
  // the first frame's end to the last's (0 with fewer than two frames).
  double steadyRate() const;
};

// Receives each rendered frame (on the writer thread when there is one); may throw
// Error, which marks that frame not written.
using FrameSink = std::function<void(const FrameRecord&, const ImageRGBA&)>;
// Told about each frame once it is done (rendered and written, or failed), on the
// caller's thread, in order.
using FrameObserver = std::function<void(const FrameRecord&)>;

class Player {
public:
  // `scene` gives the camera, transfer function, iso-surfaces, light and size; its mesh
  // and array are replaced by the player's. `series` and `renderer` must outlive it.
  Player(const Series& series, Renderer& renderer, const Scene& scene, PlayerConfig config = {});

  PlayReport play(const std::vector<std::size_t>& steps, const FrameSink& sink,
                  const FrameObserver& observer = {});

  // The rate of rendering one static step: the mesh on screen (the base step before
  // play()) rendered `frames` times with its scalars re-uploaded each time (revision
  // bumped, same values); the median wall-clock seconds of render(), after one warm-up
  // frame. No I/O, no write.
  double staticFrameSeconds(int frames);

  const TetMesh& mesh() const { return mesh_.mesh(); }
  const Scene& scene() const { return scene_; }

private:
  void install(StepData& data, FrameRecord& record);

  const Series& series_;
  Renderer& renderer_;
  Scene scene_;
  PlayerConfig config_;
  StepMesh mesh_;
};

}  // namespace ptvr
