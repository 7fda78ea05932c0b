#pragma once
/// \file
/// Number formatting for setup error messages (model and cbf share it).

#include <cstdio>
#include <string>

namespace cbfstl::model::internal {

/// Shortest readable form of a value for an error message: `-1`, `0.25`, `1e+09`, `nan`.
inline std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

}  // namespace cbfstl::model::internal
