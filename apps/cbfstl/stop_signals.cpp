#include "stop_signals.hpp"

#include <pthread.h>

#include <atomic>
#include <csignal>

namespace cbfstl::app {
namespace {

/// The signal received (0: none). Written by the handler, read by other threads: a lock-free
/// atomic is safe in both (a volatile sig_atomic_t is not, across threads).
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal) {
  g_signal = signal;
  // A second signal takes the default action (ends the process).
  std::signal(signal, SIG_DFL);
}

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  int_ = std::signal(SIGINT, on_stop_signal);
  term_ = std::signal(SIGTERM, on_stop_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, int_);
  std::signal(SIGTERM, term_);
}

int StopSignals::received() noexcept { return g_signal; }

HoldStopSignals::HoldStopSignals() {
  const sigset_t set = stop_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

HoldStopSignals::~HoldStopSignals() {
  const sigset_t set = stop_set();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

const char* signal_name(int signal) noexcept {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

}  // namespace cbfstl::app
