#pragma once
// The report page with its scripts and styles inlined: web/src/report.html as assembled at
// build time by embed_template.cmake (generated report_template.cpp).

#include <string_view>

namespace cbfstl::internal {

/// Marks where the run data goes in the page (exactly once).
inline constexpr std::string_view kRunDataMarker = "@CBFSTL_RUN_DATA@";

/// The assembled page.
[[nodiscard]] std::string_view report_template() noexcept;

}  // namespace cbfstl::internal
