#pragma once
// The one visual vocabulary of the report and the video: what each thing in a run looks like
// and what it is called. The video reads these constants (src/video/palette.hpp); the report
// gets the same table as a script and a style sheet generated from it at build time
// (src/report/vocabulary_web.cpp, embedded into report.html by src/report/CMakeLists.txt), so
// that a colour or a status label changed here changes in both and cannot change in one only.
// Colours that only frame one medium (the video's dark panel, the report's chart grid) stay
// with that medium. Header-only and free of any module.

#include <array>
#include <string_view>

namespace cbfstl::internal::vocabulary {

// The signal colours: what is fine, what is strained, what failed, what waits. A meaning
// that reads as one of these (in view, solved, a task done) takes it from here.
inline constexpr unsigned kGood = 0x2f9e44;
inline constexpr unsigned kStrained = 0xf08c00;
inline constexpr unsigned kBad = 0xe03131;
inline constexpr unsigned kBroken = 0xa61e4d;
inline constexpr unsigned kIdle = 0x868e96;

/// A thing drawn in a run: its key in the report's script and style sheet (`COLORS.<key>`,
/// `--<key>`), its colour as 0xRRGGBB, and the name a legend gives it.
struct Swatch {
  std::string_view key;
  unsigned rgb;
  std::string_view label;
};

// The agents: saturated, each with a darker outline.
inline constexpr Swatch kRobot{"robot", 0xe8590c, "robot"};
inline constexpr Swatch kRobotEdge{"robotEdge", 0xa13a05, "robot outline"};
inline constexpr Swatch kUser{"user", 0x1971c2, "user"};
inline constexpr Swatch kUserEdge{"userEdge", 0x0b4b8a, "user outline"};
inline constexpr Swatch kPedestrian{"pedestrian", 0x7048e8, "pedestrian"};
inline constexpr Swatch kPedestrianEdge{"pedestrianEdge", 0x4527a0, "pedestrian outline"};
// The static scene: muted. Obstacles are filled with kObstacle, partly transparent so that the
// floor's grid shows through, and outlined like walls.
inline constexpr Swatch kObstacle{"obstacle", kIdle, "obstacle"};
inline constexpr Swatch kWall{"wall", 0x343a40, "wall"};
inline constexpr Swatch kPlace{"place", 0x2b8a3e, "place"};
inline constexpr Swatch kRegion{"region", 0x1098ad, "region"};
// The field-of-view wedge, by the row's user.in_view (the view the run recorded).
inline constexpr Swatch kInView{"inView", kGood, "user in view"};
inline constexpr Swatch kOutOfView{"outOfView", kBad, "user not in view"};
inline constexpr Swatch kNotDetected{"notDetected", 0xadb5bd, "user not detected yet"};
// A bound a signal must keep: h = 0, v_max, the wheel-speed limit.
inline constexpr Swatch kLimit{"limit", 0xc92a2a, "limit"};

inline constexpr std::array kSwatches{
    kRobot, kRobotEdge, kUser,   kUserEdge, kPedestrian, kPedestrianEdge, kObstacle,
    kWall,  kPlace,     kRegion, kInView,   kOutOfView,  kNotDetected,    kLimit};

/// A state with a name: its key (as the outputs spell it), the label shown, its colour.
struct State {
  std::string_view key;
  std::string_view label;
  unsigned rgb;
};

/// The controller's status, indexed by control::StepStatus's code (trace.csv's `status`); the
/// keys are control::to_string(StepStatus), which a test checks.
inline constexpr std::array kStatuses{
    State{"solved", "solved", kGood},
    State{"relaxed", "relaxed", kStrained},
    // The hard rows conflicted: the command is the prioritised fallback's.
    State{"infeasible", "infeasible", kBad},
    State{"solver_failure", "solver failure", kBroken},
    State{"invalid_input", "invalid input", kBroken},
};

/// A task of the specification on the spec clock: not yet in its window, in it, satisfied,
/// expired unsatisfied.
inline constexpr State kTaskWaiting{"waiting", "waiting", kIdle};
inline constexpr State kTaskActive{"active", "active", 0x339af0};
inline constexpr State kTaskDone{"done", "done", kGood};
inline constexpr State kTaskMissed{"missed", "missed", kBad};
inline constexpr std::array kTaskStates{kTaskWaiting, kTaskActive, kTaskDone, kTaskMissed};

}  // namespace cbfstl::internal::vocabulary
