#include "cbfstl/io/analysis/events.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "cbfstl/sim/contacts.hpp"
#include "io/analysis/task_entries.hpp"

namespace cbfstl::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TaskState {
  bool active = false;
  bool done = false;
};

// A text detail, or null (a NaN number) where it does not apply.
EventDetail text_or_null(std::string key, const std::string& text) {
  if (text.empty()) return {std::move(key), kNaN};
  return {std::move(key), text};
}

std::vector<EventDetail> collision_details(const sim::Contact& c) {
  return {{"with", std::string(sim::to_string(c.with))},
          {"person", c.person >= 0 ? static_cast<double>(c.person) : kNaN},
          text_or_null("obstacle", c.obstacle),
          {"class", std::string(sim::to_string(c.cause))},
          {"clearance_m", c.onset_clearance},
          {"min_clearance_m", c.min_clearance},
          {"robot_speed_mps", c.robot_speed},
          {"status", std::string(control::to_string(c.status))},
          {"end_s", c.end_time()},
          {"duration_s", c.duration},
          {"steps", static_cast<double>(c.steps)}};
}

}  // namespace

std::string_view to_string(EventKind kind) noexcept {
  switch (kind) {
    case EventKind::kUserDetected:
      return "user_detected";
    case EventKind::kTaskActivated:
      return "task_activated";
    case EventKind::kTaskCompleted:
      return "task_completed";
    case EventKind::kRelaxationStarted:
      return "relaxation_started";
    case EventKind::kRelaxationEnded:
      return "relaxation_ended";
    case EventKind::kInfeasibleStep:
      return "infeasible_step";
    case EventKind::kSolverFailure:
      return "solver_failure";
    case EventKind::kInvalidInput:
      return "invalid_input";
    case EventKind::kCollisionStarted:
      return "collision_started";
    case EventKind::kEscapeStarted:
      return "escape_started";
    case EventKind::kEscapeEnded:
      return "escape_ended";
    case EventKind::kSafetyTaskRelaxed:
      return "safety_task_relaxed";
  }
  return "unknown";
}

std::optional<EventKind> event_kind_named(std::string_view name) noexcept {
  for (int k = 0; k < kNumEventKinds; ++k) {
    if (to_string(static_cast<EventKind>(k)) == name) return static_cast<EventKind>(k);
  }
  return std::nullopt;
}

std::vector<Event> extract_events(std::span<const sim::TraceRecord> trace,
                                  std::span<const std::string> task_names, const sim::World& world,
                                  const sim::CrowdRecord* people,
                                  const sim::MetricsSettings& settings) {
  settings.validate();
  if (people != nullptr) people->require_steps(trace.size(), "events");
  std::vector<Event> events;
  std::vector<TaskState> previous(task_names.size());
  std::vector<TaskState> current(task_names.size());
  std::vector<const sim::TaskEntry*> entries(task_names.size());
  bool detected = false;
  bool relaxed = false;
  double relaxed_since = 0.0;
  bool escaping = false;
  double escaping_since = 0.0;
  // One collision event per contact, as the metrics count them (sim::find_contacts): contacts
  // with different things that overlap in time each get theirs.
  const sim::ContactMetrics contacts = sim::find_contacts(trace, world, people, settings);
  std::size_t next_contact = 0;

  for (std::size_t k = 0; k < trace.size(); ++k) {
    const sim::TraceRecord& r = trace[k];
    const auto add = [&](EventKind kind, std::vector<EventDetail> details) {
      events.push_back({r.time, static_cast<int>(k), kind, std::move(details)});
    };

    if (r.detected && !detected) {
      add(EventKind::kUserDetected, {{"distance_m", r.user_distance},
                                     {"user_x", r.user_position.x()},
                                     {"user_y", r.user_position.y()}});
    }
    detected = r.detected;

    std::fill(current.begin(), current.end(), TaskState{});
    std::fill(entries.begin(), entries.end(), nullptr);
    for (const sim::TaskEntry& entry : internal::task_entries(k, r, task_names.size())) {
      const auto i = static_cast<std::size_t>(entry.name_index);
      current[i] = {entry.active, entry.done};
      entries[i] = &entry;
    }
    for (std::size_t i = 0; i < current.size(); ++i) {
      if (current[i].active && !previous[i].active) {
        add(EventKind::kTaskActivated, {{"task", task_names[i]},
                                        {"gamma", entries[i]->gamma},
                                        {"robustness", entries[i]->robustness}});
      }
    }
    for (std::size_t i = 0; i < current.size(); ++i) {
      if (current[i].done && !previous[i].done) {
        add(EventKind::kTaskCompleted,
            {{"task", task_names[i]}, {"robustness", entries[i]->robustness}});
      }
    }
    previous.swap(current);

    const bool relaxed_now = r.status == control::StepStatus::kRelaxed;
    if (relaxed_now && !relaxed) {
      relaxed_since = r.time;
      add(EventKind::kRelaxationStarted, {{"slack_stl", r.stl_slack},
                                          {"slack_fov", r.fov_slack},
                                          {"active", std::string(r.active())}});
    } else if (!relaxed_now && relaxed) {
      add(EventKind::kRelaxationEnded, {{"duration_s", r.time - relaxed_since},
                                        {"status", std::string(control::to_string(r.status))}});
    }
    relaxed = relaxed_now;

    if (r.escaping && !escaping) {
      escaping_since = r.time;
      add(EventKind::kEscapeStarted, {{"robot_x", r.robot.x()}, {"robot_y", r.robot.y()}});
    } else if (!r.escaping && escaping) {
      add(EventKind::kEscapeEnded, {{"duration_s", r.time - escaping_since},
                                    {"robot_x", r.robot.x()},
                                    {"robot_y", r.robot.y()}});
    }
    escaping = r.escaping;

    switch (r.status) {
      case control::StepStatus::kInfeasible:
        add(EventKind::kInfeasibleStep, {{"active", std::string(r.active())}});
        break;
      case control::StepStatus::kSolverFailure:
        add(EventKind::kSolverFailure, {{"iterations", static_cast<double>(r.iterations)}});
        break;
      case control::StepStatus::kInvalidInput:
        add(EventKind::kInvalidInput, {});
        break;
      case control::StepStatus::kSolved:
      case control::StepStatus::kRelaxed:
        break;
    }
    const auto relaxed_task = static_cast<std::size_t>(r.relaxed_safety_task);
    if (r.relaxed_safety_task >= 0 && relaxed_task < task_names.size()) {
      add(EventKind::kSafetyTaskRelaxed,
          {{"task", task_names[relaxed_task]}, {"violation", r.safety_task_violation}});
    }

    for (; next_contact < contacts.contacts.size() &&
           contacts.contacts[next_contact].start_step == static_cast<int>(k);
         ++next_contact) {
      add(EventKind::kCollisionStarted, collision_details(contacts.contacts[next_contact]));
    }
  }
  return events;
}

}  // namespace cbfstl::io
