#include "cbfstl/io/outputs/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/atomic_file.hpp"
#include "cbfstl/io/outputs/people_csv.hpp"
#include "io/outputs/json_text.hpp"

namespace cbfstl::io {
namespace {

using Json = nlohmann::ordered_json;

// None for a non-finite value: scene.json writes those as null.
std::optional<double> finite(double x) {
  return std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
}
ScenePoint point_of(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }
std::vector<ScenePoint> points_of(std::span<const Eigen::Vector2d> vertices) {
  std::vector<ScenePoint> out;
  for (const Eigen::Vector2d& v : vertices) out.push_back(point_of(v));
  return out;
}

// The smallest axis-aligned box holding every point it is given.
class Bounds {
 public:
  void add(const Eigen::Vector2d& p, double radius = 0.0) {
    if (!p.allFinite() || !std::isfinite(radius)) return;
    for (int i = 0; i < 2; ++i) {
      min_(i) = std::min(min_(i), p(i) - radius);
      max_(i) = std::max(max_(i), p(i) + radius);
    }
  }
  /// Into the scene; a point at the origin when nothing was added.
  void store(Scene& scene) const {
    if (!(min_.x() <= max_.x())) {
      scene.bounds_min = scene.bounds_max = ScenePoint{0.0, 0.0};
      return;
    }
    scene.bounds_min = point_of(min_);
    scene.bounds_max = point_of(max_);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d min_{kInf, kInf};
  Eigen::Vector2d max_{-kInf, -kInf};
};

void add_world(const Scenario& scenario, std::span<const sim::TraceRecord> trace,
               const SceneInput& input, Scene& scene) {
  const sim::World& world = scenario.world;
  const cbf::StaticObstacles& obstacles = world.obstacles();
  Bounds bounds;
  for (const cbf::Segment& s : obstacles.segments) {
    scene.walls.push_back({point_of(s.a), point_of(s.b)});
    bounds.add(s.a);
    bounds.add(s.b);
  }
  for (const cbf::Disc& d : obstacles.discs) {
    scene.discs.push_back({point_of(d.center), d.radius});
    bounds.add(d.center, d.radius);
  }
  for (const cbf::ConvexPolygon& polygon : obstacles.polygons) {
    scene.polygons.push_back(points_of(polygon.vertices));
    for (const Eigen::Vector2d& v : polygon.vertices) bounds.add(v);
  }
  for (const std::string& name : world.place_names()) {
    const sim::Place& place = world.place(name);
    scene.places.push_back({internal::as_written(name), place.x, place.y, place.theta});
    bounds.add(place.position());
  }
  for (const std::string& name : world.region_names()) {
    const sim::Region& region = world.region(name);
    scene.regions.push_back({internal::as_written(name), points_of(region.vertices)});
    for (const Eigen::Vector2d& v : region.vertices) bounds.add(v);
  }
  const double robot_radius = input.controller.robot_radius;
  const double user_radius = scenario.user.follower.radius;
  const sim::CrowdRecord replayed = input.people != nullptr
                                        ? sim::CrowdRecord()
                                        : sim::CrowdRecord::replay(scenario.crowd, trace);
  const sim::CrowdRecord& people = input.people != nullptr ? *input.people : replayed;
  people.require_steps(trace.size(), "scene.json");
  for (std::size_t k = 0; k < trace.size(); ++k) {
    bounds.add(trace[k].robot.head<2>(), robot_radius);
    bounds.add(trace[k].user_position, user_radius);
    for (const sim::PedestrianSample& sample : people.step(k)) {
      if (sample.present) bounds.add(sample.person.position, sample.person.radius);
    }
  }
  bounds.store(scene);
}

SceneRobot robot_of(const Scenario& scenario, const control::ControllerSettings& controller) {
  const bool omni3 = scenario.robot.model == RobotModelKind::kOmni3;
  return {.model = omni3 ? "omni3" : "single_integrator",
          .radius = controller.robot_radius,
          .obstacle_margin = controller.obstacles.safety_margin,
          .person_margin = controller.people.safety_margin,
          .max_speed = finite(controller.max_speed),
          .wheel_limit = omni3 ? finite(scenario.robot.omni3.max_wheel_speed) : std::nullopt,
          .num_inputs = scenario.robot.make_model()->num_inputs()};
}

SceneFov fov_of(const control::ControllerSettings& controller) {
  const cbf::FieldOfViewSettings& fov = controller.fov;
  return {.enabled = controller.enable_fov,
          .width = fov.width,
          .bearing = fov.bearing,
          .distance_band = fov.distance_band,
          .min_distance = fov.min_distance,
          .max_distance = fov.max_distance};
}

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }
Json number(const std::optional<double>& x) { return x ? number(*x) : Json(nullptr); }
Json point(const ScenePoint& p) { return Json::array({number(p[0]), number(p[1])}); }
Json points(std::span<const ScenePoint> vertices) {
  Json out = Json::array();
  for (const ScenePoint& v : vertices) out.push_back(point(v));
  return out;
}

Json world_json(const Scene& scene) {
  Json walls = Json::array();
  for (const SceneSegment& s : scene.walls) walls.push_back({{"a", point(s.a)}, {"b", point(s.b)}});
  Json discs = Json::array();
  for (const SceneDisc& d : scene.discs) {
    discs.push_back({{"center", point(d.center)}, {"radius", number(d.radius)}});
  }
  Json polygons = Json::array();
  for (const std::vector<ScenePoint>& polygon : scene.polygons) polygons.push_back(points(polygon));
  Json places = Json::array();
  for (const ScenePlace& place : scene.places) {
    places.push_back({{"name", place.name},
                      {"x", number(place.x)},
                      {"y", number(place.y)},
                      {"theta", number(place.theta)}});
  }
  Json regions = Json::array();
  for (const SceneRegion& region : scene.regions) {
    regions.push_back({{"name", region.name}, {"vertices", points(region.vertices)}});
  }
  const Json bounds{{"min", point(scene.bounds_min)}, {"max", point(scene.bounds_max)}};
  return Json{{"walls", walls},   {"discs", discs},     {"polygons", polygons},
              {"places", places}, {"regions", regions}, {"bounds", bounds}};
}

Json robot_json(const SceneRobot& robot) {
  return Json{{"model", robot.model},
              {"radius", number(robot.radius)},
              {"obstacle_margin", number(robot.obstacle_margin)},
              {"person_margin", number(robot.person_margin)},
              {"max_speed", number(robot.max_speed)},
              {"wheel_limit", number(robot.wheel_limit)},
              {"num_inputs", robot.num_inputs}};
}

Json fov_json(const SceneFov& fov) {
  return Json{{"enabled", fov.enabled},
              {"width", number(fov.width)},
              {"bearing", number(fov.bearing)},
              {"distance_band", fov.distance_band},
              {"min_distance", number(fov.min_distance)},
              {"max_distance", number(fov.max_distance)}};
}

Json tasks_json(std::span<const SceneTask> tasks) {
  Json out = Json::array();
  for (const SceneTask& task : tasks) {
    Json window = task.window ? Json::array({number((*task.window)[0]), number((*task.window)[1])})
                              : Json(nullptr);
    out.push_back({{"name", task.name}, {"text", task.text}, {"window", window}});
  }
  return out;
}

}  // namespace

std::vector<SceneTask> scene_tasks(const stl::SpecificationBarrier& barrier,
                                   std::span<const std::string> names) {
  std::vector<SceneTask> tasks;
  for (int i = 0; i < barrier.num_tasks() && static_cast<std::size_t>(i) < names.size(); ++i) {
    const stl::TaskInfo& info = barrier.task(i);
    tasks.push_back({names[static_cast<std::size_t>(i)], info.text,
                     std::array<double, 2>{info.interval.lower, info.interval.upper}});
  }
  return tasks;
}

Scene make_scene(const SceneInput& input, std::span<const sim::TraceRecord> trace) {
  if (input.scenario == nullptr) throw Error("scene.json: no scenario given");
  const Scenario& scenario = *input.scenario;
  Scene scene;
  // Strings as the file holds them (internal::as_written), so that the scene read back equals.
  scene.scenario = internal::as_written(scenario.name);
  add_world(scenario, trace, input, scene);
  scene.robot = robot_of(scenario, input.controller);
  scene.user = {scenario.user.follower.radius, finite(scenario.user.detection.range)};
  scene.fov = fov_of(input.controller);
  const std::vector<std::string> names = pedestrian_names(scenario.crowd);
  for (std::size_t i = 0; i < names.size(); ++i) {
    scene.pedestrians.push_back({internal::as_written(names[i]), scenario.crowd.radius(i)});
  }
  for (const SceneTask& task : input.tasks) {
    scene.tasks.push_back(
        {internal::as_written(task.name), internal::as_written(task.text), task.window});
  }
  scene.spec_start = input.spec_start;
  scene.sim = {input.runner.period, input.runner.duration, input.runner.seed};
  return scene;
}

std::string scene_json(const Scene& scene) {
  return internal::json_file_text(scene_document(scene));
}

nlohmann::ordered_json scene_document(const Scene& scene) {
  Json pedestrians = Json::array();
  for (const ScenePedestrian& pedestrian : scene.pedestrians) {
    pedestrians.push_back({{"name", pedestrian.name}, {"radius", number(pedestrian.radius)}});
  }
  return Json{
      {"format", "cbfstl-scene/1"},
      {"scenario", scene.scenario},
      {"world", world_json(scene)},
      {"robot", robot_json(scene.robot)},
      {"user",
       {{"radius", number(scene.user.radius)},
        {"detection_range", number(scene.user.detection_range)}}},
      {"fov", fov_json(scene.fov)},
      {"pedestrians", pedestrians},
      {"tasks", tasks_json(scene.tasks)},
      {"spec_start", number(scene.spec_start)},
      {"sim",
       {{"dt", number(scene.sim.dt)},
        {"duration", number(scene.sim.duration)},
        {"seed", scene.sim.seed}}},
  };
}

void write_scene_json(const std::filesystem::path& path, const Scene& scene) {
  write_file_atomically(path, scene_json(scene));
}

}  // namespace cbfstl::io
