#include "cbfstl/io/scenario.hpp"

#include <fstream>
#include <sstream>

#include "io/yaml_sections.hpp"

namespace cbfstl::io {
namespace internal {
namespace {

// Runs a settings struct's validate() and re-throws at the position of the value it names.
template <class S>
void validate_section(YamlContext& context, const S& settings, const std::string& section,
                      const YAML::Mark& mark) {
  try {
    settings.validate();
  } catch (const Error& e) {
    context.rethrow(e, section, mark);
  }
}

// A pose given as a place name or as [x, y, theta] / {x: , y: , theta: }.
Eigen::Vector3d read_pose_or_place(YamlContext& context, const YAML::Node& node,
                                   const std::string& path, const sim::World& world,
                                   std::string& place_name) {
  if (node.IsScalar()) {
    const std::string name = node.Scalar();
    try {
      const sim::Place& place = world.place(name);
      place_name = name;
      return {place.x, place.y, place.theta};
    } catch (const Error& e) {
      // `world.places: unknown name 'X' (did you mean 'Y'?)`: keep the reason, name the field.
      const std::string message = e.what();
      const std::size_t colon = message.find(": ");
      context.fail(node, path, colon == std::string::npos ? message : message.substr(colon + 2));
    }
  }
  return read_pose(context, node, path);
}

void read_robot(YamlContext& context, const YAML::Node& node, Scenario& scenario) {
  MapReader map(context, node, "robot");
  RobotSpec& robot = scenario.robot;
  map.choice("model", robot.model, kRobotModelNames);
  map.section("omni3", robot.omni3);
  map.section("single_integrator", robot.single_integrator);
  const YAML::Node initial = map.get("initial");
  if (initial.IsDefined()) {
    robot.initial = read_pose_or_place(context, initial, map.path_of("initial"), scenario.world,
                                       robot.initial_place);
  }
  map.finish();
  validate_section(context, robot.omni3, "robot.omni3", map.mark());
  validate_section(context, robot.single_integrator, "robot.single_integrator", map.mark());
}

void read_user(YamlContext& context, const YAML::Node& node, Scenario& scenario) {
  MapReader map(context, node, "user");
  UserSpec& user = scenario.user;
  map.section("follower", user.follower);
  map.section("detection", user.detection);
  const YAML::Node initial = map.get("initial");
  map.finish();
  validate_section(context, user.follower, "user.follower", map.mark());
  validate_section(context, user.detection, "user.detection", map.mark());
  if (initial.IsDefined()) {
    std::string place;
    const Eigen::Vector3d pose =
        read_pose_or_place(context, initial, map.path_of("initial"), scenario.world, place);
    user.initial.position = pose.head<2>();
    user.initial.heading = pose.z();
  } else {
    // Default: standing in the follower's slot, facing the way the robot faces.
    user.initial.position = sim::Follower(user.follower).slot(scenario.robot.initial);
    user.initial.heading = scenario.robot.initial.z();
  }
}

void read_controller(YamlContext& context, const YAML::Node& node, Scenario& scenario) {
  MapReader map(context, node, "controller");
  visit(map, scenario.controller);
  map.choice("obstacle_mode", scenario.obstacle_mode, kObstacleModeNames);
  map.finish();
  validate_section(context, scenario.controller, "controller", map.mark());
}

void read_sim(YamlContext& context, const YAML::Node& node, Scenario& scenario) {
  MapReader map(context, node, "sim");
  visit(map, scenario.runner);
  map.finish();
  validate_section(context, scenario.runner, "sim", map.mark());
}

Scenario load(std::string_view yaml, const std::string& file_name,
              const std::filesystem::path& base) {
  YamlContext context(file_name);
  YAML::Node document;
  try {
    document = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    context.fail_at(e.mark, "invalid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    context.fail_at(e.mark, std::string("invalid YAML: ") + e.what());
  }
  Scenario scenario;
  MapReader root(context, document, "");
  const YAML::Node name = root.get("name");
  const YAML::Node description = root.get("description");
  scenario.name = name.IsDefined() ? read_string(context, name, "name")
                                   : std::filesystem::path(file_name).stem().string();
  if (description.IsDefined()) {
    scenario.description = read_string(context, description, "description");
  }
  // Order matters: places before the poses that name them and the specification that uses
  // them.
  read_world(context, root.get("world"), scenario);
  read_robot(context, root.get("robot"), scenario);
  read_user(context, root.get("user"), scenario);
  read_pedestrians(context, root.get("pedestrians"), base, scenario);
  read_controller(context, root.get("controller"), scenario);
  read_specification(context, root.get("specification"), base, scenario);
  read_sim(context, root.get("sim"), scenario);
  root.finish();
  return scenario;
}

}  // namespace

std::filesystem::path resolve(const std::filesystem::path& base,
                              const std::filesystem::path& path) {
  if (path.is_absolute() || base.empty()) return path;
  return base / path;
}

std::string read_regular_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path.string() + ": no such " + what);
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error(path.string() + ": not a regular file (" + what + ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || !text) throw Error(path.string() + ": cannot read " + what);
  return text.str();
}

}  // namespace internal

std::unique_ptr<model::RobotModel> RobotSpec::make_model() const {
  if (model == RobotModelKind::kSingleIntegrator) {
    return std::make_unique<model::SingleIntegrator>(single_integrator);
  }
  return std::make_unique<model::Omni3>(omni3);
}

sim::RunnerInitial Scenario::initial() const { return {robot.initial, user.initial}; }

Scenario load_scenario(const std::filesystem::path& path) {
  const std::string text = internal::read_regular_file(path, "scenario file");
  Scenario scenario = internal::load(text, path.string(), path.parent_path());
  scenario.source = path;
  return scenario;
}

Scenario load_scenario_text(std::string_view yaml, std::string_view name_for_errors,
                            const std::filesystem::path& base_directory) {
  return internal::load(yaml, std::string(name_for_errors), base_directory);
}

}  // namespace cbfstl::io
