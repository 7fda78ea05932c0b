#pragma once
// The checks of every settings struct's validate() (and of the other setup-time inputs: world
// shapes, pedestrian scripts, track files): a failed check throws cbfstl::SettingError with
// the field's path, the value as text and the rule, so that messages read the same in every
// module and the scenario loader can point at the value without parsing the message.
// Header-only and free of any module, like number_format.hpp.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

#include "cbfstl/error.hpp"
#include "common/number_format.hpp"

namespace cbfstl::internal {

/// The text a value is shown with in a SettingError.
[[nodiscard]] inline std::string value_text(double value) { return format_value(value); }
[[nodiscard]] inline std::string value_text(int value) { return std::to_string(value); }
[[nodiscard]] inline std::string value_text(const Eigen::Vector2d& p) { return format_point(p); }

/// Throws SettingError(field, value_text(value), rule) unless `ok`.
template <class T>
void require(bool ok, const std::string& field, const T& value, std::string_view rule) {
  if (!ok) throw SettingError(field, value_text(value), std::string(rule));
}

/// The rule a number breaks when it should be finite and `> 0` (`>= 0`): stated plainly for
/// a finite value, with "finite" for nan and inf.
[[nodiscard]] inline std::string_view positive_rule(double value) {
  return std::isfinite(value) ? "must be > 0" : "must be a finite number > 0";
}
[[nodiscard]] inline std::string_view non_negative_rule(double value) {
  return std::isfinite(value) ? "must be >= 0" : "must be a finite number >= 0";
}

/// The fields of one settings struct under its section name: `SettingCheck("controller")`
/// names its fields `controller.max_speed`.
class SettingCheck {
 public:
  explicit SettingCheck(std::string section) : section_(std::move(section)) {}

  /// `section.field`.
  [[nodiscard]] std::string path(std::string_view field) const {
    std::string text = section_;
    text += '.';
    text += field;
    return text;
  }

  /// Throws for `field` unless `ok`.
  template <class T>
  void require(bool ok, std::string_view field, const T& value, std::string_view rule) const {
    internal::require(ok, path(field), value, rule);
  }
  /// Finite and > 0.
  void positive(std::string_view field, double value) const {
    require(std::isfinite(value) && value > 0.0, field, value, positive_rule(value));
  }
  /// Finite and >= 0.
  void non_negative(std::string_view field, double value) const {
    require(std::isfinite(value) && value >= 0.0, field, value, non_negative_rule(value));
  }
  /// Neither nan nor inf.
  void finite(std::string_view field, double value) const {
    require(std::isfinite(value), field, value, "must be finite");
  }
  /// Throws for `field`, whose value is shown as `value` (empty: none shown).
  [[noreturn]] void fail(std::string_view field, std::string value, std::string_view rule) const {
    throw SettingError(path(field), std::move(value), std::string(rule));
  }

 private:
  std::string section_;
};

}  // namespace cbfstl::internal
