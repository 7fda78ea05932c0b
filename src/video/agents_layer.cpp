// The moving part of a frame: trails, the FOV wedge, pedestrians, the user and the robot.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cbfstl/video/frame_timeline.hpp"
#include "video/cairo_draw.hpp"
#include "video/layers.hpp"

namespace cbfstl::video::internal {
namespace {

// Trails are drawn through one sample every kTrailStep seconds: smooth at video scale, and a
// bounded cost per frame however fine the simulation period is.
constexpr double kTrailStep = 0.1;        // [s]
constexpr double kPedestrianTrail = 4.0;  // [s] of history behind each pedestrian
// Velocity arrows show where an agent would be this long from now at its current velocity.
constexpr double kArrowHorizon = 1.0;  // [s]
// Without a distance band the wedge is drawn this far (or to the detection range).
constexpr double kDefaultWedgeLength = 3.0;  // [m]

std::size_t trail_stride(const io::Scene& scene) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kTrailStep / scene.sim.dt)));
}

void trail(cairo_t* cr, const Layout& l, std::span<const double> x, std::span<const double> y,
           std::size_t first, std::size_t last, std::size_t stride) {
  if (last <= first) return;
  const auto [x0, y0] = l.px(x[first], y[first]);
  cairo_move_to(cr, x0, y0);
  for (std::size_t k = first + stride; k < last; k += stride) {
    const auto [xk, yk] = l.px(x[k], y[k]);
    cairo_line_to(cr, xk, yk);
  }
  const auto [xn, yn] = l.px(x[last], y[last]);
  cairo_line_to(cr, xn, yn);
  cairo_stroke(cr);
}

void draw_trails(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s,
                 double trail_seconds) {
  const RunSignals& sig = run.signals();
  const std::size_t stride = trail_stride(run.scene());
  const std::size_t first =
      trail_seconds > 0.0 ? previous_sample(sig.time, s.time - trail_seconds) : 0;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, 2.0 * l.ui);
  set_colour(cr, palette::kUser, 0.35);
  trail(cr, l, sig.user_x, sig.user_y, first, s.trace, stride);
  set_colour(cr, palette::kRobot, 0.5);
  trail(cr, l, sig.robot_x, sig.robot_y, first, s.trace, stride);

  if (sig.people_time.empty()) return;
  const std::size_t people_first = previous_sample(sig.people_time, s.time - kPedestrianTrail);
  cairo_set_line_width(cr, 1.5 * l.ui);
  set_colour(cr, palette::kPedestrian, 0.45);
  for (const PedestrianSignals& p : sig.pedestrians) {
    if (p.present[s.people] == 0.0) continue;
    // Only the stretch since the pedestrian (re)appeared: no line from where it was absent.
    std::size_t from = s.people;
    while (from > people_first && p.present[from - 1] != 0.0) --from;
    trail(cr, l, p.x, p.y, from, s.people, stride);
  }
}

void draw_fov(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s) {
  const io::Scene& scene = run.scene();
  if (!scene.fov.enabled) return;
  const RunSignals& sig = run.signals();
  const std::size_t i = s.trace;
  const bool inside = run.user_in_view(i);
  const Rgb colour = inside ? palette::kInView : palette::kOutOfView;
  const double far = scene.fov.distance_band
                         ? scene.fov.max_distance
                         : scene.user.detection_range.value_or(kDefaultWedgeLength);
  const double near = scene.fov.distance_band ? scene.fov.min_distance : 0.0;
  const auto [cx, cy] = l.px(sig.robot_x[i], sig.robot_y[i]);
  // World angles turn counter-clockwise; with y down, pixel angles are their negatives.
  const double centre = -(sig.robot_theta[i] + scene.fov.bearing);
  const double a0 = centre - 0.5 * scene.fov.width, a1 = centre + 0.5 * scene.fov.width;
  cairo_new_path(cr);
  cairo_arc(cr, cx, cy, l.len(far), a0, a1);
  if (near > 0.0) {
    cairo_arc_negative(cr, cx, cy, l.len(near), a1, a0);
  } else {
    cairo_line_to(cr, cx, cy);
  }
  cairo_close_path(cr);
  set_colour(cr, colour, 0.20);
  cairo_fill_preserve(cr);
  set_colour(cr, colour, 0.75);
  cairo_set_line_width(cr, 1.5 * l.ui);
  cairo_stroke(cr);
}

void draw_body(cairo_t* cr, const Layout& l, double x, double y, double radius, Rgb fill,
               Rgb edge) {
  const auto [px, py] = l.px(x, y);
  circle(cr, px, py, std::max(2.0 * l.ui, l.len(radius)));
  set_colour(cr, fill);
  cairo_fill_preserve(cr);
  set_colour(cr, edge);
  cairo_set_line_width(cr, 1.5 * l.ui);
  cairo_stroke(cr);
}

void safety_ring(cairo_t* cr, const Layout& l, double x, double y, double radius, Rgb colour) {
  const auto [px, py] = l.px(x, y);
  circle(cr, px, py, l.len(radius));
  set_colour(cr, colour, 0.7);
  cairo_set_line_width(cr, 1.2 * l.ui);
  dashes(cr, 4.0 * l.ui, 3.0 * l.ui);
  cairo_stroke(cr);
  dashes(cr, 0.0, 0.0);
}

void velocity_arrow(cairo_t* cr, const Layout& l, double x, double y, double vx, double vy,
                    Rgb colour) {
  const auto [x0, y0] = l.px(x, y);
  const auto [x1, y1] = l.px(x + kArrowHorizon * vx, y + kArrowHorizon * vy);
  set_colour(cr, colour);
  cairo_set_line_width(cr, 2.0 * l.ui);
  arrow(cr, x0, y0, x1, y1, 8.0 * l.ui);
}

void draw_pedestrians(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s) {
  const io::Scene& scene = run.scene();
  const RunSignals& sig = run.signals();
  for (std::size_t k = 0; k < sig.pedestrians.size(); ++k) {
    const PedestrianSignals& p = sig.pedestrians[k];
    const std::size_t j = s.people;
    if (p.present[j] == 0.0) continue;
    const double radius = scene.pedestrians[k].radius;
    safety_ring(cr, l, p.x[j], p.y[j], radius + scene.robot.person_margin,
                palette::kPedestrianEdge);
    draw_body(cr, l, p.x[j], p.y[j], radius, palette::kPedestrian, palette::kPedestrianEdge);
    velocity_arrow(cr, l, p.x[j], p.y[j], p.vx[j], p.vy[j], palette::kPedestrianEdge);
  }
}

// A short tick from the centre to the rim along `heading` [rad, world frame].
void heading_tick(cairo_t* cr, const Layout& l, double x, double y, double heading, double radius,
                  Rgb colour, double width) {
  const auto [px, py] = l.px(x, y);
  const double r = std::max(2.0 * l.ui, l.len(radius));
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_move_to(cr, px, py);
  cairo_line_to(cr, px + r * std::cos(heading), py - r * std::sin(heading));
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void draw_user(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s) {
  const RunSignals& sig = run.signals();
  const std::size_t i = s.trace;
  const double r = run.scene().user.radius;
  draw_body(cr, l, sig.user_x[i], sig.user_y[i], r, palette::kUser, palette::kUserEdge);
  heading_tick(cr, l, sig.user_x[i], sig.user_y[i], sig.user_heading[i], r, palette::kFloor,
               2.0 * l.ui);
}

void draw_robot(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s) {
  const io::Scene& scene = run.scene();
  const RunSignals& sig = run.signals();
  const std::size_t i = s.trace;
  const double x = sig.robot_x[i], y = sig.robot_y[i], theta = sig.robot_theta[i];
  if (scene.robot.obstacle_margin > 0.0) {
    safety_ring(cr, l, x, y, scene.robot.radius + scene.robot.obstacle_margin, palette::kRobotEdge);
  }
  draw_body(cr, l, x, y, scene.robot.radius, palette::kRobot, palette::kRobotEdge);
  heading_tick(cr, l, x, y, theta, scene.robot.radius, palette::kFloor, 3.0 * l.ui);
  // The commanded velocity is in the body frame; turn it into the world frame.
  const double c = std::cos(theta), sn = std::sin(theta);
  const double vx = c * sig.robot_vx[i] - sn * sig.robot_vy[i];
  const double vy = sn * sig.robot_vx[i] + c * sig.robot_vy[i];
  velocity_arrow(cr, l, x, y, vx, vy, palette::kRobotEdge);
}

}  // namespace

void draw_agents(cairo_t* cr, const RunFiles& run, const Layout& l, const FrameSamples& s,
                 double trail_seconds) {
  cairo_save(cr);
  cairo_rectangle(cr, l.map.x, l.map.y, l.map.w, l.map.h);
  cairo_clip(cr);
  draw_trails(cr, run, l, s, trail_seconds);
  draw_fov(cr, run, l, s);
  draw_pedestrians(cr, run, l, s);
  draw_user(cr, run, l, s);
  draw_robot(cr, run, l, s);
  cairo_restore(cr);
}

}  // namespace cbfstl::video::internal
