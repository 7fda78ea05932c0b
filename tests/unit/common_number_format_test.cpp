// The number formats of messages (src/common/number_format.hpp): worked cases for each member
// of the family, including the values where they differ.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/number_format.hpp"

namespace cbfstl::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(CommonNumberFormat, ShortTextHasSixSignificantDigitsLikePrintfG) {
  EXPECT_EQ(format_number(-1.0), "-1");
  EXPECT_EQ(format_number(0.25), "0.25");
  EXPECT_EQ(format_number(100000.0), "100000");
  EXPECT_EQ(format_number(1e9), "1e+09");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(-kInf), "-inf");
}

TEST(CommonNumberFormat, ShortTextTakesTheDigitsAsked) {
  EXPECT_EQ(format_number(1.0 / 3.0, 3), "0.333");
  EXPECT_EQ(format_number(12345.6, 4), "1.235e+04");
  EXPECT_EQ(format_number(515.66, 4), "515.7");
}

TEST(CommonNumberFormat, ExactTextReadsBackToTheSameDouble) {
  EXPECT_EQ(format_exact(0.1), "0.1");
  EXPECT_EQ(format_exact(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_exact(1e300), "1e+300");
  EXPECT_EQ(format_exact(kInf), "inf");
}

TEST(CommonNumberFormat, ValueTextIsShortWhenThatIsExact) {
  EXPECT_EQ(format_value(0.25), "0.25");
  EXPECT_EQ(format_value(100000.0), "100000");  // format_exact writes 1e+05
  EXPECT_EQ(format_value(-3.5), "-3.5");
  // Short text would round these to a value that is not the one held.
  EXPECT_EQ(format_value(1.0000001), "1.0000001");
  EXPECT_EQ(format_value(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_value(std::nan("")), "nan");
  EXPECT_EQ(format_value(kInf), "inf");
}

TEST(CommonNumberFormat, PointsUseTheValueText) {
  EXPECT_EQ(format_point(Eigen::Vector2d(1.5, -2.0)), "(1.5, -2)");
  EXPECT_EQ(format_point(Eigen::Vector2d(std::nan(""), 1.0000001)), "(nan, 1.0000001)");
}

}  // namespace
}  // namespace cbfstl::internal
