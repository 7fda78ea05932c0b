// The report's number text (report/number_text.hpp): worked examples of each quantum, and,
// over many seeded random values, 4 significant digits that read back within half a unit of
// the 4th digit, with the digits printf's %.4g gives.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "report/number_text.hpp"

namespace cbfstl::internal {
namespace {

std::string text(double value, NumberQuantum q = kFourSignificantDigits) {
  char buffer[kMaxNumberText];
  return std::string(buffer, write_number(buffer, value, q));
}

TEST(ReportNumberText, IntegersAreExact) {
  EXPECT_EQ(text(0.0), "0");
  EXPECT_EQ(text(-0.0), "0");
  EXPECT_EQ(text(7.0), "7");
  EXPECT_EQ(text(-123456789.0), "-123456789");
  EXPECT_EQ(text(42.0, NumberQuantum{3}), "42");
}

TEST(ReportNumberText, NonFiniteIsNull) {
  EXPECT_EQ(text(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(text(-std::numeric_limits<double>::infinity(), NumberQuantum{2}), "null");
  EXPECT_EQ(text(std::nan("")), "null");
}

TEST(ReportNumberText, FixedDecimalsDropTrailingZeros) {
  EXPECT_EQ(text(1.23456, NumberQuantum{3}), "1.235");
  EXPECT_EQ(text(1.5004, NumberQuantum{3}), "1.5");
  EXPECT_EQ(text(-0.0512, NumberQuantum{2}), "-0.05");
  EXPECT_EQ(text(0.0004, NumberQuantum{3}), "0");
  EXPECT_EQ(text(-0.0004, NumberQuantum{3}), "0");  // never -0
  EXPECT_EQ(text(12.96, NumberQuantum{1}), "13");
  EXPECT_EQ(text(0.02, NumberQuantum{4}), "0.02");
  EXPECT_EQ(text(59.96, NumberQuantum{4}), "59.96");
  EXPECT_EQ(text(1e300 + 0.5, NumberQuantum{3}), "1e+300");  // nothing left to round
}

TEST(ReportNumberText, FourSignificantDigits) {
  EXPECT_EQ(text(3.14159265), "3.142");
  EXPECT_EQ(text(-0.000123456), "-0.0001235");
  EXPECT_EQ(text(1234.56), "1235");
  EXPECT_EQ(text(9.99996), "10");
  EXPECT_EQ(text(0.5), "0.5");
  EXPECT_EQ(text(9999.6), "1e+04");
  EXPECT_EQ(text(123456.7), "1.235e+05");
  EXPECT_EQ(text(6.553811061044135e-05), "6.554e-05");
}

TEST(ReportNumberText, FourSignificantDigitsAgreeWithPrintf) {
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-7, 6);
  int differing = 0;
  for (int i = 0; i < 200000; ++i) {
    const double value = mantissa(rng) * std::pow(10.0, exponent(rng));
    if (value == std::trunc(value)) continue;  // written exactly, not to 4 digits
    const std::string ours = text(value);
    char reference[64];
    std::snprintf(reference, sizeof reference, "%.4g", value);
    double read = 0.0;
    const auto parsed = std::from_chars(ours.data(), ours.data() + ours.size(), read);
    ASSERT_EQ(parsed.ptr, ours.data() + ours.size()) << ours;
    // Within half a unit of the 4th significant digit (and a little for the scaling's rounding).
    const double unit = std::pow(10.0, std::floor(std::log10(std::abs(value))) - 3);
    ASSERT_LE(std::abs(read - value), 0.5 * unit * (1 + 1e-9)) << value << " -> " << ours;
    // The same text as printf, but for ties the scaling rounds the other way.
    if (ours != reference) ++differing;
  }
  EXPECT_LT(differing, 20) << "texts that differ from %.4g";
}

}  // namespace
}  // namespace cbfstl::internal
