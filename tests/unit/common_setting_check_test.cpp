// The validation helper every settings struct uses (src/common/setting_check.hpp) and the
// structured error it throws: the message, and its parts as data.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The SettingError that `check` throws, if any.
template <class Check>
std::optional<SettingError> error_of(const Check& check) {
  try {
    check();
  } catch (const SettingError& e) {
    return e;
  }
  return std::nullopt;
}

TEST(CommonSettingCheck, SettingErrorMessageIsBuiltFromItsParts) {
  const SettingError plain("controller.max_speed", "-1", "must be > 0");
  EXPECT_STREQ(plain.what(), "controller.max_speed = -1: must be > 0");
  EXPECT_EQ(plain.where(), "");
  EXPECT_EQ(plain.field(), "controller.max_speed");
  EXPECT_EQ(plain.value(), "-1");
  EXPECT_EQ(plain.rule(), "must be > 0");

  const SettingError placed("controller.max_speed", "-1", "must be > 0", "a.yaml:3:14");
  EXPECT_STREQ(placed.what(), "a.yaml:3:14: controller.max_speed = -1: must be > 0");
  EXPECT_EQ(placed.where(), "a.yaml:3:14");

  // No single value to show: `field: rule`.
  const SettingError no_value("world.walls[0]", "", "1 points: needs >= 2");
  EXPECT_STREQ(no_value.what(), "world.walls[0]: 1 points: needs >= 2");

  // Caught as the one setup error type.
  const Error& as_error = placed;
  EXPECT_STREQ(as_error.what(), placed.what());
}

TEST(CommonSettingCheck, PositiveNamesFieldValueAndRule) {
  const SettingCheck check("barrier");
  EXPECT_FALSE(error_of([&] { check.positive("eta", 0.5); }));
  const auto negative = error_of([&] { check.positive("eta", -1.0); });
  ASSERT_TRUE(negative);
  EXPECT_STREQ(negative->what(), "barrier.eta = -1: must be > 0");
  EXPECT_EQ(negative->field(), "barrier.eta");
  EXPECT_EQ(negative->value(), "-1");
  EXPECT_EQ(negative->rule(), "must be > 0");
  const auto zero = error_of([&] { check.positive("eta", 0.0); });
  ASSERT_TRUE(zero);
  EXPECT_STREQ(zero->what(), "barrier.eta = 0: must be > 0");
  // nan and inf break "finite", which the rule then says.
  const auto nan = error_of([&] { check.positive("eta", std::nan("")); });
  ASSERT_TRUE(nan);
  EXPECT_STREQ(nan->what(), "barrier.eta = nan: must be a finite number > 0");
  const auto inf = error_of([&] { check.positive("eta", kInf); });
  ASSERT_TRUE(inf);
  EXPECT_STREQ(inf->what(), "barrier.eta = inf: must be a finite number > 0");
}

TEST(CommonSettingCheck, NonNegativeAndFinite) {
  const SettingCheck check("follower");
  EXPECT_FALSE(error_of([&] { check.non_negative("gain", 0.0); }));
  const auto negative = error_of([&] { check.non_negative("gain", -0.25); });
  ASSERT_TRUE(negative);
  EXPECT_STREQ(negative->what(), "follower.gain = -0.25: must be >= 0");
  const auto inf = error_of([&] { check.non_negative("gain", kInf); });
  ASSERT_TRUE(inf);
  EXPECT_EQ(inf->rule(), "must be a finite number >= 0");

  EXPECT_FALSE(error_of([&] { check.finite("slot_bearing", -1e300); }));
  const auto nan = error_of([&] { check.finite("slot_bearing", std::nan("")); });
  ASSERT_TRUE(nan);
  EXPECT_STREQ(nan->what(), "follower.slot_bearing = nan: must be finite");
}

TEST(CommonSettingCheck, RequireShowsIntegersPointsAndExactValues) {
  const SettingCheck check("qp.capacity");
  EXPECT_FALSE(error_of([&] { check.require(true, "max_rows", -1, "must be >= 0"); }));
  const auto rows = error_of([&] { check.require(false, "max_rows", -1, "must be >= 0"); });
  ASSERT_TRUE(rows);
  EXPECT_STREQ(rows->what(), "qp.capacity.max_rows = -1: must be >= 0");
  const auto big = error_of([&] { check.require(false, "num_variables", 4294967, "too big"); });
  ASSERT_TRUE(big);
  EXPECT_EQ(big->value(), "4294967");  // an int is never shortened like a double
  const auto kappa = error_of([&] { check.require(false, "kappa", 1.0000001, "must be <= 1"); });
  ASSERT_TRUE(kappa);
  EXPECT_EQ(kappa->value(), "1.0000001");
  const auto point = error_of([&] {
    require(false, "reach_goal.goal", Eigen::Vector2d(std::nan(""), 2.0), "must be finite");
  });
  ASSERT_TRUE(point);
  EXPECT_STREQ(point->what(), "reach_goal.goal = (nan, 2): must be finite");
}

TEST(CommonSettingCheck, NestedSectionsAndFailures) {
  const SettingCheck walker("pedestrians.scripted[0]");
  const SettingCheck waypoint(walker.path("waypoints[1]"));
  const auto speed = error_of([&] { waypoint.positive("speed", 0.0); });
  ASSERT_TRUE(speed);
  EXPECT_EQ(speed->field(), "pedestrians.scripted[0].waypoints[1].speed");
  const auto empty = error_of([&] { walker.fail("waypoints", "", "empty: needs >= 1"); });
  ASSERT_TRUE(empty);
  EXPECT_STREQ(empty->what(), "pedestrians.scripted[0].waypoints: empty: needs >= 1");
  EXPECT_EQ(empty->value(), "");
}

}  // namespace
}  // namespace cbfstl::internal
