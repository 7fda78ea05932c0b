#pragma once
/// \file
/// The static part of a run, typed: what scene.json holds (format `cbfstl-scene/1`,
/// docs/outputs.md). The run makes it (make_scene, cbfstl/io/outputs/scene_json.hpp), scene.json
/// is written from it, read_run_data() reads it back, and the report and the video draw from
/// it, so no viewer touches JSON. Numbers the file writes as null (none, or infinite) are
/// std::optional here, except a task window's open end, which is +inf.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cbfstl::io {

/// A point of the world frame [m].
using ScenePoint = std::array<double, 2>;

struct SceneSegment {
  ScenePoint a{};
  ScenePoint b{};
  bool operator==(const SceneSegment&) const = default;
};

struct SceneDisc {
  ScenePoint center{};
  double radius = 0.0;  ///< [m]
  bool operator==(const SceneDisc&) const = default;
};

struct ScenePlace {
  std::string name;
  double x = 0.0, y = 0.0;  ///< [m]
  double theta = 0.0;       ///< [rad]
  bool operator==(const ScenePlace&) const = default;
};

struct SceneRegion {
  std::string name;
  std::vector<ScenePoint> vertices;
  bool operator==(const SceneRegion&) const = default;
};

struct SceneRobot {
  std::string model;                  ///< "omni3" or "single_integrator"
  double radius = 0.3;                ///< body radius R [m]
  double obstacle_margin = 0.0;       ///< d_safe to obstacles [m]
  double person_margin = 0.0;         ///< d_safe to people [m]
  std::optional<double> max_speed;    ///< v_max [m/s]; none = no cap
  std::optional<double> wheel_limit;  ///< Omni3 wheel speed bound [rad/s]; none for others
  int num_inputs = 0;                 ///< entries of the command (trace.csv's u0, u1, ...)
  bool operator==(const SceneRobot&) const = default;
};

struct SceneUser {
  double radius = 0.25;                   ///< [m]
  std::optional<double> detection_range;  ///< [m]; none = unlimited
  bool operator==(const SceneUser&) const = default;
};

/// The FOV constraint's settings. The distance band is part of "user in view" whether or not
/// the constraint was enforced (sim::view_band); the sector's shape is only needed to draw it.
struct SceneFov {
  bool enabled = false;
  double width = 0.0;    ///< beta [rad], full opening of the sector
  double bearing = 0.0;  ///< psi_c [rad], body-frame bearing of the sector's centre
  bool distance_band = false;
  double min_distance = 0.0;  ///< d_min [m]
  double max_distance = 0.0;  ///< d_max [m]
  bool operator==(const SceneFov&) const = default;
};

struct ScenePedestrian {
  std::string name;      ///< column prefix in people.csv (`NAME.x`, ...)
  double radius = 0.25;  ///< [m]
  bool operator==(const ScenePedestrian&) const = default;
};

/// One task of the specification as a viewer shows it.
struct SceneTask {
  std::string name;  ///< the task's name (trace.csv columns task.NAME.*)
  std::string text;  ///< its source text
  /// Its time window [a, b] on the specification clock [s] (b may be +inf); none when the task
  /// has no window.
  std::optional<std::array<double, 2>> window;
  bool operator==(const SceneTask&) const = default;
};

/// The simulation settings the run used (after --seed and --duration).
struct SceneSim {
  double dt = 0.0;        ///< control period T [s]
  double duration = 0.0;  ///< simulated time [s]
  std::uint32_t seed = 0;
  bool operator==(const SceneSim&) const = default;
};

struct Scene {
  std::string scenario;  ///< the scenario's name
  std::vector<SceneSegment> walls;
  std::vector<SceneDisc> discs;
  std::vector<std::vector<ScenePoint>> polygons;
  std::vector<ScenePlace> places;
  std::vector<SceneRegion> regions;
  /// The smallest box holding all geometry and every body over the run [m] (a point when the
  /// run has nothing in it; a viewer widens it as it needs).
  ScenePoint bounds_min{}, bounds_max{};
  SceneRobot robot;
  SceneUser user;
  SceneFov fov;
  std::vector<ScenePedestrian> pedestrians;
  std::vector<SceneTask> tasks;
  std::optional<double> spec_start;  ///< world time the spec clock started [s]; none = never
  SceneSim sim;
  bool operator==(const Scene&) const = default;
};

}  // namespace cbfstl::io
