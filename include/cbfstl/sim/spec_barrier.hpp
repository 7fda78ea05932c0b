#pragma once
/// \file
/// The adapter between a compiled specification (stl::SpecificationBarrier, plain types)
/// and the controller's STL row (cbf::BarrierProvider). The specification clock is
/// t - t0 with t0 set by start() (the user's detection in a scenario). It lives above cbf
/// and control, which know nothing of the specification language, so that the control core
/// links without the STL parser and compiler.

#include <limits>

#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/stl/barrier.hpp"

namespace cbfstl::sim {

class SpecBarrier final : public cbf::BarrierProvider {
 public:
  /// `barrier` is not owned and must outlive the adapter. The clock starts at t0 = 0.
  explicit SpecBarrier(stl::SpecificationBarrier& barrier) noexcept : barrier_(&barrier) {}

  /// Starts the specification clock at controller time t0 [s] and resets the task states.
  void start(double t0) noexcept;
  /// No task is active until the next start().
  void stop() noexcept;
  [[nodiscard]] bool started() const noexcept { return started_; }
  /// t0 [s] of the running clock (NaN when stopped).
  [[nodiscard]] double clock_origin() const noexcept { return started_ ? t0_ : kNaN; }

  /// Runs the task switches (stl::SpecificationBarrier::update) once per new time, then
  /// writes B, dB/dx and dB/dt = partial dB/dt + dB/dp_user v_user. Returns false before
  /// start(), when no task is active, or when the specification refers to the user and none
  /// is perceived. Never throws, never allocates.
  bool evaluate(const cbf::TermInput& input, cbf::BarrierSample& out) noexcept override;
  /// The hard tasks' barriers b_i (stl::SpecificationBarrier::evaluate_task), the first
  /// out.size() of them, written also when the user is not perceived (they do not read it).
  int hard_rows(const cbf::TermInput& input, std::span<cbf::BarrierSample> out,
                std::span<int> tasks) noexcept override;

  /// The plain input at a controller time and state (user left at zero when absent).
  [[nodiscard]] stl::BarrierInput to_input(double t, const model::State& x,
                                           const cbf::User* user) const noexcept;

  [[nodiscard]] stl::SpecificationBarrier& barrier() noexcept { return *barrier_; }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  stl::SpecificationBarrier* barrier_;
  bool started_ = true;
  double t0_ = 0.0;
  double last_update_ = kNaN;
  // The time hard_rows() last handed hard tasks over and how many: evaluate() at that time
  // leaves them out of B.
  double hard_time_ = kNaN;
  int hard_taken_ = 0;

  // The task switches, once per new time.
  void update_once(const stl::BarrierInput& in, double t) noexcept;
};

}  // namespace cbfstl::sim
