#pragma once
/// \file
/// The static world of a scenario: obstacles the controller avoids, named places (poses such
/// as ChargePose, HomePose, Platform2) and named regions (polygons a specification may refer
/// to). Built at setup time; lookups by name throw cbfstl::Error for unknown names and
/// suggest the nearest known one.

#include <Eigen/Core>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cbfstl/cbf/obstacles.hpp"

namespace cbfstl::sim {

/// A named pose in the world frame.
struct Place {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< heading [rad]
  [[nodiscard]] Eigen::Vector2d position() const noexcept { return {x, y}; }
};

/// A simple polygon (>= 3 vertices, either orientation; need not be convex).
struct Region {
  std::vector<Eigen::Vector2d> vertices;  ///< [m]
  /// True iff p lies inside or on the boundary (even-odd rule).
  [[nodiscard]] bool contains(const Eigen::Vector2d& p) const noexcept;
};

class World {
 public:
  /// Adds a disc obstacle; throws cbfstl::Error if the radius is not > 0 or a value is not
  /// finite.
  void add_disc(const cbf::Disc& disc);
  /// Adds a wall given as a polyline (>= 2 points); each consecutive pair becomes one
  /// cbf::Segment. Throws cbfstl::Error naming the point if two consecutive points coincide.
  void add_wall(std::span<const Eigen::Vector2d> polyline);
  /// Adds a convex polygon obstacle, stored counter-clockwise (cbf::signed_distance needs
  /// that order); convexity is checked by cbf::ObstacleTerm when the controller is built.
  void add_polygon(cbf::ConvexPolygon polygon);
  /// Adds a named place; throws cbfstl::Error on an empty or duplicate name.
  void add_place(std::string name, const Place& place);
  /// Adds a named region; throws cbfstl::Error on an empty or duplicate name, or fewer than 3
  /// vertices.
  void add_region(std::string name, Region region);

  [[nodiscard]] const cbf::StaticObstacles& obstacles() const noexcept { return obstacles_; }

  /// The place called `name`; throws cbfstl::SettingError `world.places: unknown name 'Hom'
  /// (did you mean 'Home'?)` for an unknown name (its rule() the part after the field).
  [[nodiscard]] const Place& place(std::string_view name) const;
  /// The region called `name`; throws like place().
  [[nodiscard]] const Region& region(std::string_view name) const;
  [[nodiscard]] bool has_place(std::string_view name) const noexcept;
  [[nodiscard]] bool has_region(std::string_view name) const noexcept;
  /// Names in lexicographic order.
  [[nodiscard]] std::vector<std::string> place_names() const;
  [[nodiscard]] std::vector<std::string> region_names() const;

  /// Signed distance [m] from p to the nearest static obstacle surface (negative inside a
  /// disc or polygon), +inf for an empty world.
  [[nodiscard]] double distance_to_obstacles(const Eigen::Vector2d& p) const noexcept;

  /// The obstacles one by one, as the scenario lists them: obstacle i is one of the discs,
  /// then the walls (a whole polyline each, as written), then the polygons.
  [[nodiscard]] int num_obstacles() const noexcept;
  /// Obstacle i's name in the scenario file: `world.discs[0]`, `world.walls[2]`,
  /// `world.polygons[1]`. Requires 0 <= i < num_obstacles().
  [[nodiscard]] std::string obstacle_name(int i) const;
  /// Signed distance [m] from p to obstacle i's surface (a wall's: its nearest segment's).
  /// Requires 0 <= i < num_obstacles().
  [[nodiscard]] double distance_to_obstacle(int i, const Eigen::Vector2d& p) const noexcept;
  /// The obstacle nearest to p: its index (-1 for an empty world) and signed distance [m].
  struct NearestObstacle {
    int index = -1;
    double distance = std::numeric_limits<double>::infinity();
  };
  [[nodiscard]] NearestObstacle nearest_obstacle(const Eigen::Vector2d& p) const noexcept;

 private:
  cbf::StaticObstacles obstacles_;
  /// Wall w is segments [wall_ends_[w - 1], wall_ends_[w]) of obstacles_ (from 0 for w = 0).
  std::vector<std::size_t> wall_ends_;
  std::map<std::string, Place, std::less<>> places_;
  std::map<std::string, Region, std::less<>> regions_;
};

}  // namespace cbfstl::sim
