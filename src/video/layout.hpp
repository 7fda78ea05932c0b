#pragma once
// Where things go in a frame: the map (world, fitted and centred, y up) on the left and the
// status panel on the right, so that the panel never hides part of the scene.

#include <array>

#include "cbfstl/io/outputs/scene.hpp"

namespace cbfstl::video::internal {

// The smallest width and height of the floor shown [m]: a scene with nothing in it (or
// everything on one line) still needs an area to show.
inline constexpr double kMinFloorExtent = 2.0;

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

struct Layout {
  int width = 0, height = 0;  // frame [px]
  Rect map;                   // the map's area [px]
  Rect panel;                 // the status panel [px]
  double ui = 1.0;            // size of text and strokes relative to a 720-pixel-high frame
  double scale = 1.0;         // [px/m]
  double world_left = 0.0;    // world x at pixel x = origin_x [m]
  double world_top = 0.0;     // world y at pixel y = origin_y [m]
  double origin_x = 0.0, origin_y = 0.0;
  // The floor drawn: the scene's bounds, widened to at least kMinFloorExtent each way [m].
  io::ScenePoint floor_min{}, floor_max{};

  [[nodiscard]] std::array<double, 2> px(double x, double y) const noexcept {
    return {origin_x + (x - world_left) * scale, origin_y + (world_top - y) * scale};
  }
  [[nodiscard]] std::array<double, 2> px(const io::ScenePoint& p) const noexcept {
    return px(p[0], p[1]);
  }
  [[nodiscard]] double len(double metres) const noexcept { return metres * scale; }
};

[[nodiscard]] Layout compute_layout(const io::Scene& scene, int width, int height);

}  // namespace cbfstl::video::internal
