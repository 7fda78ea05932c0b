#include "video/layout.hpp"

#include <algorithm>
#include <cmath>

namespace cbfstl::video::internal {

Layout compute_layout(const io::Scene& scene, int width, int height) {
  Layout l;
  l.width = width;
  l.height = height;
  l.ui = static_cast<double>(height) / 720.0;
  // A quarter of a 16:9 frame holds the task lines at a readable size; narrower frames keep
  // at least 200 px (scaled) for the panel.
  const double panel_w =
      std::min(0.45 * width, std::max(200.0 * l.ui, std::round(0.25 * static_cast<double>(width))));
  l.panel = {width - panel_w, 0.0, panel_w, static_cast<double>(height)};
  l.map = {0.0, 0.0, width - panel_w, static_cast<double>(height)};

  // The bounds hold the paths of the centres; bodies and safety rings reach beyond them.
  double reach = scene.robot.radius + scene.robot.obstacle_margin;
  reach = std::max(reach, scene.user.radius);
  for (const io::ScenePedestrian& p : scene.pedestrians) {
    reach = std::max(reach, p.radius + scene.robot.person_margin);
  }
  const double pad_m = reach + 0.2;
  l.floor_min = scene.bounds_min;
  l.floor_max = scene.bounds_max;
  for (int axis = 0; axis < 2; ++axis) {
    if (l.floor_max[axis] - l.floor_min[axis] < kMinFloorExtent) {
      const double mid = 0.5 * (l.floor_max[axis] + l.floor_min[axis]);
      l.floor_min[axis] = mid - 0.5 * kMinFloorExtent;
      l.floor_max[axis] = mid + 0.5 * kMinFloorExtent;
    }
  }
  const double x0 = l.floor_min[0] - pad_m, x1 = l.floor_max[0] + pad_m;
  const double y0 = l.floor_min[1] - pad_m, y1 = l.floor_max[1] + pad_m;
  const double pad_px = 12.0 * l.ui;
  const double avail_w = std::max(1.0, l.map.w - 2.0 * pad_px);
  const double avail_h = std::max(1.0, l.map.h - 2.0 * pad_px);
  l.scale = std::min(avail_w / (x1 - x0), avail_h / (y1 - y0));
  l.world_left = x0;
  l.world_top = y1;
  l.origin_x = l.map.x + 0.5 * (l.map.w - (x1 - x0) * l.scale);
  l.origin_y = l.map.y + 0.5 * (l.map.h - (y1 - y0) * l.scale);
  return l;
}

}  // namespace cbfstl::video::internal
