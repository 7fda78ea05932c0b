#pragma once
/// \file
/// Offline robustness monitoring (method.md section 2): the whole robustness signal of a
/// formula over a sampled trace. Complexity per operator in docs/specification.md: linear in
/// the trace length for every operator.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/parser.hpp"
#include "cbfstl/stl/trace.hpp"

namespace cbfstl::stl {

/// Two sample times closer than this [s] count as equal when deciding whether a sample lies
/// in a window [t + a, t + b]: sample times read from text (0.1 * k) are rarely exact.
inline constexpr double kTimeTolerance = 1e-9;

/// The tolerance [s] of the windows anchored at sample time t: kTimeTolerance, plus
/// |t| * 2^-50 (about four units in the last place of t) so that it stays wider than the
/// rounding of the times themselves where a double cannot resolve 1e-9 s (|t| > ~1e6 s,
/// e.g. epoch timestamps, whose ulp is 2.4e-7 s). Membership is decided on differences:
/// t_j is in the future window [a, b] of t_i iff a - e <= t_j - t_i <= b + e.
[[nodiscard]] constexpr double window_tolerance(double t) noexcept {
  return kTimeTolerance + (t < 0 ? -t : t) * 0x1p-50;
}

/// Robustness within this of zero [the predicates' unit: m, m/s, ...] is rounding, not a
/// margin: a speed the controller holds exactly on its cap of 1 m/s reads 1 + 2e-15 in a
/// trace. The one verdict rule: `cbfstl monitor`'s, and `cbfstl run`'s for the specification,
/// each conjunct and task, and the speed cap (io::speed_cap_held).
inline constexpr double kVerdictTolerance = 1e-9;

/// The verdict of a robustness value: satisfied iff rho >= -kVerdictTolerance. So a margin
/// of exactly 0 (a non-strict bound met with equality) is satisfied, and so is one that
/// misses it by rounding; NaN never is.
[[nodiscard]] constexpr bool satisfied(double rho) noexcept { return rho >= -kVerdictTolerance; }

/// |rho| <= kVerdictTolerance: satisfied only thanks to the tolerance, or by a margin too
/// small to tell from rounding (worth saying next to the verdict).
[[nodiscard]] constexpr bool on_boundary(double rho) noexcept {
  return rho >= -kVerdictTolerance && rho <= kVerdictTolerance;
}

/// Resolves every signal of f to a column index of `columns`. Throws cbfstl::Error for an
/// unknown signal, naming it and the nearest column (positioned in `spec` when given).
[[nodiscard]] Formula bind(const Formula& f, const std::vector<std::string>& columns,
                           const Specification* spec = nullptr);

/// rho(f, t_i) for every sample i of the trace. Binds f to the trace's columns (throws
/// cbfstl::Error for unknown signals).
[[nodiscard]] std::vector<double> robustness_signal(const Formula& f, const Trace& trace);

/// The offline monitor with its workspace kept between calls: for evaluating one formula on
/// many traces (or one trace repeatedly) without allocating once the buffers have grown to
/// the trace length. robustness_signal() is this, used once.
class OfflineMonitor {
 public:
  /// Binds f to `columns`, the column order of the traces to be evaluated; throws
  /// cbfstl::Error for an unknown signal (positioned in `spec` when given).
  OfflineMonitor(const Formula& f, const std::vector<std::string>& columns,
                 const Specification* spec = nullptr);
  ~OfflineMonitor();
  OfflineMonitor(OfflineMonitor&&) noexcept;
  OfflineMonitor& operator=(OfflineMonitor&&) noexcept;
  OfflineMonitor(const OfflineMonitor&) = delete;
  OfflineMonitor& operator=(const OfflineMonitor&) = delete;

  /// rho(f, t_i) for every sample of `trace`, whose columns must be in the constructor's
  /// order. The span refers to the workspace and is valid until the next call.
  std::span<const double> evaluate(const Trace& trace);

  /// The same, copied into a vector of the caller's.
  [[nodiscard]] std::vector<double> evaluate_and_take(const Trace& trace);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

/// rho(f, t_0); throws cbfstl::Error if the trace is empty.
[[nodiscard]] double robustness(const Formula& f, const Trace& trace);

}  // namespace cbfstl::stl
