#pragma once
// Numbers as specification text: what to_string() writes for a constant or a time bound, so
// that the printed formula parses back to the same one.

#include <cmath>
#include <string>

#include "common/number_format.hpp"
#include "stl/text.hpp"

namespace cbfstl::stl::internal {

/// The shortest text that reads back to exactly v (cbfstl::internal::format_exact), with
/// `nan` for any NaN and negative numbers parenthesised so that the text is a valid primary
/// expression.
inline std::string format_literal(double v) {
  if (std::isnan(v)) return "nan";  // whatever its sign bit
  const std::string text = cbfstl::internal::format_exact(v);
  return v < 0 ? concat({"(", text, ")"}) : text;
}

}  // namespace cbfstl::stl::internal
