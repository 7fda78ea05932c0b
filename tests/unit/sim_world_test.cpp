// The static world: walls split into segments, polygon orientation, named places and regions
// with "did you mean" errors, distances.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/world.hpp"

namespace cbfstl::sim {
namespace {

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(World, WallPolylineBecomesSegments) {
  World world;
  const std::vector<Eigen::Vector2d> wall{{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}};
  world.add_wall(wall);
  ASSERT_EQ(world.obstacles().segments.size(), 2u);
  EXPECT_EQ(world.obstacles().segments[1].a, Eigen::Vector2d(4.0, 0.0));
  EXPECT_EQ(world.obstacles().segments[1].b, Eigen::Vector2d(4.0, 3.0));
  // Distance from (2, 1): 1 m to the first piece, 2 m to the second.
  EXPECT_NEAR(world.distance_to_obstacles({2.0, 1.0}), 1.0, 1e-12);
}

TEST(World, WallErrorsNameThePoint) {
  World world;
  const std::vector<Eigen::Vector2d> repeated{{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}};
  EXPECT_EQ(error_of([&] { world.add_wall(repeated); }),
            "world.walls[0][2] = (1, 0): repeats the previous point");
  const std::vector<Eigen::Vector2d> single{{0.0, 0.0}};
  EXPECT_EQ(error_of([&] { world.add_wall(single); }), "world.walls[0]: 1 points: needs >= 2");
}

TEST(World, DiscsAndPolygons) {
  World world;
  world.add_disc({{5.0, 0.0}, 1.0});
  EXPECT_EQ(error_of([&] {
              world.add_disc({{0.0, 0.0}, -1.0});
            }),
            "world.discs[1].radius = -1: must be > 0");
  // A clockwise unit square is stored counter-clockwise.
  world.add_polygon({{{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {1.0, 0.0}}});
  const auto& square = world.obstacles().polygons[0].vertices;
  const double twice_area = (square[1] - square[0]).x() * (square[2] - square[0]).y() -
                            (square[1] - square[0]).y() * (square[2] - square[0]).x();
  EXPECT_GT(twice_area, 0.0);
  EXPECT_NEAR(world.distance_to_obstacles({0.5, 3.0}), 2.0, 1e-12);   // above the square
  EXPECT_NEAR(world.distance_to_obstacles({0.5, 0.5}), -0.5, 1e-12);  // inside it
  EXPECT_NEAR(world.distance_to_obstacles({3.0, 0.0}), 1.0, 1e-12);   // the disc is 1 m away
}

TEST(World, ObstaclesOneByOneInTheScenariosOrderAndNames) {
  World world;
  world.add_polygon({{{2.0, 2.0}, {3.0, 2.0}, {3.0, 3.0}}});
  const std::vector<Eigen::Vector2d> l_wall{{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}};
  world.add_wall(l_wall);
  world.add_disc({{0.0, 0.5}, 0.25});
  const std::vector<Eigen::Vector2d> short_wall{{5.0, 0.0}, {5.0, 1.0}};
  world.add_wall(short_wall);
  ASSERT_EQ(world.num_obstacles(), 4);
  // Discs, then walls (each polyline whole), then polygons, whatever the order of adding.
  EXPECT_EQ(world.obstacle_name(0), "world.discs[0]");
  EXPECT_EQ(world.obstacle_name(1), "world.walls[0]");
  EXPECT_EQ(world.obstacle_name(2), "world.walls[1]");
  EXPECT_EQ(world.obstacle_name(3), "world.polygons[0]");
  const Eigen::Vector2d p(0.5, 0.0);
  EXPECT_NEAR(world.distance_to_obstacle(0, p), std::sqrt(0.5) - 0.25, 1e-12);
  EXPECT_NEAR(world.distance_to_obstacle(1, p), 0.5, 1e-12);  // the wall's nearer segment
  EXPECT_NEAR(world.distance_to_obstacle(2, p), 4.5, 1e-12);
  EXPECT_NEAR(world.distance_to_obstacle(3, p), std::sqrt(1.5 * 1.5 + 2.0 * 2.0), 1e-12);
  const World::NearestObstacle nearest = world.nearest_obstacle(p);
  EXPECT_EQ(nearest.index, 0);
  EXPECT_EQ(nearest.distance, world.distance_to_obstacles(p));
  EXPECT_EQ(World().nearest_obstacle(p).index, -1);
}

TEST(World, EmptyWorldIsInfinitelyFar) {
  EXPECT_TRUE(std::isinf(World{}.distance_to_obstacles({0.0, 0.0})));
}

TEST(World, PlacesByNameWithSuggestions) {
  World world;
  world.add_place("ChargePose", {1.0, 1.0, 0.0});
  world.add_place("HomePose", {2.0, 5.0, 1.5});
  world.add_place("Platform2", {18.0, 6.0, 3.1});
  EXPECT_DOUBLE_EQ(world.place("HomePose").y, 5.0);
  EXPECT_TRUE(world.has_place("Platform2"));
  EXPECT_FALSE(world.has_place("Platform3"));
  EXPECT_EQ(error_of([&] { (void)world.place("Homepose"); }),
            "world.places: unknown name 'Homepose' (did you mean 'HomePose'?)");
  EXPECT_EQ(error_of([&] { (void)world.place("Kitchen"); }),
            "world.places: unknown name 'Kitchen' (known: 'ChargePose' 'HomePose' 'Platform2')");
  EXPECT_EQ(error_of([&] { world.add_place("HomePose", {}); }),
            "world.places: duplicate name 'HomePose'");
  EXPECT_EQ(world.place_names(), (std::vector<std::string>{"ChargePose", "HomePose", "Platform2"}));
}

TEST(World, RegionsContainPoints) {
  World world;
  // An L-shaped (non-convex) region.
  world.add_region("corridor",
                   {{{0.0, 0.0}, {4.0, 0.0}, {4.0, 1.0}, {1.0, 1.0}, {1.0, 3.0}, {0.0, 3.0}}});
  const Region& corridor = world.region("corridor");
  EXPECT_TRUE(corridor.contains({3.0, 0.5}));
  EXPECT_TRUE(corridor.contains({0.5, 2.5}));
  EXPECT_FALSE(corridor.contains({2.0, 2.0}));  // in the notch
  EXPECT_TRUE(corridor.contains({4.0, 0.5}));   // on the boundary
  EXPECT_FALSE(corridor.contains({-0.1, 0.5}));
  EXPECT_EQ(error_of([&] { (void)world.region("coridor"); }),
            "world.regions: unknown name 'coridor' (did you mean 'corridor'?)");
  EXPECT_EQ(error_of([&] { (void)World{}.region("x"); }),
            "world.regions: unknown name 'x' (none defined)");
  EXPECT_EQ(error_of([&] {
              world.add_region("tiny", {{{0.0, 0.0}, {1.0, 0.0}}});
            }),
            "world.regions.tiny: 2 vertices: needs >= 3");
}

}  // namespace
}  // namespace cbfstl::sim
