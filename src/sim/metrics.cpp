#include "cbfstl/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/chatter.hpp"
#include "cbfstl/sim/clearance.hpp"
#include "common/setting_check.hpp"
#include "sim/record_time.hpp"

namespace cbfstl::sim {
void MetricsSettings::validate() const {
  const cbfstl::internal::SettingCheck check("metrics");
  check.positive("robot_radius", robot_radius);
  check.positive("user_radius", user_radius);
  check.require(!std::isnan(view_from), "view_from", view_from, "must not be NaN");
  check.require(view_to >= view_from, "view_to", view_to, "must be >= view_from");
  check.positive("standing_speed", standing_speed);
  check.positive("intimate_distance", intimate_distance);
  check.require(std::isfinite(personal_distance) && personal_distance >= intimate_distance,
                "personal_distance", personal_distance, "must be >= intimate_distance");
  for (const int task : reach_tasks) {
    check.require(task >= 0 && task < kMaxTraceTasks, "reach_tasks[]", task,
                  "must be a task name index, >= 0 and < kMaxTraceTasks");
  }
}

Metrics compute_metrics(std::span<const TraceRecord> trace, const World& world,
                        const CrowdRecord* people, const MetricsSettings& settings) {
  settings.validate();
  if (people != nullptr) people->require_steps(trace.size(), "metrics");
  Metrics m;
  m.steps = static_cast<int>(trace.size());
  std::vector<double> step_times;

  for (std::size_t k = 0; k < trace.size(); ++k) {
    const TraceRecord& r = trace[k];
    const StepClearance c = step_clearance(
        r, world, people != nullptr ? people->step(k) : std::span<const PedestrianSample>{},
        settings.robot_radius, settings.user_radius);
    m.min_obstacle_clearance = std::min(m.min_obstacle_clearance, c.obstacle);
    m.min_pedestrian_clearance = std::min(m.min_pedestrian_clearance, c.pedestrian);
    m.min_user_clearance = std::min(m.min_user_clearance, c.user);
    if (c.min() < 0.0) ++m.collision_steps;

    m.max_planar_speed = std::max(m.max_planar_speed, r.planar_speed);
    switch (r.status) {
      case control::StepStatus::kSolved:
        break;
      case control::StepStatus::kRelaxed:
        ++m.relaxed_steps;
        break;
      case control::StepStatus::kInfeasible:
        ++m.infeasible_steps;
        break;
      case control::StepStatus::kSolverFailure:
      case control::StepStatus::kInvalidInput:
        ++m.failed_steps;
        break;
    }

    if (!std::isnan(r.step_time_us)) step_times.push_back(r.step_time_us);
  }
  m.reversal_bursts = count_reversal_bursts(trace);
  m.min_clearance =
      std::min({m.min_obstacle_clearance, m.min_pedestrian_clearance, m.min_user_clearance});
  m.user = compute_guided_user(trace, settings);
  m.in_view_ratio = m.user.in_view_ratio();
  m.path = compute_path_metrics(trace, settings);
  m.freezing = compute_freezing(trace, settings);
  m.contacts = find_contacts(trace, world, people, settings);
  m.proxemics = compute_proxemics(trace, people, settings);
  if (!step_times.empty()) {
    std::sort(step_times.begin(), step_times.end());
    m.step_time_p50_us = internal::nearest_rank(step_times, 0.50);
    m.step_time_p99_us = internal::nearest_rank(step_times, 0.99);
    m.step_time_max_us = step_times.back();
  }
  return m;
}

}  // namespace cbfstl::sim
