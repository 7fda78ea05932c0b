// scene.json back into the typed Scene (cbfstl/io/outputs/scene_json.hpp): every field the
// writer writes, each checked, errors naming the file, the field and the value.

#include <limits>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"
#include "io/outputs/json_node.hpp"

namespace cbfstl::io {
namespace {

using internal::JsonNode;

constexpr std::string_view kFormat = "cbfstl-scene/1";

void read_world(const JsonNode& world, Scene& scene) {
  for (const JsonNode& wall : world["walls"].items()) {
    scene.walls.push_back({wall["a"].point(), wall["b"].point()});
  }
  for (const JsonNode& disc : world["discs"].items()) {
    scene.discs.push_back({disc["center"].point(), disc["radius"].positive()});
  }
  for (const JsonNode& polygon : world["polygons"].items()) {
    scene.polygons.push_back(polygon.points());
    if (scene.polygons.back().size() < 3) polygon.fail("expected at least 3 vertices");
  }
  for (const JsonNode& place : world["places"].items()) {
    scene.places.push_back(
        {place["name"].text(), place["x"].number(), place["y"].number(), place["theta"].number()});
  }
  for (const JsonNode& region : world["regions"].items()) {
    scene.regions.push_back({region["name"].text(), region["vertices"].points()});
    if (scene.regions.back().vertices.size() < 3) {
      region["vertices"].fail("expected at least 3 vertices");
    }
  }
  const JsonNode bounds = world["bounds"];
  scene.bounds_min = bounds["min"].point();
  scene.bounds_max = bounds["max"].point();
  if (!(scene.bounds_max[0] >= scene.bounds_min[0] && scene.bounds_max[1] >= scene.bounds_min[1])) {
    bounds.fail("max must not be below or left of min");
  }
}

SceneRobot read_robot(const JsonNode& robot) {
  return {.model = robot["model"].text(),
          .radius = robot["radius"].positive(),
          .obstacle_margin = robot["obstacle_margin"].non_negative(),
          .person_margin = robot["person_margin"].non_negative(),
          .max_speed = robot["max_speed"].optional_number(),
          .wheel_limit = robot["wheel_limit"].optional_number(),
          .num_inputs = static_cast<int>(robot["num_inputs"].integer(1, 64))};
}

SceneFov read_fov(const JsonNode& fov) {
  SceneFov out;
  out.enabled = fov["enabled"].boolean();
  // The sector's shape only matters when the constraint was on; the band always does (it is
  // part of "user in view", sim::view_band).
  out.width = out.enabled ? fov["width"].positive() : fov["width"].number();
  out.bearing = fov["bearing"].number();
  out.distance_band = fov["distance_band"].boolean();
  out.min_distance = fov["min_distance"].non_negative();
  out.max_distance = fov["max_distance"].positive();
  return out;
}

SceneTask read_task(const JsonNode& task) {
  SceneTask out{task["name"].text(), task["text"].text(), std::nullopt};
  const JsonNode window = task["window"];
  if (!window.null()) {
    const std::vector<JsonNode> ab = window.items();
    if (ab.size() != 2) window.fail("expected [a, b]");
    // An open window [a, inf) is written [a, null]: non-finite numbers are null in scene.json.
    const double a = ab[0].number();
    const double b = ab[1].null() ? std::numeric_limits<double>::infinity() : ab[1].number();
    if (!(b >= a)) window.fail("expected [a, b] with a <= b");
    out.window = std::array<double, 2>{a, b};
  }
  return out;
}

}  // namespace

Scene scene_from_json(const nlohmann::ordered_json& document, const std::string& name) {
  const JsonNode root(document, name);
  const JsonNode format = root["format"];
  if (format.text() != kFormat) {
    format.fail(format.value_text() + ": expected \"" + std::string(kFormat) + "\"");
  }
  Scene scene;
  scene.scenario = root["scenario"].text();
  read_world(root["world"], scene);
  scene.robot = read_robot(root["robot"]);
  const JsonNode user = root["user"];
  scene.user = {user["radius"].positive(), user["detection_range"].optional_number()};
  scene.fov = read_fov(root["fov"]);
  for (const JsonNode& pedestrian : root["pedestrians"].items()) {
    scene.pedestrians.push_back({pedestrian["name"].text(), pedestrian["radius"].positive()});
  }
  for (const JsonNode& task : root["tasks"].items()) scene.tasks.push_back(read_task(task));
  scene.spec_start = root["spec_start"].optional_number();
  const JsonNode sim = root["sim"];
  scene.sim = {.dt = sim["dt"].positive(),
               .duration = sim["duration"].non_negative(),
               .seed = static_cast<std::uint32_t>(
                   sim["seed"].integer(0, std::numeric_limits<std::uint32_t>::max()))};
  return scene;
}

Scene parse_scene_json(const std::string& text, const std::string& name) {
  nlohmann::ordered_json document;
  try {
    document = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    throw Error(name + ": not valid JSON: " + e.what());
  }
  return scene_from_json(document, name);
}

}  // namespace cbfstl::io
