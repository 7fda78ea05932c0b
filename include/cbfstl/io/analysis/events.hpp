#pragma once
/// \file
/// The notable moments of a run, found in its trace: detection, task transitions, changes of
/// the controller's status, collisions. Written as events.json by
/// cbfstl/io/outputs/events_json.hpp.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "cbfstl/sim/crowd_record.hpp"
#include "cbfstl/sim/metrics.hpp"
#include "cbfstl/sim/trace.hpp"
#include "cbfstl/sim/world.hpp"

namespace cbfstl::io {

enum class EventKind {
  kUserDetected,       ///< the first step with the user detected (the spec clock starts)
  kTaskActivated,      ///< a task entry turns active
  kTaskCompleted,      ///< a task entry turns done (satisfied or expired: see robustness)
  kRelaxationStarted,  ///< the status becomes kRelaxed
  kRelaxationEnded,    ///< the status stops being kRelaxed
  kInfeasibleStep,     ///< a step with status kInfeasible (one event per step)
  kSolverFailure,      ///< a step with status kSolverFailure (one event per step)
  kInvalidInput,       ///< a step with status kInvalidInput (one event per step)
  /// a contact starts (sim::find_contacts: one per obstacle, pedestrian or user contact, also
  /// when another contact is still open), with its party, class, robot speed and end
  kCollisionStarted,
  kEscapeStarted,  ///< the controller starts leading a standstill escape (control::Liveness)
  kEscapeEnded,    ///< the escape ends
  /// a step that violated a hard safety task's row (one event per step), naming the task
  kSafetyTaskRelaxed,  // keep last: kNumEventKinds counts up to it
};
inline constexpr int kNumEventKinds = static_cast<int>(EventKind::kSafetyTaskRelaxed) + 1;

/// The name used in events.json, e.g. "task_completed".
[[nodiscard]] std::string_view to_string(EventKind kind) noexcept;
/// The kind with that name (to_string's inverse); none for an unknown name.
[[nodiscard]] std::optional<EventKind> event_kind_named(std::string_view name) noexcept;

/// One named detail of an event: a number (non-finite ones are written as null and read back
/// as NaN) or a text.
struct EventDetail {
  std::string key;
  std::variant<double, std::string> value;
  bool operator==(const EventDetail&) const = default;
};

struct Event {
  double time = 0.0;  ///< the record's time [s]
  int step = 0;       ///< the record's index in the trace
  EventKind kind = EventKind::kUserDetected;
  std::vector<EventDetail> details;  ///< per kind, listed in docs/outputs.md
  bool operator==(const Event&) const = default;
};

/// The events of a trace, in step order and, within a step, in EventKind order (tasks in name
/// index order). A state at the first record counts as a transition (a task active from the
/// start is activated at step 0). Clearances are those of sim::compute_metrics: robot surface
/// to obstacle, pedestrian and user surfaces with the radii of `settings`; the pedestrians at step
/// k are people->step(k) (null: none). Throws cbfstl::Error for a task entry whose name index is
/// not in `task_names`, or a record whose steps do not match the trace.
[[nodiscard]] std::vector<Event> extract_events(std::span<const sim::TraceRecord> trace,
                                                std::span<const std::string> task_names,
                                                const sim::World& world,
                                                const sim::CrowdRecord* people,
                                                const sim::MetricsSettings& settings = {});

}  // namespace cbfstl::io
