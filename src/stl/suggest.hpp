#pragma once
/// \file
/// "Did you mean" suggestions for misspelled names in setup errors: specification signals and
/// operators (stl), places and regions (sim), scenario keys (io). One rule everywhere, so a
/// typo gets the same help whatever it names.

#include <span>
#include <string>
#include <string_view>

namespace cbfstl::stl::internal {

/// The candidate closest to `name` by case-insensitive edit distance if it is close enough to
/// be a plausible misspelling (at most a third of the longer name's letters, at least one
/// edit), else empty. An exact match is not a suggestion.
[[nodiscard]] std::string nearest_name(std::string_view name,
                                       std::span<const std::string> candidates);

/// The one form of a suggestion in a message, ` (did you mean 'X'?)`, or "" without a close
/// candidate.
[[nodiscard]] std::string did_you_mean(std::string_view name,
                                       std::span<const std::string> candidates);

/// `unknown name '<name>' (did you mean '<nearest>'?)`; without a close candidate it lists
/// the known names `(known: 'A' 'B')`, without any `(none defined)`.
[[nodiscard]] std::string unknown_name_rule(std::string_view name,
                                            std::span<const std::string> candidates);

}  // namespace cbfstl::stl::internal
