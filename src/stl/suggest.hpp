#pragma once
// "Did you mean" suggestions for misspelled names.

#include <string>
#include <string_view>
#include <vector>

namespace cbfstl::stl::internal {

/// The candidate closest to `name` by edit distance if it is close enough to be a plausible
/// misspelling, else empty.
[[nodiscard]] std::string nearest_name(std::string_view name,
                                       const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" or "".
[[nodiscard]] std::string did_you_mean(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace cbfstl::stl::internal
