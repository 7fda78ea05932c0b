#pragma once
/// \file
/// Online robustness monitoring: samples arrive one at a time; each answer rho(phi, t_i) is
/// given as soon as it is final and equals the offline monitor's value bit for bit.
/// - Past operators (H, O, S) are exact with no delay.
/// - A bounded future operator answers for t_i once a sample later than t_i + b has
///   arrived; the whole formula answers for t_i no later than the first sample after
///   t_i + horizon() (future_horizon()).
/// - Unbounded future operators (and the remaining bounded windows at the end of the
///   trace) are answered by finish(), which applies the offline end-of-trace cut.
/// Memory: ring buffers sized by the formula's windows in samples; they grow (amortised
/// doubling) only until the largest window has been seen, so the steady state allocates
/// nothing. With an unbounded future operator the buffers hold the whole trace.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/parser.hpp"

namespace cbfstl::stl {

/// One final answer.
struct OnlineAnswer {
  std::size_t index = 0;    ///< sample index i
  double time = 0.0;        ///< t_i [s]
  double robustness = 0.0;  ///< rho(phi, t_i)
  /// How long the answer waited [s]: the time of the sample whose arrival made it final
  /// (the last sample for answers from finish()) minus t_i.
  double delay = 0.0;
};

enum class PushStatus {
  kOk,
  kTimeNotIncreasing,  ///< time not finite or not greater than the previous sample's
  kWrongSampleSize,    ///< sample.size() != number of columns
  kFinished,           ///< finish() was called
};

struct PushResult {
  PushStatus status = PushStatus::kOk;
  /// The answers that became final with this sample, oldest first; valid until the next
  /// call. A gap in the sample times can finalise several at once.
  std::span<const OnlineAnswer> answers;
};

class OnlineMonitor {
 public:
  /// Binds `formula` to `columns` (the order of the values in each pushed sample); throws
  /// cbfstl::Error for an unknown signal (positioned in `spec` when given).
  OnlineMonitor(const Formula& formula, const std::vector<std::string>& columns,
                const Specification* spec = nullptr);
  ~OnlineMonitor();
  OnlineMonitor(OnlineMonitor&&) noexcept;
  OnlineMonitor& operator=(OnlineMonitor&&) noexcept;
  OnlineMonitor(const OnlineMonitor&) = delete;
  OnlineMonitor& operator=(const OnlineMonitor&) = delete;

  /// Adds sample (time [s], values in column order). Never throws; a rejected sample
  /// changes nothing.
  PushResult push(double time, std::span<const double> sample) noexcept;

  /// Ends the trace: every sample not yet answered is answered with the offline
  /// end-of-trace semantics. Later pushes are rejected.
  std::span<const OnlineAnswer> finish() noexcept;

  /// Upper bound on the answer delay [s] (+inf with unbounded future operators).
  [[nodiscard]] double horizon() const noexcept;
  [[nodiscard]] std::size_t samples_seen() const noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace cbfstl::stl
