// Stage 3 of a run (io/run/run_stages.hpp): what the analysis measures with, the metrics, the
// verdict, and every output as a document.

#include <algorithm>
#include <variant>

#include "cbfstl/io/analysis/guiding_interval.hpp"
#include "cbfstl/io/outputs/events_json.hpp"
#include "cbfstl/io/outputs/people_csv.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "cbfstl/io/outputs/trace_csv_writer.hpp"
#include "cbfstl/sim/metrics.hpp"
#include "io/outputs/json_text.hpp"
#include "io/run/run_stages.hpp"

namespace cbfstl::io::internal {
namespace {

/// The analysis' settings: the bodies the controller and the pedestrians used, the guiding
/// phase and the mission's reach tasks.
sim::MetricsSettings metrics_settings(const BuiltRun& built, const sim::Trace& trace,
                                      const std::optional<double>& detected) {
  const Scenario& scenario = *built.scenario;
  const control::ControllerSettings& controller = scenario.controller;
  sim::MetricsSettings settings;
  settings.robot_radius = controller.robot_radius;
  settings.user_radius = scenario.user.follower.radius;
  // The guiding phase (scenario metrics.guiding, default detection .. end); "in view" is the
  // runner's, recorded per step (TraceRecord::user_view).
  const bool has_spec = scenario.specification.origin != SpecificationOrigin::kNone;
  const PhaseInterval phase = resolve_guiding_phase(
      scenario.guiding, trace, detected, has_spec ? &scenario.specification.parsed : nullptr,
      built.mission ? &built.mission->specification_barrier() : nullptr);
  settings.view_from = phase.from_s;
  settings.view_to = phase.to_s;
  // Reach tasks (eventually, and the reach half of an until) end the time to goal and the
  // path's legs; freezing counts while one is pending.
  if (built.mission) {
    const stl::SpecificationBarrier& barrier = built.mission->specification_barrier();
    for (int i = 0; i < std::min(barrier.num_tasks(), sim::kMaxTraceTasks); ++i) {
      const stl::TaskKind kind = barrier.task(i).kind;
      if (kind == stl::TaskKind::kEventually || kind == stl::TaskKind::kUntilReach) {
        settings.reach_tasks.push_back(i);
      }
    }
  }
  return settings;
}

// The summary with its texts as summary.json holds them (as_written: a name from the scenario
// may not be UTF-8), so that the run's data equals what read_run_data() reads back.
RunSummary summary_as_written(RunSummary s) {
  for (std::string* text : {&s.scenario, &s.expect.reason, &s.pedestrian_model, &s.version,
                            &s.specification, &s.guiding_phase}) {
    *text = as_written(*text);
  }
  for (ConjunctSummary& c : s.conjuncts) c.text = as_written(c.text);
  for (TaskSummary& t : s.tasks) {
    t.name = as_written(t.name);
    t.source = as_written(t.source);
  }
  for (sim::Contact& c : s.metrics.contacts.contacts) c.obstacle = as_written(c.obstacle);
  return s;
}

}  // namespace

EvaluatedRun evaluate_run(const BuiltRun& built, SimulatedRun simulated,
                          const RunOptions& options) {
  const Scenario& scenario = *built.scenario;
  const sim::Trace& trace = simulated.trace;
  const sim::CrowdRecord& people = *simulated.people;
  const std::span<const std::string> names = built.task_names();
  const bool has_spec = scenario.specification.origin != SpecificationOrigin::kNone;

  EvaluatedRun evaluated;
  RunOutcome& outcome = evaluated.outcome;
  outcome.qp_lines = simulated.qp_lines;
  if (has_spec) {
    outcome.preflight_ok = built.preflight.ok();
    outcome.preflight = built.preflight.errors;
    outcome.preflight.insert(outcome.preflight.end(), built.preflight.warnings.begin(),
                             built.preflight.warnings.end());
  }
  const std::optional<double> detected = detection_time(trace);
  evaluated.metrics = metrics_settings(built, trace, detected);
  const sim::MetricsSettings& metrics_settings = evaluated.metrics;
  const sim::Metrics metrics =
      sim::compute_metrics(trace, scenario.world, &people, metrics_settings);

  SummaryInput input;
  input.scenario = scenario.name;
  input.expect = scenario.expect;
  input.seed = built.runner_settings.seed;
  for (const auto& [name, model] : kPedestrianModelNames) {
    if (model == scenario.crowd_motion.model) input.pedestrian_model = name;
  }
  input.speed_cap_mps = scenario.controller.max_speed;
  input.guiding_from_s = metrics_settings.view_from;
  input.guiding_to_s = metrics_settings.view_to;
  input.guiding_phase = scenario.guiding.describe();
  input.view_required = scenario.controller.enable_fov;
  input.specification = has_spec ? &scenario.specification.parsed : nullptr;
  input.tasks = built.tasks;
  input.spec_start = detected;
  input.columns.step_time = options.step_time_column;
  // The columns of trace.csv, built once: monitored for the summary, written, kept for the
  // report.
  RunData& data = outcome.data;
  data.trace = to_stl_trace(trace, names, input.columns);
  outcome.summary = summarize_run(input, trace, data.trace, names, metrics);
  data.summary = summary_as_written(outcome.summary);
  if (!options.write_files) return evaluated;  // only the verdict (`cbfstl batch`)

  // The typed outputs the files are written from (write_run) and the report and the video
  // draw from.
  data.events = extract_events(trace, names, scenario.world, &people, metrics_settings);
  for (Event& event : data.events) {
    for (EventDetail& detail : event.details) {
      // A text as events.json holds it (a task name from the scenario may not be UTF-8).
      if (auto* text = std::get_if<std::string>(&detail.value)) *text = as_written(*text);
    }
  }
  // The static scene and the pedestrians over time, for the report and the video.
  SceneInput scene{.scenario = &scenario,
                   .runner = built.runner_settings,
                   .controller = scenario.controller,
                   .tasks = built.mission
                                ? scene_tasks(built.mission->specification_barrier(), names)
                                : std::vector<SceneTask>{},
                   .spec_start = detected,
                   .people = &people};
  data.scene = make_scene(scene, trace);
  data.people = people_trace(scenario.crowd, people, trace);
  return evaluated;
}

}  // namespace cbfstl::io::internal
