#pragma once
// Shortest round-trip text for a double, shared by to_string() and the CLI's CSV output.

#include <charconv>
#include <cmath>
#include <string>

#include "stl/text.hpp"

namespace cbfstl::stl::internal {

/// Shortest text that reads back to exactly v; "inf", "-inf", "nan" for the specials;
/// negative numbers are parenthesised so that the text is a valid primary expression.
inline std::string format_number(double v, bool parenthesise_negative = true) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : (parenthesise_negative ? "(-inf)" : "-inf");
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  std::string text(buffer, result.ptr);
  if (v < 0 && parenthesise_negative) text = concat({"(", text, ")"});
  return text;
}

}  // namespace cbfstl::stl::internal
