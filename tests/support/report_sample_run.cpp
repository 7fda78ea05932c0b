#include "support/report_sample_run.hpp"

#include <unistd.h>

#include "cbfstl/io/outputs/atomic_file.hpp"
#include "cbfstl/io/outputs/events_json.hpp"
#include "cbfstl/io/outputs/people_csv.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "cbfstl/io/outputs/trace_csv_writer.hpp"

namespace cbfstl::testing {

SampleRun sample_run(int steps) {
  SampleRun run;
  io::Scenario& s = run.scenario;
  s.name = "sample";
  const std::vector<Eigen::Vector2d> box = {{-1, -3}, {12, -3}, {12, 3}, {-1, 3}, {-1, -3}};
  s.world.add_wall(box);
  s.world.add_disc({{5.0, 2.0}, 0.4});
  s.world.add_place("Goal", {10.0, 0.0, 0.0});
  s.world.add_region("Lane", {{{0, -1}, {11, -1}, {11, 1}, {0, 1}}});
  sim::ScriptedPedestrianSettings walker;
  walker.waypoints = {{{3.0, 2.5}, 1.0}, {{3.0, -2.5}, 1.0}};
  walker.start_time = 0.1;
  walker.at_end = sim::EndBehavior::kDisappear;
  s.crowd = sim::Crowd({sim::ScriptedPedestrian(walker)},
                       {sim::TrackPedestrian({{0.0, {8.0, -2.0}}, {0.5, {8.0, -1.5}}})});
  run.task_names = {"reach"};
  for (int k = 0; k < steps; ++k) {
    sim::TraceRecord r;
    r.time = 0.02 * k;
    r.robot = model::State(0.5 * r.time, 0.0, 0.01 * k);
    r.input = model::Input::Constant(3, 1.0 + 0.01 * k);
    r.twist = model::Twist(0.5, 0.0, 0.0);
    r.planar_speed = 0.5;
    r.user_position = {r.robot(0) - 1.2, 0.0};
    r.user_distance = 1.2;
    r.detected = k >= 5;
    r.spec_clock = r.detected ? r.time - 0.1 : sim::kNaN;
    r.min_barrier = {1.0, 0.8, 0.6, 0.5, k == 37 ? -0.5 : 0.2};
    r.term_rows = {3, 2, 2, 4, 1};
    const bool in_view = k < 20 || k >= 30;
    r.fov_h1 = in_view ? 0.3 : -0.2;
    r.fov_h2 = 0.4;
    r.user_view = in_view ? sim::UserView::kInView : sim::UserView::kOutsideSector;
    r.status = k == 37 ? control::StepStatus::kRelaxed : control::StepStatus::kSolved;
    r.step_time_us = 10.0 + k;
    r.num_tasks = r.detected ? 1 : 0;  // no task entry before the clock starts
    r.tasks[0] = {.name_index = 0,
                  .active = r.detected,
                  .gamma = -1.0 + 0.01 * k,
                  .robustness = -0.5 + 0.02 * k,
                  .done = k >= 40};
    run.trace.push_back(r);
  }
  return run;
}

void write_sample_run(const SampleRun& run, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  io::write_trace_csv_file(dir / "trace.csv", run.trace, run.task_names);
  const sim::CrowdRecord people = sim::CrowdRecord::replay(run.scenario.crowd, run.trace);
  io::write_people_csv_file(dir / "people.csv", run.scenario.crowd, people, run.trace);
  io::write_events_json(dir / "events.json",
                        io::extract_events(run.trace, run.task_names, run.scenario.world, &people));
  io::RunSummary summary;
  summary.scenario = "sample";
  summary.seed = 1;
  summary.metrics.steps = static_cast<int>(run.trace.size());
  io::write_summary_json(dir / "summary.json", summary);
  io::SceneInput scene;
  scene.scenario = &run.scenario;
  scene.controller = run.scenario.controller;
  scene.runner = run.scenario.runner;
  scene.tasks = {{"reach", "eventually[0,1] (x > 0.4)", std::array<double, 2>{0.0, 1.0}}};
  scene.spec_start = 0.1;
  scene.people = &people;
  io::write_scene_json(dir / "scene.json", io::make_scene(scene, run.trace));
}

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cbfstl_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace cbfstl::testing
