#pragma once
// How the report writes its numbers (the quantisation of report_data.hpp): exact integers,
// a fixed number of decimals, or 4 significant digits, each the shortest plain text for the
// rounded value. Written with integer arithmetic into a caller's buffer: the report has
// hundreds of thousands of them, and std::to_chars with a precision formats like printf, several
// times slower.

#include <cstddef>

namespace cbfstl::internal {

/// How a number is shortened: `decimals` >= 0 rounds to that many decimals (at most 15);
/// kFourSignificantDigits (-1) keeps 4 significant digits.
struct NumberQuantum {
  int decimals = -1;
};
inline constexpr NumberQuantum kFourSignificantDigits{-1};

/// Room for any text write_number() writes (the longest, a 16-digit number with a sign and a
/// point, has 18 characters).
inline constexpr std::size_t kMaxNumberText = 32;

/// Writes `value` at `out` (room for kMaxNumberText characters) and returns the end:
/// - non-finite: `null` (JSON has no infinity);
/// - an integer below 1e9 in magnitude (counts, flags, status codes): exactly, `-3`;
/// - decimals >= 0: rounded to that many decimals, trailing zeros dropped, `1.5`, `-0.05`, `0`
///   (never `-0`);
/// - 4 significant digits: in plain notation for magnitudes in [1e-4, 1e4), `0.0001235`,
///   `12.35`, `-1235`, otherwise in exponent notation, `1.235e+05`, like printf's `%.4g`.
[[nodiscard]] char* write_number(char* out, double value, NumberQuantum q) noexcept;

}  // namespace cbfstl::internal
