#include "cbfstl/control/step_result.hpp"

namespace cbfstl::control {

std::string_view to_string(StepStatus status) noexcept {
  switch (status) {
    case StepStatus::kSolved:
      return "solved";
    case StepStatus::kRelaxed:
      return "relaxed";
    case StepStatus::kInfeasible:
      return "infeasible";
    case StepStatus::kSolverFailure:
      return "solver_failure";
    case StepStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

std::string_view to_string(Fallback fallback) noexcept {
  switch (fallback) {
    case Fallback::kNone:
      return "none";
    case Fallback::kPeopleRelaxed:
      return "people_relaxed";
    case Fallback::kLeastViolation:
      return "least_violation";
    case Fallback::kSteppedAside:
      return "stepped_aside";
  }
  return "unknown";
}

std::string_view to_string(TermKind kind) noexcept {
  switch (kind) {
    case TermKind::kObstacles:
      return "obstacles";
    case TermKind::kPeople:
      return "people";
    case TermKind::kAnticipation:
      return "anticipation";
    case TermKind::kFieldOfView:
      return "fov";
    case TermKind::kStl:
      return "stl";
    case TermKind::kSafetyTasks:
      return "safety_tasks";
  }
  return "unknown";
}

}  // namespace cbfstl::control
