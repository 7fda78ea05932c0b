#pragma once
/// \file
/// The fixed-step simulation loop. Every control period T:
///   1. pedestrians at t (closed form), user detection (latched; tells the mission),
///   2. the observation: time, robot state, the user once detected (before that the FOV rows
///      are off and the user counts as an ordinary pedestrian), the present pedestrians,
///   3. Controller::step, timed with steady_clock,
///   4. the record: command, barrier values, FOV rows, slacks, status, active rows, ...,
///      then the mission's task states,
///   5. the plant under zero-order hold (RobotModel::integrate, exact for Omni3) and the user
///      (Follower) advance to t + T.
/// The pedestrians come from a CrowdMotion (the crowd's closed-form replay unless one is set),
/// sampled at the start of each step and advanced after the plant, seeing the robot and the
/// user; every sample is kept in the run's CrowdRecord.
/// Time is t_k = start_time + k T (never accumulated). All randomness (the user's noise) comes
/// from one std::mt19937 seeded with `seed`, so a seed gives the same trace, step time aside.

#include <cstdint>
#include <random>
#include <vector>

#include "cbfstl/cbf/field_of_view.hpp"
#include "cbfstl/control/controller.hpp"
#include "cbfstl/sim/crowd_motion.hpp"
#include "cbfstl/sim/crowd_record.hpp"
#include "cbfstl/sim/detection.hpp"
#include "cbfstl/sim/follower.hpp"
#include "cbfstl/sim/mission.hpp"
#include "cbfstl/sim/pedestrians.hpp"
#include "cbfstl/sim/trace.hpp"

namespace cbfstl::sim {

struct RunnerSettings {
  /// Control period T [s], > 0; the command is held constant over each period.
  double period = 0.02;
  /// Simulated time [s], >= 0; the run records round(duration / T) + 1 steps (t = 0 .. duration).
  double duration = 30.0;
  double start_time = 0.0;  ///< t of the first step [s]
  /// Seed of the run's random number generator (user noise).
  std::uint32_t seed = 1;
  /// Measure the controller's step time (wall clock, not deterministic); false records NaN.
  bool record_step_time = true;
  /// Before detection the user is still seen, as an anonymous pedestrian to avoid (of the
  /// user's radius, FollowerSettings::radius).
  bool undetected_user_as_pedestrian = true;
  /// Throws cbfstl::Error naming the field and the value, e.g. `runner.period = 0: must be > 0`.
  void validate() const;
};

/// Initial conditions of a run.
struct RunnerInitial {
  model::State robot = model::State::Zero();
  FollowerState user;
};

/// Sees every step right after the controller ran (e.g. to write the step's QP to a log).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Must not throw: it runs inside the noexcept step loop.
  virtual void after_step(const control::Controller& controller,
                          const TraceRecord& record) noexcept = 0;
};

class Runner {
 public:
  /// Validates the settings (throws cbfstl::Error). Not owned, must outlive the runner:
  /// controller (its model is the plant), crowd, mission (may be null: no STL row).
  Runner(control::Controller& controller, const Crowd& crowd, const FollowerSettings& follower,
         const DetectionSettings& detection, const RunnerSettings& settings,
         Mission* mission = nullptr);

  /// Runs from `initial` and returns one record per step. Resets the controller's warm start,
  /// the mission, the detector and the random generator first, so runs are repeatable.
  [[nodiscard]] Trace run(const RunnerInitial& initial);

  /// Observer told after each step (not owned; null = none).
  void set_observer(StepObserver* observer) noexcept { observer_ = observer; }
  /// How the pedestrians move (not owned; null = the crowd's closed-form replay). Its size()
  /// must be the crowd's: throws cbfstl::Error otherwise.
  void set_crowd_motion(CrowdMotion* motion);
  /// Every pedestrian's sample at every step of the last run().
  [[nodiscard]] const CrowdRecord& crowd_record() const noexcept { return crowd_record_; }

  /// Number of steps run() records.
  [[nodiscard]] int num_steps() const noexcept;
  [[nodiscard]] const RunnerSettings& settings() const noexcept { return settings_; }

 private:
  void step(int k, TraceRecord& record) noexcept;

  control::Controller& controller_;
  const Crowd& crowd_;
  ReplayMotion replay_;
  CrowdMotion* motion_;
  CrowdRecord crowd_record_;
  Mission* mission_;
  StepObserver* observer_ = nullptr;
  RunnerSettings settings_;
  Follower follower_;
  Detector detector_;
  cbf::FieldOfViewTerm fov_;
  ViewBand view_band_;  // of the controller's FOV settings (TraceRecord::user_view)
  std::mt19937 rng_;
  model::State robot_ = model::State::Zero();
  std::vector<cbf::Person> people_;  // pedestrians + the undetected user, sized at construction
  control::StepResult result_;
};

}  // namespace cbfstl::sim
