#pragma once
/// \file
/// The static part of a run as a viewer needs it: scene.json of a run directory
/// (format `cbfstl-scene/1`, see docs/video.md). Read into a plain struct so that the renderer
/// never touches JSON.

#include <array>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cbfstl::video {

/// A point of the world frame [m].
using Point = std::array<double, 2>;

struct SceneSegment {
  Point a{};
  Point b{};
};

struct SceneDisc {
  Point center{};
  double radius = 0.0;  ///< [m]
};

struct ScenePlace {
  std::string name;
  double x = 0.0, y = 0.0;  ///< [m]
  double theta = 0.0;       ///< [rad]
};

struct SceneRegion {
  std::string name;
  std::vector<Point> vertices;
};

struct SceneRobot {
  std::string model;                ///< "omni3", "single_integrator", ...
  double radius = 0.3;              ///< body radius R [m]
  double obstacle_margin = 0.0;     ///< d_safe to obstacles [m]
  double person_margin = 0.0;       ///< d_safe to people [m]
  std::optional<double> max_speed;  ///< v_max [m/s]; none = no cap
};

struct SceneUser {
  double radius = 0.25;                   ///< [m]
  std::optional<double> detection_range;  ///< [m]
};

struct SceneFov {
  bool enabled = false;
  double width = 0.0;    ///< beta [rad], full opening of the sector
  double bearing = 0.0;  ///< psi_c [rad], body-frame bearing of the sector's centre
  bool distance_band = false;
  double min_distance = 0.0;  ///< d_min [m]
  double max_distance = 0.0;  ///< d_max [m]
};

struct ScenePedestrian {
  std::string name;      ///< column prefix in people.csv (`NAME.x`, ...)
  double radius = 0.25;  ///< [m]
};

struct SceneTask {
  std::string name;  ///< column prefix in trace.csv (`task.NAME.active`, ...)
  std::string text;  ///< the task's formula
  std::optional<std::array<double, 2>> window;  ///< [a, b] on the spec clock [s]; b may be inf
};

struct Scene {
  std::string scenario;
  std::vector<SceneSegment> walls;
  std::vector<SceneDisc> discs;
  std::vector<std::vector<Point>> polygons;
  std::vector<ScenePlace> places;
  std::vector<SceneRegion> regions;
  Point bounds_min{}, bounds_max{};  ///< box around everything drawn [m], >= 2 m each way
  SceneRobot robot;
  SceneUser user;
  SceneFov fov;
  std::vector<ScenePedestrian> pedestrians;
  std::vector<SceneTask> tasks;
  std::optional<double> spec_start;  ///< world time the spec clock started [s]; none = never
  double dt = 0.0;                   ///< simulation period [s]
};

/// Reads scene.json. Throws cbfstl::Error naming the file, the field and the bad value, e.g.
/// `run/scene.json: robot.radius = "big": expected a number`, or
/// `run/scene.json: world.walls[2].b: missing`.
[[nodiscard]] Scene read_scene_json(const std::filesystem::path& path);

/// The same from text; `name` stands for the file in messages.
[[nodiscard]] Scene parse_scene_json(const std::string& text, const std::string& name);

/// The same from the parsed document (io::RunData::scene).
[[nodiscard]] Scene scene_from_json(const nlohmann::json& document, const std::string& name);

}  // namespace cbfstl::video
