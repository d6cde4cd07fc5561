#include "mpi/IceTComposite.h"

#include <mpi.h>

#include <IceT.h>
#include <IceTMPI.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "core/Clock.h"
#include "core/Error.h"
#include "core/OutOfMemory.h"
#include "mpi/Together.h"

namespace ptvr::mpi {

namespace {

const std::vector<std::pair<std::string, IceTEnum>>& strategyTable() {
  static const std::vector<std::pair<std::string, IceTEnum>> table = {
      {"auto", ICET_SINGLE_IMAGE_STRATEGY_AUTOMATIC},
      {"bswap", ICET_SINGLE_IMAGE_STRATEGY_BSWAP},
      {"radixk", ICET_SINGLE_IMAGE_STRATEGY_RADIXK},
      {"radixkr", ICET_SINGLE_IMAGE_STRATEGY_RADIXKR},
      {"tree", ICET_SINGLE_IMAGE_STRATEGY_TREE},
      {"bswap-folding", ICET_SINGLE_IMAGE_STRATEGY_BSWAP_FOLDING}};
  return table;
}

}  // namespace

const std::vector<std::string>& compositeStrategies() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, value] : strategyTable()) n.push_back(name);
    return n;
  }();
  return names;
}

struct IceTCompositor::State {
  IceTCommunicator comm = nullptr;
  IceTContext context = nullptr;
  std::size_t probedFor = 0;  // the image size whose buffer headroom was checked
};

IceTCompositor::IceTCompositor(const std::string& strategy) : state_(new State) {
  const auto& table = strategyTable();
  const auto it = std::find_if(table.begin(), table.end(), [&](const auto& e) { return e.first == strategy; });
  if (it == table.end()) {
    delete state_;
    std::string names;
    for (const auto& [name, value] : table) names += (names.empty() ? "" : ", ") + name;
    throw Error("--composite: '" + strategy + "' is not one of " + names);
  }
  state_->comm = icetCreateMPICommunicator(MPI_COMM_WORLD);
  state_->context = icetCreateContext(state_->comm);
  icetDiagnostics(ICET_DIAG_ERRORS | ICET_DIAG_ALL_NODES);
  // One tile, the whole image, shown on rank 0; every rank's image covers it (no bounds:
  // IceT takes each image as it is, with the viewport given to icetCompositeImage).
  icetStrategy(ICET_STRATEGY_REDUCE);
  icetSingleImageStrategy(it->second);
  icetCompositeMode(ICET_COMPOSITE_MODE_BLEND);
  icetEnable(ICET_ORDERED_COMPOSITE);
  icetSetColorFormat(ICET_IMAGE_COLOR_RGBA_FLOAT);
  icetSetDepthFormat(ICET_IMAGE_DEPTH_NONE);
  icetDisable(ICET_FLOATING_VIEWPORT);
  icetDisable(ICET_INTERLACE_IMAGES);
}

IceTCompositor::~IceTCompositor() {
  icetDestroyContext(state_->context);
  icetDestroyMPICommunicator(state_->comm);
  delete state_;
}

ImageRGBA IceTCompositor::composite(const MpiSession& mpi, const ImageRGBA& mine, const std::vector<int>& frontToBack,
                                    CompositeStats& stats) {
  const auto t0 = Clock::now();
  // The headroom IceT's buffers need: its state images (the input, sparse copies for the
  // exchange, the result), taken and given back untouched, so only a limit can refuse it.
  // Once per image size: IceT keeps its buffers between frames.
  if (mine.pixels.size() != state_->probedFor) together(mpi, [&] {
    const std::size_t bytes = std::size_t(kIceTImages) * mine.pixels.size() * sizeof(mine.pixels[0]);
    void* volatile probe = std::malloc(bytes);  // volatile: the compiler may not drop the pair
    const bool fits = probe != nullptr;
    std::free(probe);
    if (!fits)
      throw Error(outOfMemoryMessage("reserving IceT's " + std::to_string(bytes >> 20) + " MiB of compositing buffers"));
    state_->probedFor = mine.pixels.size();
  });
  icetSetContext(state_->context);
  icetResetTiles();
  icetAddTile(0, 0, mine.width, mine.height, 0);
  icetPhysicalRenderSize(mine.width, mine.height);
  std::vector<IceTInt> order(frontToBack.begin(), frontToBack.end());
  icetCompositeOrder(order.data());
  const IceTInt viewport[4] = {0, 0, mine.width, mine.height};
  const IceTDouble identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const IceTFloat background[4] = {0, 0, 0, 0};
  const IceTImage result = icetCompositeImage(mine.pixels.data(), nullptr, viewport, identity, identity, background);
  ImageRGBA out;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    if (icetImageIsNull(result)) throw Error("IceT: no composited image on rank 0");
    out = ImageRGBA(mine.width, mine.height);
    icetImageCopyColorf(result, out.pixels.data(), ICET_IMAGE_COLOR_RGBA_FLOAT);
  }
  IceTDouble seconds = 0;
  icetGetDoublev(ICET_COMPOSITE_TIME, &seconds);
  stats.icetSeconds = seconds;
  IceTInt bytes = 0;
  icetGetIntegerv(ICET_BYTES_SENT, &bytes);
  stats.bytesSent = double(bytes);
  stats.strategy = icetGetSingleImageStrategyName();
  stats.seconds = secondsSince(t0);
  return out;
}

}  // namespace ptvr::mpi
