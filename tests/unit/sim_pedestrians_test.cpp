// Scripted and replayed pedestrians: closed-form positions and velocities at hand-computed
// times, start/stop behaviour, crowd order and capacity.

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/pedestrians.hpp"

namespace cbfstl::sim {
namespace {

void expect_at(const PedestrianSample& s, double x, double y, double vx, double vy) {
  ASSERT_TRUE(s.present);
  EXPECT_NEAR(s.person.position.x(), x, 1e-12);
  EXPECT_NEAR(s.person.position.y(), y, 1e-12);
  EXPECT_NEAR(s.person.velocity.x(), vx, 1e-12);
  EXPECT_NEAR(s.person.velocity.y(), vy, 1e-12);
}

// (0, 0) -> (3, 0) at 1 m/s, then -> (3, 2) at 0.5 m/s, from t = 2 s: legs of 3 s and 4 s,
// arriving at t = 9 s.
ScriptedPedestrianSettings l_walk(EndBehavior at_end) {
  ScriptedPedestrianSettings s;
  s.radius = 0.3;
  s.waypoints = {{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 0.5}, {{3.0, 2.0}, 0.0}};
  s.start_time = 2.0;
  s.at_end = at_end;
  return s;
}

TEST(ScriptedPedestrian, WalksItsLegsAtTheirSpeeds) {
  const ScriptedPedestrian p(l_walk(EndBehavior::kStand));
  EXPECT_FALSE(p.at(1.999).present);
  expect_at(p.at(2.0), 0.0, 0.0, 1.0, 0.0);
  expect_at(p.at(3.5), 1.5, 0.0, 1.0, 0.0);
  expect_at(p.at(5.0), 3.0, 0.0, 0.0, 0.5);  // at a waypoint: the leg leaving it
  expect_at(p.at(6.0), 3.0, 0.5, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(p.arrival_time(), 9.0);
  EXPECT_DOUBLE_EQ(p.at(3.5).person.radius, 0.3);
}

TEST(ScriptedPedestrian, EndBehaviours) {
  const ScriptedPedestrian stand(l_walk(EndBehavior::kStand));
  expect_at(stand.at(9.0), 3.0, 2.0, 0.0, 0.0);
  expect_at(stand.at(100.0), 3.0, 2.0, 0.0, 0.0);

  const ScriptedPedestrian gone(l_walk(EndBehavior::kDisappear));
  EXPECT_TRUE(gone.at(9.0).present);
  EXPECT_FALSE(gone.at(9.5).present);

  const ScriptedPedestrian walk_on(l_walk(EndBehavior::kContinue));
  expect_at(walk_on.at(11.0), 3.0, 3.0, 0.0, 0.5);
}

TEST(ScriptedPedestrian, EndTimeRemovesItWhateverTheBehaviour) {
  auto s = l_walk(EndBehavior::kStand);
  s.end_time = 7.0;
  const ScriptedPedestrian p(s);
  expect_at(p.at(7.0), 3.0, 1.0, 0.0, 0.5);
  EXPECT_FALSE(p.at(7.01).present);
  EXPECT_FALSE(p.at(50.0).present);
}

TEST(ScriptedPedestrian, ZeroLengthLegTakesNoTime) {
  ScriptedPedestrianSettings s;
  s.waypoints = {{{0.0, 0.0}, 1.0}, {{0.0, 0.0}, 2.0}, {{4.0, 0.0}, 1.0}};
  const ScriptedPedestrian p(s);
  expect_at(p.at(0.0), 0.0, 0.0, 2.0, 0.0);
  expect_at(p.at(1.0), 2.0, 0.0, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(p.arrival_time(), 2.0);
}

TEST(ScriptedPedestrian, ConstantVelocity) {
  const auto p = ScriptedPedestrian::constant_velocity({1.0, 1.0}, {0.5, -0.5}, 0.2, 1.0);
  EXPECT_FALSE(p.at(0.5).present);
  expect_at(p.at(1.0), 1.0, 1.0, 0.5, -0.5);
  expect_at(p.at(3.0), 2.0, 0.0, 0.5, -0.5);
  expect_at(p.at(101.0), 51.0, -49.0, 0.5, -0.5);
  const auto still = ScriptedPedestrian::constant_velocity({1.0, 1.0}, {0.0, 0.0});
  expect_at(still.at(10.0), 1.0, 1.0, 0.0, 0.0);
}

TEST(ScriptedPedestrian, InvalidSettingsNameTheField) {
  auto s = l_walk(EndBehavior::kStand);
  s.waypoints[1].speed = 0.0;
  try {
    ScriptedPedestrian p(s, "crowd.scripted[2]");
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "crowd.scripted[2].waypoints[1].speed = 0: must be > 0");
  }
  s = l_walk(EndBehavior::kStand);
  s.end_time = 2.0;
  try {
    ScriptedPedestrian p(s);
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "pedestrian.end_time = 2: must be > start_time = 2");
  }
  s = l_walk(EndBehavior::kStand);
  s.waypoints.clear();
  EXPECT_THROW(ScriptedPedestrian{s}, Error);
}

// Frames 100, 110, 120 at 0.04 s per frame: t = 4.0, 4.4, 4.8 s (the ETH/UCY convention).
TrackPedestrian eth_like_track() {
  return TrackPedestrian(
      {{100 * 0.04, {1.0, 1.0}}, {110 * 0.04, {1.4, 1.0}}, {120 * 0.04, {1.4, 1.6}}}, 0.25);
}

TEST(TrackPedestrian, InterpolatesLinearlyBetweenSamples) {
  const TrackPedestrian p = eth_like_track();
  EXPECT_FALSE(p.at(3.9).present);
  expect_at(p.at(p.start_time()), 1.0, 1.0, 1.0, 0.0);
  expect_at(p.at(4.2), 1.2, 1.0, 1.0, 0.0);
  expect_at(p.at(4.6), 1.4, 1.3, 0.0, 1.5);
  expect_at(p.at(p.end_time()), 1.4, 1.6, 0.0, 1.5);  // last sample: last segment's velocity
  EXPECT_FALSE(p.at(4.81).present);
  EXPECT_NEAR(p.start_time(), 4.0, 1e-12);
  EXPECT_NEAR(p.end_time(), 4.8, 1e-12);
}

TEST(TrackPedestrian, SingleSampleIsPresentOnlyThen) {
  const TrackPedestrian p({{2.0, {3.0, 4.0}}});
  expect_at(p.at(2.0), 3.0, 4.0, 0.0, 0.0);
  EXPECT_FALSE(p.at(2.04).present);
}

TEST(TrackPedestrian, RejectsTimesThatDoNotIncrease) {
  try {
    TrackPedestrian p({{1.0, {0.0, 0.0}}, {1.0, {1.0, 0.0}}}, 0.25, "tracks[4]");
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "tracks[4].samples[1].t = 1: must be > the previous sample's t = 1");
  }
  EXPECT_THROW(TrackPedestrian({}), Error);
}

TEST(Crowd, ListsThePresentPedestriansInOrder) {
  std::vector<ScriptedPedestrian> scripted;
  scripted.push_back(ScriptedPedestrian(l_walk(EndBehavior::kDisappear)));            // 2 .. 9 s
  scripted.push_back(ScriptedPedestrian::constant_velocity({0.0, 5.0}, {1.0, 0.0}));  // always
  std::vector<TrackPedestrian> tracks;
  tracks.push_back(eth_like_track());  // 4.0 .. 4.8 s
  Crowd crowd(std::move(scripted), std::move(tracks));
  EXPECT_EQ(crowd.size(), 3);

  auto people = crowd.at(1.0);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_NEAR(people[0].position.x(), 1.0, 1e-12);
  EXPECT_NEAR(people[0].position.y(), 5.0, 1e-12);

  people = crowd.at(4.2);
  ASSERT_EQ(people.size(), 3u);
  EXPECT_NEAR(people[0].position.x(), 2.2, 1e-12);  // the L-walk, 2.2 s into its first leg
  EXPECT_NEAR(people[1].position.x(), 4.2, 1e-12);
  EXPECT_NEAR(people[2].position.x(), 1.2, 1e-12);

  // A short buffer keeps the first entries only.
  std::array<cbf::Person, 2> two;
  EXPECT_EQ(crowd.fill(4.2, two), 2);
  EXPECT_NEAR(two[1].position.x(), 4.2, 1e-12);

  std::vector<cbf::Person> out;
  out.reserve(3);
  crowd.fill(10.0, out);
  EXPECT_EQ(out.size(), 1u);
}

}  // namespace
}  // namespace cbfstl::sim
