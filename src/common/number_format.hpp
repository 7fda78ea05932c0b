#pragma once
// How numbers are written in messages (setup errors, warnings, the terminal summary), one
// family for every module: short by default, exact when the reader must be able to type the
// value back. Header-only and free of any module: the control core's leaves (model, qp, stl)
// use it as well as io.

#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace cbfstl::internal {

/// Significant digits of format_number(): enough to tell apart any two values a person
/// writes, few enough that a computed bound does not flood the message (printf's `%g`).
inline constexpr int kMessageDigits = 6;

/// `value` with at most `significant_digits` significant digits, as printf's `%.*g` writes it
/// without the locale: `-1`, `0.25`, `1e+09`, `inf`, `nan`.
[[nodiscard]] inline std::string format_number(double value,
                                               int significant_digits = kMessageDigits) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general,
                                 significant_digits)
                       .ptr;
  return {buffer, end};
}

/// The shortest text that reads back to exactly `value`: `0.1`, `1e+300`, `-inf`, `nan`.
[[nodiscard]] inline std::string format_exact(double value) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return {buffer, end};
}

/// A setting's value in an error message: format_number()'s short text when it reads back to
/// exactly `value` (every value a person types with up to 6 digits: `0.25`, `100000`),
/// format_exact()'s otherwise, so that `1.0000001: must be in (0, 1]` never shows as `1`.
[[nodiscard]] inline std::string format_value(double value) {
  std::string text = format_number(value);
  double back = 0.0;
  const bool parsed =
      std::from_chars(text.data(), text.data() + text.size(), back).ec == std::errc();
  const bool exact = parsed && (back == value || (std::isnan(back) && std::isnan(value)));
  return exact ? text : format_exact(value);
}

/// `(x, y)`, each with format_value().
[[nodiscard]] inline std::string format_point(const Eigen::Vector2d& p) {
  // Built by appending: GCC 12 reports a false -Wrestrict on chained operator+ here.
  std::string text = "(";
  text += format_value(p.x());
  text += ", ";
  text += format_value(p.y());
  text += ")";
  return text;
}

}  // namespace cbfstl::internal
