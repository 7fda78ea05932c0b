#include "cbfstl/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"
#include "stl/suggest.hpp"

namespace cbfstl::sim {
namespace {

using cbfstl::internal::format_value;
using cbfstl::internal::require;
using cbfstl::internal::SettingCheck;

void require_finite(const std::string& field, const Eigen::Vector2d& p) {
  require(p.allFinite(), field, p, "must be finite");
}

// `field: <count> <what>: needs >= <minimum>`.
void require_count(const std::string& field, std::size_t count, std::size_t minimum,
                   const char* what) {
  if (count < minimum) {
    throw SettingError(
        field, "", std::to_string(count) + " " + what + ": needs >= " + std::to_string(minimum));
  }
}

// Twice the signed area: > 0 for counter-clockwise vertices.
double twice_signed_area(const std::vector<Eigen::Vector2d>& v) {
  double area = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[(i + 1) % v.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

template <class Map>
std::vector<std::string> keys(const Map& map) {
  std::vector<std::string> names;
  names.reserve(map.size());
  for (const auto& entry : map) names.push_back(entry.first);
  return names;
}

void require_new_name(const char* what, const std::string& name, bool exists) {
  const std::string field = std::string("world.") + what;
  if (name.empty()) throw SettingError(field, "", "empty name");
  if (exists) throw SettingError(field, "", "duplicate name '" + name + "'");
}

}  // namespace

bool Region::contains(const Eigen::Vector2d& p) const noexcept {
  // Even-odd crossing test on a ray towards +x; points on an edge count as inside.
  bool inside = false;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[j];
    const Eigen::Vector2d ab = b - a;
    const Eigen::Vector2d ap = p - a;
    const double cross = ab.x() * ap.y() - ab.y() * ap.x();
    const double along = ab.dot(ap);
    if (cross == 0.0 && along >= 0.0 && along <= ab.squaredNorm()) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

void World::add_disc(const cbf::Disc& disc) {
  const std::string field = "world.discs[" + std::to_string(obstacles_.discs.size()) + "]";
  require_finite(field + ".center", disc.center);
  SettingCheck(field).positive("radius", disc.radius);
  obstacles_.discs.push_back(disc);
}

void World::add_wall(std::span<const Eigen::Vector2d> polyline) {
  const std::string field = "world.walls[" + std::to_string(wall_ends_.size()) + "]";
  require_count(field, polyline.size(), 2, "points");
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    require_finite(field + "[" + std::to_string(i) + "]", polyline[i]);
    require(i == 0 || polyline[i] != polyline[i - 1], field + "[" + std::to_string(i) + "]",
            polyline[i], "repeats the previous point");
  }
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    obstacles_.segments.push_back(cbf::Segment{polyline[i - 1], polyline[i]});
  }
  wall_ends_.push_back(obstacles_.segments.size());
}

void World::add_polygon(cbf::ConvexPolygon polygon) {
  const std::string field = "world.polygons[" + std::to_string(obstacles_.polygons.size()) + "]";
  require_count(field, polygon.vertices.size(), 3, "vertices");
  for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
    require_finite(field + ".vertices[" + std::to_string(i) + "]", polygon.vertices[i]);
  }
  if (twice_signed_area(polygon.vertices) < 0.0) {
    std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  }
  obstacles_.polygons.push_back(std::move(polygon));
}

void World::add_place(std::string name, const Place& place) {
  require_new_name("places", name, places_.contains(name));
  if (!(std::isfinite(place.x) && std::isfinite(place.y) && std::isfinite(place.theta))) {
    throw SettingError("world.places." + name,
                       "(" + format_value(place.x) + ", " + format_value(place.y) + ", " +
                           format_value(place.theta) + ")",
                       "must be finite");
  }
  places_.emplace(std::move(name), place);
}

void World::add_region(std::string name, Region region) {
  require_new_name("regions", name, regions_.contains(name));
  require_count("world.regions." + name, region.vertices.size(), 3, "vertices");
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    require_finite("world.regions." + name + ".vertices[" + std::to_string(i) + "]",
                   region.vertices[i]);
  }
  regions_.emplace(std::move(name), std::move(region));
}

const Place& World::place(std::string_view name) const {
  const auto it = places_.find(name);
  if (it == places_.end()) {
    throw SettingError("world.places", "", stl::internal::unknown_name_rule(name, keys(places_)));
  }
  return it->second;
}

const Region& World::region(std::string_view name) const {
  const auto it = regions_.find(name);
  if (it == regions_.end()) {
    throw SettingError("world.regions", "", stl::internal::unknown_name_rule(name, keys(regions_)));
  }
  return it->second;
}

bool World::has_place(std::string_view name) const noexcept {
  return places_.find(name) != places_.end();
}

bool World::has_region(std::string_view name) const noexcept {
  return regions_.find(name) != regions_.end();
}

std::vector<std::string> World::place_names() const { return keys(places_); }
std::vector<std::string> World::region_names() const { return keys(regions_); }

double World::distance_to_obstacles(const Eigen::Vector2d& p) const noexcept {
  return nearest_obstacle(p).distance;
}

int World::num_obstacles() const noexcept {
  return static_cast<int>(obstacles_.discs.size() + wall_ends_.size() + obstacles_.polygons.size());
}

std::string World::obstacle_name(int i) const {
  auto k = static_cast<std::size_t>(i);
  if (k < obstacles_.discs.size()) return "world.discs[" + std::to_string(k) + "]";
  k -= obstacles_.discs.size();
  if (k < wall_ends_.size()) return "world.walls[" + std::to_string(k) + "]";
  k -= wall_ends_.size();
  return "world.polygons[" + std::to_string(k) + "]";
}

double World::distance_to_obstacle(int i, const Eigen::Vector2d& p) const noexcept {
  auto k = static_cast<std::size_t>(i);
  if (k < obstacles_.discs.size()) return cbf::signed_distance(p, obstacles_.discs[k]).distance;
  k -= obstacles_.discs.size();
  if (k < wall_ends_.size()) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t s = k == 0 ? 0 : wall_ends_[k - 1]; s < wall_ends_[k]; ++s) {
      d = std::min(d, cbf::signed_distance(p, obstacles_.segments[s]).distance);
    }
    return d;
  }
  k -= wall_ends_.size();
  return cbf::signed_distance(p, obstacles_.polygons[k]).distance;
}

World::NearestObstacle World::nearest_obstacle(const Eigen::Vector2d& p) const noexcept {
  // Strictly nearer replaces: on a tie the first in obstacle order.
  NearestObstacle nearest;
  for (int i = 0; i < num_obstacles(); ++i) {
    const double d = distance_to_obstacle(i, p);
    if (d < nearest.distance) nearest = {i, d};
  }
  return nearest;
}

}  // namespace cbfstl::sim
