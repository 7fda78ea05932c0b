// The static part of a frame, drawn once per video and copied under every frame.

#include <cmath>
#include <numbers>
#include <string>

#include "video/cairo_draw.hpp"
#include "video/layers.hpp"

namespace cbfstl::video::internal {
namespace {

void polygon_path(cairo_t* cr, const Layout& l, const std::vector<io::ScenePoint>& vertices) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto [x, y] = l.px(vertices[i]);
    if (i == 0) {
      cairo_move_to(cr, x, y);
    } else {
      cairo_line_to(cr, x, y);
    }
  }
  cairo_close_path(cr);
}

void draw_floor(cairo_t* cr, const Layout& l) {
  set_colour(cr, palette::kBackground);
  cairo_paint(cr);
  const auto [x0, y0] = l.px(l.floor_min[0], l.floor_max[1]);
  const auto [x1, y1] = l.px(l.floor_max[0], l.floor_min[1]);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  set_colour(cr, palette::kFloor);
  cairo_fill(cr);

  // A 1 m grid, aligned on whole metres, so that distances can be read off the picture.
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_clip(cr);
  set_colour(cr, palette::kGrid);
  cairo_set_line_width(cr, 1.0);
  for (double x = std::ceil(l.floor_min[0]); x <= l.floor_max[0]; x += 1.0) {
    const double px = std::round(l.px(x, 0.0)[0]) + 0.5;
    cairo_move_to(cr, px, y0);
    cairo_line_to(cr, px, y1);
  }
  for (double y = std::ceil(l.floor_min[1]); y <= l.floor_max[1]; y += 1.0) {
    const double py = std::round(l.px(0.0, y)[1]) + 0.5;
    cairo_move_to(cr, x0, py);
    cairo_line_to(cr, x1, py);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

io::ScenePoint centroid(const std::vector<io::ScenePoint>& vertices) {
  io::ScenePoint c{0.0, 0.0};
  for (const io::ScenePoint& v : vertices) {
    c[0] += v[0];
    c[1] += v[1];
  }
  const double n = static_cast<double>(vertices.size());
  return {c[0] / n, c[1] / n};
}

void draw_regions(cairo_t* cr, const io::Scene& scene, const Layout& l) {
  for (const io::SceneRegion& region : scene.regions) {
    polygon_path(cr, l, region.vertices);
    set_colour(cr, palette::kRegion, 0.10);
    cairo_fill_preserve(cr);
    set_colour(cr, palette::kRegion, 0.8);
    cairo_set_line_width(cr, 1.5 * l.ui);
    dashes(cr, 6.0 * l.ui, 4.0 * l.ui);
    cairo_stroke(cr);
    dashes(cr, 0.0, 0.0);
  }
}

void draw_obstacles(cairo_t* cr, const io::Scene& scene, const Layout& l) {
  cairo_set_line_width(cr, 1.5 * l.ui);
  for (const io::SceneDisc& disc : scene.discs) {
    const auto [x, y] = l.px(disc.center);
    circle(cr, x, y, l.len(disc.radius));
  }
  for (const auto& polygon : scene.polygons) polygon_path(cr, l, polygon);
  set_colour(cr, palette::kObstacle, kObstacleOpacity);
  cairo_fill_preserve(cr);
  set_colour(cr, palette::kWall);
  cairo_stroke(cr);

  // Walls are thin segments in the model; draw them at least 0.08 m wide so they read as walls.
  cairo_set_line_width(cr, std::max(3.0 * l.ui, l.len(0.08)));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const io::SceneSegment& wall : scene.walls) {
    const auto [ax, ay] = l.px(wall.a);
    const auto [bx, by] = l.px(wall.b);
    cairo_move_to(cr, ax, ay);
    cairo_line_to(cr, bx, by);
  }
  set_colour(cr, palette::kWall);
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void draw_places(cairo_t* cr, const io::Scene& scene, const Layout& l) {
  const double r = std::max(5.0 * l.ui, l.len(0.15));
  for (const io::ScenePlace& place : scene.places) {
    const auto [x, y] = l.px(place.x, place.y);
    // A ring with a tick along the place's heading (pixel angles turn the other way: y down).
    set_colour(cr, palette::kPlace);
    cairo_set_line_width(cr, 2.0 * l.ui);
    circle(cr, x, y, r);
    cairo_stroke(cr);
    circle(cr, x, y, 1.6 * l.ui);
    cairo_fill(cr);
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + 1.8 * r * std::cos(place.theta), y - 1.8 * r * std::sin(place.theta));
    cairo_stroke(cr);
  }
}

void draw_names(cairo_t* cr, const io::Scene& scene, const Layout& l) {
  font(cr, 12.0 * l.ui, Weight::kBold);
  const double r = std::max(5.0 * l.ui, l.len(0.15));
  for (const io::ScenePlace& place : scene.places) {
    const auto [x, y] = l.px(place.x, place.y);
    halo_text(cr, place.name, x + r + 4.0 * l.ui, y - r - 2.0 * l.ui, palette::kPlace,
              palette::kFloor);
  }
  for (const io::SceneRegion& region : scene.regions) {
    const auto [x, y] = l.px(centroid(region.vertices));
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_OBLIQUE, CAIRO_FONT_WEIGHT_NORMAL);
    halo_text(cr, region.name, x, y + 4.0 * l.ui, palette::kRegion, palette::kFloor,
              Align::kCentre);
  }
}

// A scale bar of a round length (1, 2 or 5 x 10^k m) about 100 px long, bottom left.
void draw_scale_bar(cairo_t* cr, const Layout& l) {
  const double target_m = 100.0 * l.ui / l.scale;
  const double decade = std::pow(10.0, std::floor(std::log10(target_m)));
  double length_m = decade;
  for (double step : {2.0, 5.0, 10.0}) {
    if (step * decade <= target_m) length_m = step * decade;
  }
  const double x = l.map.x + 16.0 * l.ui;
  const double y = l.map.y + l.map.h - 14.0 * l.ui;
  const double w = l.len(length_m);
  set_colour(cr, palette::kMapText);
  cairo_set_line_width(cr, 2.0 * l.ui);
  cairo_move_to(cr, x, y - 5.0 * l.ui);
  cairo_line_to(cr, x, y);
  cairo_line_to(cr, x + w, y);
  cairo_line_to(cr, x + w, y - 5.0 * l.ui);
  cairo_stroke(cr);
  font(cr, 11.0 * l.ui);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", length_m);
  text(cr, label, x + w + 6.0 * l.ui, y, Align::kLeft);
}

}  // namespace

void draw_scene(cairo_t* cr, const io::Scene& scene, const Layout& l) {
  cairo_save(cr);
  cairo_rectangle(cr, l.map.x, l.map.y, l.map.w, l.map.h);
  cairo_clip(cr);
  draw_floor(cr, l);
  draw_regions(cr, scene, l);
  draw_obstacles(cr, scene, l);
  draw_places(cr, scene, l);
  draw_names(cr, scene, l);
  draw_scale_bar(cr, l);
  cairo_restore(cr);

  cairo_rectangle(cr, l.panel.x, l.panel.y, l.panel.w, l.panel.h);
  set_colour(cr, palette::kPanel);
  cairo_fill(cr);
}

}  // namespace cbfstl::video::internal
