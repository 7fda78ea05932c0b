#pragma once
/// \file
/// The one exception type cbfstl throws, and only at setup time (constructing settings,
/// loading a scenario, parsing a specification). The control step never throws.

#include <stdexcept>
#include <string>

namespace cbfstl {

/// A setup error. The message names the field or source position and the bad value, e.g.
/// `controller.max_speed = -1: must be > 0`.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace cbfstl
