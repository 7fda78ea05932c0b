#include "report/number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace cbfstl::internal {
namespace {

// 10^0 .. 10^15: every power a quantum or a 4-digit mantissa needs, exact in a double.
constexpr std::array<double, 16> kPowersOfTen = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
constexpr int kSignificantDigits = 4;
constexpr long long kFourDigitsEnd = 10000;  // 10^kSignificantDigits
// The decades 10^-4 .. 10^3, written in plain notation with 4 significant digits (as %.4g).
constexpr int kLowestDecade = -4;
constexpr std::array<double, 8> kDecades = {1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3};
// Integers below this magnitude are written exactly.
constexpr double kExactIntegerBound = 1e9;

double power_of_ten(int exponent) { return kPowersOfTen[static_cast<std::size_t>(exponent)]; }

// Writes scaled / 10^decimals (|scaled| < 10^16) without trailing zeros: (12340, 3) -> 12.34,
// (-5, 2) -> -0.05, (0, 3) -> 0.
char* write_scaled(char* out, long long scaled, int decimals) {
  if (scaled < 0) *out++ = '-';
  unsigned long long digits = scaled < 0 ? 0ULL - static_cast<unsigned long long>(scaled)
                                         : static_cast<unsigned long long>(scaled);
  while (decimals > 0 && digits % 10 == 0) {
    digits /= 10;
    --decimals;
  }
  char buffer[24];
  char* const end = std::to_chars(buffer, buffer + sizeof buffer, digits).ptr;
  const auto length = static_cast<int>(end - buffer);
  const auto copy = [&out](const char* from, const char* to) {
    std::memcpy(out, from, static_cast<std::size_t>(to - from));
    out += to - from;
  };
  if (decimals == 0) {
    copy(buffer, end);
  } else if (length > decimals) {
    copy(buffer, end - decimals);
    *out++ = '.';
    copy(end - decimals, end);
  } else {
    *out++ = '0';
    *out++ = '.';
    for (int i = length; i < decimals; ++i) *out++ = '0';
    copy(buffer, end);
  }
  return out;
}

char* write_significant(char* out, double value) {
  const double magnitude = std::abs(value);
  if (magnitude >= kDecades.front() && magnitude < power_of_ten(kSignificantDigits)) {
    // 10^exponent <= magnitude < 10^(exponent + 1): the first digit's decade.
    std::size_t decade = kDecades.size() - 1;
    while (magnitude < kDecades[decade]) --decade;
    const int exponent = static_cast<int>(decade) + kLowestDecade;
    int decimals = kSignificantDigits - 1 - exponent;  // in [0, 7]
    long long scaled = std::llround(value * power_of_ten(decimals));
    if (std::llabs(scaled) >= kFourDigitsEnd && decimals > 0) {  // rounded up a decade
      --decimals;
      scaled = std::llround(value * power_of_ten(decimals));
    }
    if (std::llabs(scaled) < kFourDigitsEnd) return write_scaled(out, scaled, decimals);
  }
  return std::to_chars(out, out + kMaxNumberText, value, std::chars_format::general,
                       kSignificantDigits)
      .ptr;
}

}  // namespace

char* write_number(char* out, double value, NumberQuantum q) noexcept {
  if (!std::isfinite(value)) {
    std::memcpy(out, "null", 4);
    return out + 4;
  }
  if (value == std::trunc(value) && std::abs(value) < kExactIntegerBound) {
    return std::to_chars(out, out + kMaxNumberText, static_cast<long long>(value)).ptr;
  }
  if (q.decimals < 0) return write_significant(out, value);
  const double scaled = value * power_of_ten(q.decimals);
  // Beyond 10^15 units of the quantum a double has no fraction left to round.
  if (std::abs(scaled) >= kPowersOfTen.back()) {
    return std::to_chars(out, out + kMaxNumberText, value).ptr;
  }
  return write_scaled(out, std::llround(scaled), q.decimals);
}

}  // namespace cbfstl::internal
