#pragma once
// One helper names and times every phase of a frame: the work runs inside a GL debug
// group of the phase's name (gl/GpuPass.h; apitrace and RenderDoc show the frame by
// phase) and its wall time is added to FrameStats under that name, which `--stats` and
// `ptvr bench` read. Phases that end with GPU work to wait for pass PhaseEnd::Finish: the
// time then ends after glFinish, because GL timer queries under-report on llvmpipe.
//   const VisibleCells visible = timePhase(stats, "cull", [&] { return set.update(in, stats); });
// If the work throws, nothing is added.
#include <string>
#include <type_traits>
#include <utility>

#include "gl/GpuPass.h"
#include "render/FrameStats.h"

namespace ptvr {

enum class PhaseEnd { Submitted, Finish };

template <class Work>
decltype(auto) timePhase(FrameStats& stats, const std::string& name, Work&& work,
                         PhaseEnd end = PhaseEnd::Submitted) {
  double seconds = 0;
  if constexpr (std::is_void_v<std::invoke_result_t<Work>>) {
    {
      GpuPass pass(name, &seconds, end == PhaseEnd::Finish);
      std::forward<Work>(work)();
    }
    stats.addPhase(name, seconds);
  } else {
    std::invoke_result_t<Work> result = [&]() -> std::invoke_result_t<Work> {
      GpuPass pass(name, &seconds, end == PhaseEnd::Finish);
      return std::forward<Work>(work)();
    }();
    stats.addPhase(name, seconds);
    return result;
  }
}

}  // namespace ptvr
