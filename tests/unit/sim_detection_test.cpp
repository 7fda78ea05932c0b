// Detection of the user: range, optional sensor sector, latching.

#include <gtest/gtest.h>

#include <numbers>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/detection.hpp"

namespace cbfstl::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Detector, DetectsWithinRangeOnceAndLatches) {
  Detector detector;  // range 3 m, no sector
  const model::State robot(1.0, 1.0, 0.0);
  EXPECT_FALSE(detector.update(0.0, robot, {5.0, 1.0}).has_value());  // 4 m away
  EXPECT_FALSE(detector.detected());
  const auto first = detector.update(0.5, robot, {3.9, 1.0});  // 2.9 m
  ASSERT_TRUE(first.has_value());
  EXPECT_DOUBLE_EQ(*first, 0.5);
  // Still in range, and later out of range: no new event, the time stays.
  EXPECT_FALSE(detector.update(0.6, robot, {2.0, 1.0}).has_value());
  EXPECT_FALSE(detector.update(0.7, robot, {50.0, 1.0}).has_value());
  EXPECT_TRUE(detector.detected());
  EXPECT_DOUBLE_EQ(*detector.detection_time(), 0.5);
  detector.reset();
  EXPECT_FALSE(detector.detected());
}

TEST(Detector, SectorLimitsTheBearing) {
  DetectionSettings s;
  s.use_sector = true;
  s.sector_width = kPi / 2.0;  // +-45 deg around straight ahead
  const Detector detector(s);
  const model::State robot(0.0, 0.0, kPi / 2.0);  // facing +y
  EXPECT_TRUE(detector.detectable(robot, {0.0, 2.0}));
  EXPECT_TRUE(detector.detectable(robot, {0.9, 1.0}));    // 42 deg off
  EXPECT_FALSE(detector.detectable(robot, {1.1, 1.0}));   // 48 deg off
  EXPECT_FALSE(detector.detectable(robot, {0.0, -2.0}));  // behind
  EXPECT_FALSE(detector.detectable(robot, {0.0, 3.5}));   // ahead but out of range
}

TEST(Detector, SectorBehindWrapsAroundPi) {
  DetectionSettings s;
  s.use_sector = true;
  s.sector_width = 0.2;
  s.sector_bearing = kPi;  // a rear camera
  const Detector detector(s);
  const model::State robot(0.0, 0.0, 0.0);
  EXPECT_TRUE(detector.detectable(robot, {-2.0, 0.1}));   // bearing pi - 0.05
  EXPECT_TRUE(detector.detectable(robot, {-2.0, -0.1}));  // bearing -pi + 0.05
  EXPECT_FALSE(detector.detectable(robot, {-2.0, 0.3}));
}

TEST(Detector, SettingsAreValidated) {
  DetectionSettings s;
  s.range = 0.0;
  try {
    Detector detector(s);
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "detection.range = 0: must be > 0");
  }
  s = DetectionSettings{};
  s.sector_width = 7.0;
  EXPECT_THROW(Detector{s}, Error);
}

}  // namespace
}  // namespace cbfstl::sim
