#pragma once
// The layers of a frame, drawn in this order: the static scene (once, cached), the agents,
// then the status panel. Internal to the video module.

#include <cairo.h>

#include <cstddef>
#include <vector>

#include "cbfstl/video/run_files.hpp"
#include "video/layout.hpp"

namespace cbfstl::video::internal {

/// The samples one frame shows.
struct FrameSamples {
  double time = 0.0;       // the frame's time [s]
  std::size_t trace = 0;   // trace.csv row
  std::size_t people = 0;  // people.csv row (meaningless without pedestrians)
};

/// How a task ended: the first row with done = 1, and whether its predicate held there.
struct TaskOutcome {
  std::size_t done_at = 0;
  bool ever_done = false;
  bool satisfied = false;
};

[[nodiscard]] std::vector<TaskOutcome> task_outcomes(const RunSignals& signals);

/// Background, floor and grid, regions, obstacles, walls, places, names, scale bar, the
/// panel's background: everything that does not move.
void draw_scene(cairo_t* cr, const io::Scene& scene, const Layout& layout);

/// Trails, FOV wedge, pedestrians, user and robot at `samples`. `trail_seconds` 0 = whole run.
void draw_agents(cairo_t* cr, const RunFiles& run, const Layout& layout,
                 const FrameSamples& samples, double trail_seconds);

/// Time, spec clock, controller status, user in view, tasks with their windows, legend.
void draw_status_panel(cairo_t* cr, const RunFiles& run, const Layout& layout,
                       const FrameSamples& samples, const std::vector<TaskOutcome>& outcomes);

}  // namespace cbfstl::video::internal
