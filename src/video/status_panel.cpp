// The status panel on the right of every frame: the time, the spec clock, the controller's
// status, whether the user is in view, each task's state on a shared spec-clock axis, and a
// legend of the colours.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <string_view>

#include "video/cairo_draw.hpp"
#include "video/layers.hpp"

namespace cbfstl::video::internal {
namespace {

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// A task window as `[25, 80] s` (%g: the shortest of 25, 2.5, 0.25; an open end is `inf`).
std::string window_text(const std::array<double, 2>& window) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "[%g, %g] s", window[0], window[1]);
  return buffer;
}

struct StatusStyle {
  std::string_view text;
  Rgb colour;
};

namespace v = cbfstl::internal::vocabulary;

StatusStyle style_of(const v::State& state) { return {state.label, hex(state.rgb)}; }

// trace.csv's `status`: a control::StepStatus code, named by the shared vocabulary.
StatusStyle controller_status(double code) {
  if (!(code >= 0.0 && code < static_cast<double>(v::kStatuses.size()))) {
    return {"unknown status", hex(v::kStatuses.back().rgb)};  // as alarming as the last
  }
  return style_of(v::kStatuses[static_cast<std::size_t>(code)]);
}

StatusStyle task_state(const TaskSignals& task, const TaskOutcome& outcome, std::size_t i) {
  if (task.done[i] != 0.0) return style_of(outcome.satisfied ? v::kTaskDone : v::kTaskMissed);
  if (task.active[i] != 0.0) return style_of(v::kTaskActive);
  return style_of(v::kTaskWaiting);
}

void dot(cairo_t* cr, double x, double y, double r, Rgb colour) {
  circle(cr, x, y, r);
  set_colour(cr, colour);
  cairo_fill(cr);
}

void rule(cairo_t* cr, double x0, double x1, double y) {
  set_colour(cr, palette::kPanelRule);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, x0, std::round(y) + 0.5);
  cairo_line_to(cr, x1, std::round(y) + 0.5);
  cairo_stroke(cr);
}

// A label: value row, the value with a coloured dot.
void status_row(cairo_t* cr, const Layout& l, double x, double value_x, double y, const char* label,
                const StatusStyle& value) {
  const double u = l.ui;
  font(cr, 13.0 * u);
  set_colour(cr, palette::kTextDim);
  text(cr, label, x, y);
  dot(cr, value_x + 5.0 * u, y - 4.5 * u, 5.0 * u, value.colour);
  set_colour(cr, palette::kText);
  font(cr, 13.0 * u, Weight::kBold);
  text(cr, value.text, value_x + 16.0 * u, y);
}

double draw_clock(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s,
                  double x, double y) {
  const double u = l.ui;
  const RunSignals& sig = run.signals();
  font(cr, 12.0 * u, Weight::kBold);
  set_colour(cr, palette::kTextDim);
  text(cr, "SCENARIO  " + run.scene().scenario, x, y);
  y += 36.0 * u;
  font(cr, 28.0 * u, Weight::kBold, true);
  set_colour(cr, palette::kText);
  text(cr, format("t = %.2f s", s.time), x, y);
  y += 24.0 * u;
  font(cr, 13.0 * u, Weight::kNormal, true);
  set_colour(cr, palette::kTextDim);
  const double clock = sig.spec_clock[s.trace];
  text(cr, std::isfinite(clock) ? format("spec clock %.2f s", clock) : "spec clock: no user yet", x,
       y);
  return y;
}

double draw_tasks(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s,
                  const std::vector<TaskOutcome>& outcomes, double x0, double x1, double y,
                  double y_max) {
  const double u = l.ui;
  const io::Scene& scene = run.scene();
  const RunSignals& sig = run.signals();
  font(cr, 11.0 * u, Weight::kBold);
  set_colour(cr, palette::kTextDim);
  text(cr, scene.tasks.empty() ? "TASKS  (none)" : "TASKS", x0, y);

  // One spec-clock axis for every task's window, so that their order in time can be seen.
  double axis_end = 0.0;
  for (const io::SceneTask& task : scene.tasks) {
    if (!task.window) continue;
    const double b = (*task.window)[1];  // an open window counts with its start
    axis_end = std::max(axis_end, std::isfinite(b) ? b : (*task.window)[0]);
  }
  const double clock = sig.spec_clock[s.trace];
  const double row_h = 52.0 * u;
  for (std::size_t k = 0; k < scene.tasks.size(); ++k) {
    if (y + row_h > y_max) {
      font(cr, 11.0 * u);
      set_colour(cr, palette::kTextDim);
      text(cr, "+ " + std::to_string(scene.tasks.size() - k) + " more", x0, y + 18.0 * u);
      break;
    }
    const io::SceneTask& task = scene.tasks[k];
    const StatusStyle state = task_state(sig.tasks[k], outcomes[k], s.trace);
    y += 22.0 * u;
    // State pill, name, window.
    font(cr, 10.0 * u, Weight::kBold);
    const double pill_w = 56.0 * u, pill_h = 15.0 * u;
    rounded_rectangle(cr, x0, y - 11.5 * u, pill_w, pill_h, 7.5 * u);
    set_colour(cr, state.colour);
    cairo_fill(cr);
    set_colour(cr, palette::kPanel);
    text(cr, state.text, x0 + 0.5 * pill_w, y, Align::kCentre);
    font(cr, 10.5 * u, Weight::kNormal, true);
    set_colour(cr, palette::kTextDim);
    const double window_w =
        task.window ? text(cr, window_text(*task.window), x1, y, Align::kRight) : 0.0;
    font(cr, 13.0 * u, Weight::kBold);
    set_colour(cr, palette::kText);
    const double name_x = x0 + pill_w + 8.0 * u;
    text(cr, fit_text(cr, task.name, x1 - window_w - 8.0 * u - name_x), name_x, y);
    // The task's formula.
    y += 16.0 * u;
    font(cr, 10.5 * u);
    set_colour(cr, palette::kTextDim);
    text(cr, fit_text(cr, task.text, x1 - x0), x0, y);
    // Its window on the axis, and where the spec clock is now.
    y += 9.0 * u;
    if (task.window && axis_end > 0.0) {
      const double w = x1 - x0;
      const double a = x0 + w * std::clamp((*task.window)[0] / axis_end, 0.0, 1.0);
      const double b = x0 + w * std::clamp((*task.window)[1] / axis_end, 0.0, 1.0);
      set_colour(cr, palette::kPanelRule);
      cairo_rectangle(cr, x0, y - 1.5 * u, w, 3.0 * u);
      cairo_fill(cr);
      set_colour(cr, state.colour, 0.9);
      cairo_rectangle(cr, a, y - 2.5 * u, std::max(2.0 * u, b - a), 5.0 * u);
      cairo_fill(cr);
      if (std::isfinite(clock)) {
        const double c = x0 + w * std::clamp(clock / axis_end, 0.0, 1.0);
        set_colour(cr, palette::kText);
        cairo_rectangle(cr, c - 1.0 * u, y - 5.0 * u, 2.0 * u, 10.0 * u);
        cairo_fill(cr);
      }
    }
    y += 5.0 * u;
  }
  if (axis_end > 0.0 && !scene.tasks.empty()) {
    // The axis the window bars share: spec-clock seconds from 0 to the last deadline.
    y += 12.0 * u;
    font(cr, 9.5 * u, Weight::kNormal, true);
    set_colour(cr, palette::kTextDim);
    text(cr, "0 s", x0, y);
    text(cr, "spec clock", 0.5 * (x0 + x1), y, Align::kCentre);
    text(cr, format("%g s", axis_end), x1, y, Align::kRight);
  }
  return y;
}

// Legend swatches, two per row.
void draw_legend(cairo_t* cr, const Layout& l, double x0, double x1, double y) {
  const double u = l.ui;
  const double col = 0.5 * (x1 - x0);
  const double r = 5.5 * u;
  struct Item {
    std::string_view label;
    int kind;  // 0 disc, 1 wedge, 2 dashed ring, 3 arrow
    Rgb colour;
  };
  const auto swatch = [](const v::Swatch& s, int kind) { return Item{s.label, kind, hex(s.rgb)}; };
  const Item items[] = {
      swatch(v::kRobot, 0),
      swatch(v::kUser, 0),
      swatch(v::kPedestrian, 0),
      {"safety radius", 2, palette::kRobotEdge},
      swatch(v::kInView, 1),
      swatch(v::kOutOfView, 1),
      {"velocity (1 s)", 3, palette::kRobotEdge},
  };
  font(cr, 11.0 * u, Weight::kBold);
  set_colour(cr, palette::kTextDim);
  text(cr, "LEGEND", x0, y);
  y += 20.0 * u;
  for (std::size_t k = 0; k < std::size(items); ++k) {
    const Item& item = items[k];
    const double x = x0 + (k % 2 == 0 ? 0.0 : col);
    const double yy = y + static_cast<double>(k / 2) * 19.0 * u;
    const double cx = x + r, cy = yy - 4.0 * u;
    switch (item.kind) {
      case 0:
        dot(cr, cx, cy, r, item.colour);
        break;
      case 1:
        cairo_move_to(cr, cx - r, cy + r);
        cairo_arc(cr, cx - r, cy + r, 2.2 * r, -0.5 * std::numbers::pi, 0.0);
        cairo_close_path(cr);
        set_colour(cr, item.colour, 0.55);
        cairo_fill(cr);
        break;
      case 2:
        circle(cr, cx, cy, r);
        set_colour(cr, palette::kText, 0.9);
        cairo_set_line_width(cr, 1.2 * u);
        dashes(cr, 2.5 * u, 2.0 * u);
        cairo_stroke(cr);
        dashes(cr, 0.0, 0.0);
        break;
      default:
        set_colour(cr, palette::kText);
        cairo_set_line_width(cr, 1.5 * u);
        arrow(cr, cx - r, cy, cx + r + 2.0 * u, cy, 5.0 * u);
        break;
    }
    font(cr, 11.0 * u);
    set_colour(cr, palette::kText);
    text(cr, item.label, x + 2.0 * r + 8.0 * u, yy);
  }
}

}  // namespace

std::vector<TaskOutcome> task_outcomes(const RunSignals& signals) {
  std::vector<TaskOutcome> out;
  for (const TaskSignals& task : signals.tasks) {
    TaskOutcome outcome;
    for (std::size_t i = 0; i < task.done.size(); ++i) {
      if (task.done[i] != 0.0) {
        // docs/outputs.md: done means satisfied *or expired*; the predicate's value at that
        // row tells which.
        outcome = {i, true, task.robustness[i] >= 0.0};
        break;
      }
    }
    out.push_back(outcome);
  }
  return out;
}

void draw_status_panel(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s,
                       const std::vector<TaskOutcome>& outcomes) {
  const double u = l.ui;
  const double x0 = l.panel.x + 18.0 * u, x1 = l.panel.x + l.panel.w - 18.0 * u;
  double y = draw_clock(cr, run, l, s, x0, l.panel.y + 30.0 * u);
  y += 16.0 * u;
  rule(cr, x0, x1, y);
  y += 24.0 * u;
  const RunSignals& sig = run.signals();
  const double value_x = x0 + 92.0 * u;
  status_row(cr, l, x0, value_x, y, "controller", controller_status(sig.status[s.trace]));
  if (run.scene().fov.enabled) {
    y += 22.0 * u;
    const bool inside = run.user_in_view(s.trace);
    status_row(cr, l, x0, value_x, y, "user",
               inside ? StatusStyle{"in view", palette::kInView}
                      : StatusStyle{"not in view", palette::kOutOfView});
  }
  y += 16.0 * u;
  rule(cr, x0, x1, y);
  y += 24.0 * u;
  const double legend_h = 100.0 * u;
  const double legend_y = l.panel.y + l.panel.h - legend_h;
  draw_tasks(cr, run, l, s, outcomes, x0, x1, y, legend_y - 12.0 * u);
  rule(cr, x0, x1, legend_y - 8.0 * u);
  draw_legend(cr, l, x0, x1, legend_y + 12.0 * u);
}

}  // namespace cbfstl::video::internal
