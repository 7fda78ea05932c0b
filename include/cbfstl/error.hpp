#pragma once
/// \file
/// The exception types cbfstl throws, and only at setup time (constructing settings,
/// loading a scenario, parsing a specification). The control step never throws.

#include <stdexcept>
#include <string>
#include <utility>

namespace cbfstl {

/// A setup error. The message names the field or source position and the bad value, e.g.
/// `controller.max_speed = -1: must be > 0`.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A setting that breaks a rule, with the parts of its message as data, so that a caller (the
/// scenario loader) can point at the value in a file without reading the message text:
/// `[where: ]field = value: rule`, or `[where: ]field: rule` when there is no single value to
/// show (e.g. `world.walls[0]: 1 points: needs >= 2`).
class SettingError : public Error {
 public:
  /// `field` the dotted path of the setting (`controller.max_speed`), `value` its text as
  /// shown (may be empty), `rule` what it breaks (`must be > 0`), `where` the source position
  /// (`FILE:LINE:COL`, or empty when the setting was not read from a file).
  SettingError(std::string field, std::string value, std::string rule, std::string where = {})
      : Error(message_of(where, field, value, rule)),
        where_(std::move(where)),
        field_(std::move(field)),
        value_(std::move(value)),
        rule_(std::move(rule)) {}

  [[nodiscard]] const std::string& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  [[nodiscard]] const std::string& rule() const noexcept { return rule_; }

 private:
  static std::string message_of(const std::string& where, const std::string& field,
                                const std::string& value, const std::string& rule) {
    std::string message = where.empty() ? field : where + ": " + field;
    if (!value.empty()) message += " = " + value;
    return message + ": " + rule;
  }

  std::string where_;
  std::string field_;
  std::string value_;
  std::string rule_;
};

}  // namespace cbfstl
