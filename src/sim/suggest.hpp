#pragma once
/// \file
/// "Did you mean" suggestions for unknown names in setup errors.

#include <span>
#include <string>
#include <string_view>

namespace cbfstl::sim::internal {

/// Levenshtein edit distance between a and b (case-sensitive).
[[nodiscard]] int edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `name` by edit distance (the first on a tie), or "" when there is
/// no candidate or the nearest needs more edits than half the longer name's length.
[[nodiscard]] std::string nearest_name(std::string_view name,
                                       std::span<const std::string> candidates);

/// `<what>: unknown name '<name>' (did you mean '<nearest>'?)`; without a close candidate it
/// lists the known names `(known: 'A' 'B')`, without any `(none defined)`.
[[nodiscard]] std::string unknown_name_message(std::string_view what, std::string_view name,
                                               std::span<const std::string> candidates);

}  // namespace cbfstl::sim::internal
