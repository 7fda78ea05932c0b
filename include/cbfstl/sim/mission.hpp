#pragma once
/// \file
/// The task side of a run: what the robot must achieve, as an STL barrier whose clock starts
/// when the user is detected. The STL module implements it for compiled specifications; tests
/// and examples may write their own.

#include <span>
#include <string>

#include "cbfstl/cbf/barrier.hpp"
#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/sim/trace.hpp"

namespace cbfstl::sim {

class Mission {
 public:
  virtual ~Mission() = default;
  /// The barrier the controller enforces (not owned by the runner; null = none). Asked once
  /// per run, after reset().
  virtual cbf::BarrierProvider* barrier() = 0;
  /// Called at the start of every run: forget the previous run.
  virtual void reset() {}
  /// The user was detected at time t [s]: the specification clock starts. Called once per
  /// run, before the controller step of that time.
  virtual void on_detection(double t) = 0;
  /// Called after every controller step with the state the step started from and the user;
  /// fills the record's task entries (record.tasks, record.num_tasks) and may update online
  /// monitors (e.g. switch a reached F-task off). Must not allocate.
  virtual void on_step(double t, const model::State& x, const cbf::User& user,
                       TraceRecord& record) = 0;
  /// Names the record's TaskEntry::name_index refers to.
  [[nodiscard]] virtual std::span<const std::string> task_names() const { return {}; }
};

}  // namespace cbfstl::sim
