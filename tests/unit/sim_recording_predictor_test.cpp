// The oracle predictor reads the crowd's own future: exact for a recorded track, holding the
// last recorded point past its end, constant velocity for a person it does not know.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "cbfstl/sim/recording_predictor.hpp"

namespace cbfstl::sim {
namespace {

Crowd one_turning_track() {
  // East for a second, then north for a second, then gone.
  std::vector<TrackSample> samples = {{0.0, {0.0, 0.0}}, {1.0, {1.0, 0.0}}, {2.0, {1.0, 1.0}}};
  std::vector<TrackPedestrian> tracks;
  tracks.emplace_back(std::move(samples));
  return Crowd({}, std::move(tracks));
}

TEST(RecordingPredictor, ReadsTheRecordedFutureNotTheCurrentVelocity) {
  const Crowd crowd = one_turning_track();
  const RecordingPredictor predictor(crowd);
  cbf::Person person = crowd.member(0, 0.5).person;
  person.id = 0;
  std::array<Eigen::Vector2d, 3> path;
  predictor.predict(person, 0.5, 0.5, path);
  // t = 1.0, 1.5, 2.0: round the corner, where constant velocity would go on east.
  EXPECT_TRUE(path[0].isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_TRUE(path[1].isApprox(Eigen::Vector2d(1.0, 0.5)));
  EXPECT_TRUE(path[2].isApprox(Eigen::Vector2d(1.0, 1.0)));
}

TEST(RecordingPredictor, HoldsTheLastRecordedPointPastTheEnd) {
  const Crowd crowd = one_turning_track();
  const RecordingPredictor predictor(crowd);
  cbf::Person person = crowd.member(0, 1.5).person;
  person.id = 0;
  std::array<Eigen::Vector2d, 3> path;
  predictor.predict(person, 1.5, 0.5, path);  // t = 2.0, 2.5, 3.0: the track ends at 2
  for (const Eigen::Vector2d& point : path) {
    EXPECT_TRUE(point.isApprox(Eigen::Vector2d(1.0, 1.0))) << point.transpose();
  }
}

TEST(RecordingPredictor, AnUnknownPersonKeepsItsVelocity) {
  const Crowd crowd = one_turning_track();
  const RecordingPredictor predictor(crowd);
  cbf::Person person;
  person.position = {5.0, 5.0};
  person.velocity = {0.0, -1.0};
  for (const int id : {-1, 1}) {  // no id, and one past the crowd
    person.id = id;
    std::array<Eigen::Vector2d, 2> path;
    predictor.predict(person, 0.0, 0.5, path);
    EXPECT_TRUE(path[0].isApprox(Eigen::Vector2d(5.0, 4.5)));
    EXPECT_TRUE(path[1].isApprox(Eigen::Vector2d(5.0, 4.0)));
  }
}

}  // namespace
}  // namespace cbfstl::sim
