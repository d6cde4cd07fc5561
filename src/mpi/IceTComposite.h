#pragma once
// Sort-last compositing by IceT (issue #19): every rank's premultiplied float RGBA image,
// blended in the order of the ranks front to back (IceT's ordered compositing, blend
// mode, float colour: ParaView composites 8-bit colour), the result on rank 0. The
// strategy is IceT's single-image strategy, chosen by name.
#include <string>
#include <vector>

#include "core/Image.h"
#include "mpi/MpiSession.h"

namespace ptvr::mpi {

// The names --composite takes, and IceT's strategy for each ("auto": IceT chooses).
const std::vector<std::string>& compositeStrategies();

struct CompositeStats {
  double seconds = 0;      // the composite call on this rank (wall clock)
  double icetSeconds = 0;  // IceT's own ICET_COMPOSITE_TIME
  double bytesSent = 0;    // by this rank (ICET_BYTES_SENT)
  std::string strategy;    // what IceT ran
};

class IceTCompositor {
public:
  // Throws Error naming --composite for an unknown strategy. A collective: every rank makes one.
  explicit IceTCompositor(const std::string& strategy);
  ~IceTCompositor();
  IceTCompositor(const IceTCompositor&) = delete;
  IceTCompositor& operator=(const IceTCompositor&) = delete;

  // `mine` is this rank's image; `frontToBack` every rank once. Rank 0 gets the image,
  // the others an empty one. A collective. IceT crashes when it cannot allocate its
  // buffers, so every rank first checks that they fit (kIceTImages images more), and all
  // throw the out-of-memory error of a rank whose do not.
  ImageRGBA composite(const MpiSession& mpi, const ImageRGBA& mine, const std::vector<int>& frontToBack,
                      CompositeStats& stats);
  static constexpr int kIceTImages = 8;

private:
  struct State;
  State* state_;
};

}  // namespace ptvr::mpi
