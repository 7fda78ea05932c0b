#pragma once
// The reference scenario (scenarios/reference.yaml), embedded at build time so that
// `cbfstl run` without arguments works from any directory.

#include <string_view>

namespace cbfstl::app {

[[nodiscard]] std::string_view reference_scenario_yaml() noexcept;

}  // namespace cbfstl::app
