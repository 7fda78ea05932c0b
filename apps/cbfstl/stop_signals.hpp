#pragma once
// SIGINT and SIGTERM as a request to stop, for the commands that must not be cut short in
// the middle of writing (`run`, `batch`): while a StopSignals exists the first signal is only
// recorded; a second one takes the default action (ends the process at once), so that a user
// who insists is obeyed.

namespace cbfstl::app {

class StopSignals {
 public:
  /// Installs the handlers (and forgets any signal recorded before).
  StopSignals();
  /// Restores the handlers that were there before.
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal received since construction, 0 if none. Safe from any thread.
  [[nodiscard]] static int received() noexcept;

 private:
  void (*int_)(int);
  void (*term_)(int);
};

/// Holds SIGINT and SIGTERM back from the calling thread while it lives (pending ones are
/// delivered when it ends): for a step that only SIGKILL may interrupt, such as moving a
/// finished run into place. Other threads must not be running then, or must block them too.
class HoldStopSignals {
 public:
  HoldStopSignals();
  ~HoldStopSignals();
  HoldStopSignals(const HoldStopSignals&) = delete;
  HoldStopSignals& operator=(const HoldStopSignals&) = delete;
};

/// `SIGINT`, `SIGTERM` or `signal N`.
[[nodiscard]] const char* signal_name(int signal) noexcept;

}  // namespace cbfstl::app
