#pragma once
// Output files are written atomically: to "<path>.tmp-<pid>..." first, then renamed over
// <path> (rename(2) is atomic on one file system), so an interrupted run never leaves a
// partial <path>. What rename alone does not cover is the temporary itself: SIGINT or
// SIGTERM while it is being written would leave it behind. A TempFileGuard registers the
// temporary's name for its lifetime; a handler for SIGINT, SIGTERM and SIGHUP (installed
// on first use) unlinks every registered name, restores the previous disposition and
// re-raises the signal, so the process still dies of it (exit status 128 + n).
//
// Header-only so that any writer can use it (writeVtu, writeImage) without a
// link dependency. At most kSlots temporaries at once; more are simply not guarded.
#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <string>

#include <unistd.h>

namespace ptvr {

class TempFileGuard {
public:
  explicit TempFileGuard(const std::string& path) {
    if (path.size() >= kPathMax) return;
    installHandlers();
    for (std::size_t i = 0; i < kSlots; ++i) {
      bool expected = false;
      if (state().busy[i].compare_exchange_strong(expected, true)) {
        std::memcpy(state().paths[i].data(), path.c_str(), path.size() + 1);
        state().live[i].store(true);
        slot_ = int(i);
        return;
      }
    }
  }
  ~TempFileGuard() {
    if (slot_ < 0) return;
    state().live[std::size_t(slot_)].store(false);
    state().busy[std::size_t(slot_)].store(false);
  }
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

  static constexpr std::size_t kSlots = 16;
  static constexpr std::size_t kPathMax = 4096;

private:
  struct State {
    std::array<std::atomic<bool>, kSlots> busy{};
    std::array<std::atomic<bool>, kSlots> live{};
    std::array<std::array<char, kPathMax>, kSlots> paths{};
    std::array<struct sigaction, 3> previous{};
    std::atomic<bool> installed{false};
  };
  static State& state() {
    static State s;
    return s;
  }
  static constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};

  // Only async-signal-safe calls: unlink, sigaction, raise.
  static void onSignal(int sig) {
    State& s = state();
    for (std::size_t i = 0; i < kSlots; ++i)
      if (s.live[i].load()) ::unlink(s.paths[i].data());
    for (std::size_t k = 0; k < kSignals.size(); ++k)
      if (kSignals[k] == sig) ::sigaction(sig, &s.previous[k], nullptr);
    ::raise(sig);
  }

  static void installHandlers() {
    State& s = state();
    bool expected = false;
    if (!s.installed.compare_exchange_strong(expected, true)) return;
    for (std::size_t k = 0; k < kSignals.size(); ++k) {
      struct sigaction now {};
      ::sigaction(kSignals[k], nullptr, &s.previous[k]);
      // A signal the process ignores (nohup) stays ignored; one with its own handler
      // keeps it (we do not chain).
      if (s.previous[k].sa_handler != SIG_DFL) continue;
      now.sa_handler = &TempFileGuard::onSignal;
      sigemptyset(&now.sa_mask);
      now.sa_flags = 0;
      ::sigaction(kSignals[k], &now, nullptr);
    }
  }

  int slot_ = -1;
};

}  // namespace ptvr
