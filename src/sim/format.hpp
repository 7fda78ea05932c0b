#pragma once
/// \file
/// Value formatting for the sim module's setup error messages.

#include <Eigen/Core>
#include <string>

#include "model/format.hpp"

namespace cbfstl::sim::internal {

using model::internal::format_number;

/// `(x, y)` with format_number's short form.
inline std::string format_point(const Eigen::Vector2d& p) {
  // Built by appending: GCC 12 reports a false -Wrestrict on chained operator+ here.
  std::string text = "(";
  text += format_number(p.x());
  text += ", ";
  text += format_number(p.y());
  text += ")";
  return text;
}

}  // namespace cbfstl::sim::internal
