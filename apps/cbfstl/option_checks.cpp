#include "option_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace cbfstl::app {
namespace {

// Whole-string parse (no sign prefix, locale or trailing text): what CLI11 converts the same.
template <typename Number>
std::errc parse_whole(std::string_view text, Number& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || (ec == std::errc() && ptr != end)) return std::errc::invalid_argument;
  return ec;
}

std::string in_quotes(std::string_view text) { return "'" + std::string(text) + "'"; }

}  // namespace

CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        const std::errc parsed = parse_whole(text, value);
        if (parsed == std::errc::result_out_of_range) {
          return in_quotes(text) + " is out of range; expected seconds > 0, e.g. 30";
        }
        if (parsed != std::errc()) {
          return in_quotes(text) + " is not a number; expected seconds > 0, e.g. 30";
        }
        if (!std::isfinite(value)) {
          return in_quotes(text) + " is not a finite number; expected seconds > 0, e.g. 30";
        }
        if (value <= 0.0) return text + " s: must be > 0";
        return {};
      },
      "SECONDS>0");
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint32_t value = 0;
        if (parse_whole(text, value) != std::errc()) {
          return in_quotes(text) + " is not a seed: expected an integer from 0 to " +
                 std::to_string(std::numeric_limits<std::uint32_t>::max());
        }
        return {};
      },
      "0..4294967295");
}

CLI::Validator positive_count() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int value = 0;
        if (parse_whole(text, value) != std::errc() || value < 1) {
          return in_quotes(text) + " is not a count: expected an integer >= 1";
        }
        return {};
      },
      "N>=1");
}

}  // namespace cbfstl::app
