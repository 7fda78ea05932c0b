// summary.json back into the typed RunSummary (cbfstl/io/outputs/summary_json.hpp): every value
// the writer writes, each checked, errors naming the file, the field and the value. The values
// the writer derives (passed, expect.met) are not read: summary_document derives them again.

#include <limits>
#include <string_view>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "io/outputs/json_node.hpp"

namespace cbfstl::io {
namespace {

using internal::JsonNode;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long long kMaxCount = std::numeric_limits<int>::max();

// A number the writer writes as null when it is not finite, read back as the field's value for
// "none": NaN (undefined) unless the field says +inf (nothing there, no bound).
double number_or(const JsonNode& node, double none = kNaN) {
  return node.optional_number().value_or(none);
}
int count(const JsonNode& node) { return static_cast<int>(node.integer(0, kMaxCount)); }

// The enumerator of E in [0, size) whose to_string is the node's text.
template <typename E>
E enumerator(const JsonNode& node, int size) {
  const std::string name = node.text();
  for (int k = 0; k < size; ++k) {
    if (to_string(static_cast<E>(k)) == name) return static_cast<E>(k);
  }
  node.fail(node.value_text() + ": not a known name (docs/outputs.md)");
}

void read_stl(const JsonNode& stl, RunSummary& s) {
  const JsonNode specification = stl["specification"];
  s.specification = specification.null() ? std::string() : specification.text();
  s.spec_start_s = stl["evaluated_at_s"].optional_number();
  s.robustness = number_or(stl["robustness"]);
  s.satisfied = stl["satisfied"].boolean();
  for (const JsonNode& c : stl["conjuncts"].items()) {
    s.conjuncts.push_back({c["text"].text(), number_or(c["robustness"]), c["satisfied"].boolean()});
  }
  for (const JsonNode& t : stl["tasks"].items()) {
    s.tasks.push_back({t["name"].text(), t["source"].text(), number_or(t["robustness"]),
                       t["satisfied"].boolean(), t["completion_time_s"].optional_number()});
  }
}

void read_navigation(const JsonNode& n, RunSummary& s) {
  sim::PathMetrics& p = s.metrics.path;
  s.success = n["success"].boolean();
  s.time_to_goal_s = n["time_to_goal_s"].optional_number();
  const JsonNode path = n["path"];
  p.from = number_or(path["from_s"]);
  p.to = number_or(path["to_s"]);
  p.length = path["length_m"].non_negative();
  p.efficiency = number_or(path["efficiency"]);
  p.irregularity = number_or(path["irregularity_rad_per_m"]);
  p.jerk_mean = number_or(n["jerk_mps3"]["mean"]);
  p.jerk_max = number_or(n["jerk_mps3"]["max"]);
  s.metrics.freezing.time = n["freezing"]["time_s"].non_negative();
  s.metrics.freezing.longest = n["freezing"]["longest_s"].non_negative();
}

void read_contacts(const JsonNode& j, sim::ContactMetrics& c) {
  for (int cause = 0; cause < sim::kNumContactCauses; ++cause) {
    const std::string key(sim::to_string(static_cast<sim::ContactCause>(cause)));
    c.pedestrian_by_cause[static_cast<std::size_t>(cause)] = count(j["pedestrians"][key.c_str()]);
  }
  c.user = count(j["user"]);
  c.obstacle = count(j["obstacles"]);
  c.robot_caused = count(j["robot_caused"]);
  constexpr int kClearanceTargets = static_cast<int>(sim::ClearanceTo::kUser) + 1;
  constexpr int kStatuses = static_cast<int>(control::StepStatus::kInvalidInput) + 1;
  for (const JsonNode& o : j["list"].items()) {
    sim::Contact contact;
    contact.with = enumerator<sim::ClearanceTo>(o["with"], kClearanceTargets);
    contact.person = o["person"].null() ? -1 : count(o["person"]);
    contact.obstacle = o["obstacle"].null() ? std::string() : o["obstacle"].text();
    contact.cause = enumerator<sim::ContactCause>(o["class"], sim::kNumContactCauses);
    contact.start_time = number_or(o["start_s"]);
    contact.duration = number_or(o["duration_s"]);
    contact.steps = count(o["steps"]);
    contact.robot_speed = number_or(o["robot_speed_mps"]);
    contact.status = enumerator<control::StepStatus>(o["status"], kStatuses);
    contact.min_clearance = number_or(o["min_clearance_m"]);
    c.contacts.push_back(std::move(contact));
  }
}

void read_proxemics(const JsonNode& j, sim::Metrics& m) {
  for (auto [key, space] : {std::pair{"intimate", &m.proxemics.intimate},
                            std::pair{"personal", &m.proxemics.personal}}) {
    const JsonNode o = j[key];
    space->radius = o["radius_m"].non_negative();
    space->time = o["time_s"].non_negative();
    space->people = count(o["people"]);
  }
  m.proxemics.min_centre_distance = number_or(j["min_distance_to_people_m"]["centre"], kInf);
}

void read_user(const JsonNode& j, sim::GuidedUserMetrics& u) {
  const JsonNode out = j["out_of_view_s"];
  u.out_of_view_time = out["total"].non_negative();
  u.too_close_time = out["too_close"].non_negative();
  u.too_far_time = out["too_far"].non_negative();
  u.outside_sector_time = out["outside_sector"].non_negative();
  const JsonNode distance = j["distance_m"];
  u.distance_min = number_or(distance["min"]);
  u.distance_mean = number_or(distance["mean"]);
  u.distance_max = number_or(distance["max"]);
  u.distance_p90 = number_or(distance["p90"]);
}

}  // namespace

RunSummary summary_from_json(const nlohmann::ordered_json& document, const std::string& name) {
  const JsonNode root(document, name);
  RunSummary s;
  sim::Metrics& m = s.metrics;
  s.scenario = root["scenario"].text();
  s.seed = static_cast<std::uint32_t>(
      root["seed"].integer(0, std::numeric_limits<std::uint32_t>::max()));
  s.version = root["cbfstl_version"].text();
  const JsonNode expect = root["expect"];
  s.expect.outcome = enumerator<ExpectedOutcome>(expect["outcome"],
                                                 static_cast<int>(ExpectedOutcome::kStress) + 1);
  s.expect.reason = expect["reason"].text();
  m.steps = count(root["steps"]);
  s.duration_s = root["duration_s"].non_negative();
  s.pedestrian_model = root["pedestrians"]["model"].text();
  read_stl(root["stl"], s);

  const JsonNode safety = root["safety"];
  m.min_clearance = number_or(safety["min_clearance_m"], kInf);
  m.min_obstacle_clearance = number_or(safety["min_obstacle_clearance_m"], kInf);
  m.min_pedestrian_clearance = number_or(safety["min_pedestrian_clearance_m"], kInf);
  m.min_user_clearance = number_or(safety["min_user_clearance_m"], kInf);
  m.collision_steps = count(safety["collisions"]);
  m.max_planar_speed = root["speed"]["max_mps"].non_negative();
  s.speed_cap_mps = number_or(root["speed"]["cap_mps"], kInf);

  const JsonNode fov = root["fov"];
  m.in_view_ratio = number_or(fov["in_view_ratio"]);
  s.guiding_from_s = number_or(fov["from_s"]);
  s.guiding_to_s = number_or(fov["to_s"], kInf);
  s.guiding_phase = fov["phase"].text();
  s.view_required = fov["required"].boolean();

  const JsonNode controller = root["controller"];
  m.relaxed_steps = count(controller["relaxed_steps"]);
  m.infeasible_steps = count(controller["infeasible_steps"]);
  m.reversal_bursts = count(controller["reversal_bursts"]);
  m.failed_steps = count(controller["failed_steps"]);
  m.step_time_p50_us = number_or(controller["step_time_us"]["p50"]);
  m.step_time_p99_us = number_or(controller["step_time_us"]["p99"]);
  m.step_time_max_us = number_or(controller["step_time_us"]["max"]);

  read_navigation(root["navigation"], s);
  read_contacts(root["contacts"], m.contacts);
  read_proxemics(root["proxemics"], m);
  read_user(root["user"], m.user);
  return s;
}

}  // namespace cbfstl::io
