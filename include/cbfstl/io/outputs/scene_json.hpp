#pragma once
/// \file
/// scene.json: everything static a viewer of a run needs (the world, the robot's and the
/// user's sizes and margins, the FOV sector, the pedestrians' names and radii, the tasks and
/// their windows, the sim settings), so that the report and the video draw a run from its
/// directory alone. Format `cbfstl-scene/1`, documented in docs/outputs.md. The run makes the
/// typed Scene (cbfstl/io/outputs/scene.hpp) once; the file is written from it and read back
/// into it.

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/control/settings.hpp"
#include "cbfstl/io/outputs/scene.hpp"
#include "cbfstl/io/scenario/scenario.hpp"
#include "cbfstl/sim/runner.hpp"
#include "cbfstl/sim/trace.hpp"
#include "cbfstl/stl/barrier.hpp"

namespace cbfstl::io {

/// What scene.json describes: the scenario plus the settings the run actually used (after
/// --seed, --duration and the run's own adjustments such as the sampling period).
struct SceneInput {
  const Scenario* scenario = nullptr;  ///< required
  sim::RunnerSettings runner;
  control::ControllerSettings controller;
  std::vector<SceneTask> tasks;
  std::optional<double> spec_start;  ///< world time the specification clock started [s]
  /// The run's pedestrians, one step per trace record (not owned; null: the scenario's crowd
  /// replayed in closed form at the records' times).
  const sim::CrowdRecord* people = nullptr;
};

/// The compiled specification's tasks with `names` (the mission's task names, same order): each
/// task's source text and its window [a, b].
[[nodiscard]] std::vector<SceneTask> scene_tasks(const stl::SpecificationBarrier& barrier,
                                                 std::span<const std::string> names);

/// The scene of a run: the world bounds enclose all geometry and the robot's, the user's and
/// the pedestrians' positions over `trace`. Throws cbfstl::Error if input.scenario is null.
[[nodiscard]] Scene make_scene(const SceneInput& input, std::span<const sim::TraceRecord> trace);

/// scene.json's text (two-space indented, ending with a newline; none values are null).
[[nodiscard]] std::string scene_json(const Scene& scene);
/// The same as a JSON document (scene_json() is its text).
[[nodiscard]] nlohmann::ordered_json scene_document(const Scene& scene);

/// scene_json into `path`, atomically (write_file_atomically).
void write_scene_json(const std::filesystem::path& path, const Scene& scene);

/// The scene from a parsed scene.json. Throws cbfstl::Error naming the file (`name`), the field
/// and the bad value, e.g. `run/scene.json: robot.radius = "big": expected a number`,
/// `run/scene.json: world.walls[2].b: missing`,
/// `run/scene.json: format = "cbfstl-scene/9": expected "cbfstl-scene/1"`.
[[nodiscard]] Scene scene_from_json(const nlohmann::ordered_json& document,
                                    const std::string& name);

/// The same from text; `name` stands for the file in messages (`NAME: not valid JSON: ...`).
[[nodiscard]] Scene parse_scene_json(const std::string& text, const std::string& name);

}  // namespace cbfstl::io
