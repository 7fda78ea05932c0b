#pragma once
/// \file
/// The mission of a compiled specification: the STL barrier the controller enforces, with
/// the specification clock started at the user's detection, task switches (event-based
/// completion) updated every step, and each task's state written into the trace record.

#include <span>
#include <string>
#include <vector>

#include "cbfstl/sim/mission.hpp"
#include "cbfstl/sim/spec_barrier.hpp"
#include "cbfstl/stl/barrier.hpp"

namespace cbfstl::sim {

class SpecMission final : public Mission {
 public:
  /// Compiles the specification (throws stl::BarrierCompileError / cbfstl::Error). The first
  /// kMaxTraceTasks tasks are recorded.
  explicit SpecMission(const stl::Specification& spec, const stl::BarrierSettings& settings = {});
  SpecMission(const SpecMission&) = delete;
  SpecMission& operator=(const SpecMission&) = delete;

  cbf::BarrierProvider* barrier() override { return &provider_; }
  /// Stops the clock: no task is active until the next detection.
  void reset() override;
  /// Starts the specification clock at t [s].
  void on_detection(double t) override;
  /// Records per task: active, gamma_i(t - t_detect), rho(psi_i) at (x, user), done (switched
  /// off, satisfied or failed). Never allocates.
  void on_step(double t, const model::State& x, const cbf::User& user,
               TraceRecord& record) override;
  /// The tasks' source texts.
  [[nodiscard]] std::span<const std::string> task_names() const override { return names_; }

  [[nodiscard]] stl::SpecificationBarrier& specification_barrier() noexcept { return barrier_; }

 private:
  stl::SpecificationBarrier barrier_;
  SpecBarrier provider_;
  std::vector<std::string> names_;
};

}  // namespace cbfstl::sim
