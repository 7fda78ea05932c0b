#pragma once
// The four stages of io::run_scenario (cbfstl/io/run/run.hpp), each a function of the one before:
//   build:    the robot, controller, missions, crowd motion and runner from the scenario;
//   simulate: the closed loop, giving the trace and the pedestrians over time;
//   evaluate: metrics, the verdict, and the outputs as typed data (nothing written yet);
//   write:    the files, as independent jobs given to RunOptions::run_jobs.
// The library starts no thread: whoever wants the files written in parallel says so through
// run_jobs (`cbfstl run` does).

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/io/analysis/summary.hpp"
#include "cbfstl/io/run/run.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/sim/crowd_motion.hpp"
#include "cbfstl/sim/folded_mission.hpp"
#include "cbfstl/sim/metrics_settings.hpp"
#include "cbfstl/sim/recording_predictor.hpp"
#include "cbfstl/sim/runner.hpp"
#include "cbfstl/sim/spec_mission.hpp"
#include "cbfstl/stl/preflight.hpp"
#include "io/run/qp_dump.hpp"

namespace cbfstl::io::internal {

/// Everything the run simulates with, built from the scenario (not copyable: the runner points
/// into the rest). The scenario must outlive it.
struct BuiltRun {
  const Scenario* scenario = nullptr;
  /// sim: with the options' seed and duration, and step times only when profiling.
  sim::RunnerSettings runner_settings;
  std::unique_ptr<model::RobotModel> robot;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<sim::SpecMission> mission;           ///< null without a specification
  std::unique_ptr<sim::FoldedMission> folded_mission;  ///< controller.obstacle_mode: folded
  std::unique_ptr<sim::CrowdMotion> crowd_motion;
  std::unique_ptr<sim::RecordingPredictor> predictor;  ///< the oracle, when asked for
  std::unique_ptr<QpDump> qp_dump;                     ///< RunOptions::dump_qp
  std::unique_ptr<sim::Runner> runner;
  stl::PreflightReport preflight;  ///< empty without a specification
  std::vector<SummaryTask> tasks;  ///< one per compiled task

  /// The mission's task names (empty without a specification).
  [[nodiscard]] std::span<const std::string> task_names() const;
};

/// What the closed loop produced.
struct SimulatedRun {
  sim::Trace trace;
  const sim::CrowdRecord* people = nullptr;  ///< the runner's record (owned by BuiltRun)
  long qp_lines = 0;
};

/// The run judged, and its outputs as typed data (outcome.data) the files are written from.
struct EvaluatedRun {
  RunOutcome outcome;            ///< summary, preflight, data (files not written yet)
  sim::MetricsSettings metrics;  ///< what the analysis measured with
};

/// Stage 1. Throws cbfstl::Error for a setting the run cannot use.
[[nodiscard]] std::unique_ptr<BuiltRun> build_run(const Scenario& scenario,
                                                  const RunOptions& options);
/// Stage 2: runs the closed loop once (throws if the QP log cannot be written).
[[nodiscard]] SimulatedRun simulate_run(BuiltRun& built);
/// Stage 3. With options.write_files false only the summary and data.trace / data.summary
/// are made (what `cbfstl batch` keeps of a run it does not write).
[[nodiscard]] EvaluatedRun evaluate_run(const BuiltRun& built, SimulatedRun simulated,
                                        const RunOptions& options);
/// Stage 4: writes the five files into options.out_dir (created) and calls
/// options.extra_output, as jobs given to options.run_jobs (in order when it is empty); fills
/// outcome.written.
void write_run(EvaluatedRun& evaluated, const RunOptions& options);

/// Runs every job to its end, in order, and then rethrows the first failure: the default of
/// RunOptions::run_jobs.
void run_jobs_in_order(std::span<const std::function<void()>> jobs);

}  // namespace cbfstl::io::internal
