#include "cbfstl/sim/trace.hpp"

#include <cstdio>
#include <cstring>

namespace cbfstl::sim {

std::string_view TraceRecord::active() const noexcept {
  return {active_text.data(), std::strlen(active_text.data())};
}

void format_active_rows(const control::StepResult& result,
                        std::array<char, kActiveTextCapacity>& out) noexcept {
  const auto num_inputs = static_cast<int>(result.input.size());
  std::size_t length = 0;
  out[0] = '\0';
  for (int i = 0; i < result.num_active; ++i) {
    const control::ActiveRow& row = result.active[static_cast<std::size_t>(i)];
    char item[48];
    int n = 0;
    switch (row.kind) {
      case control::ActiveRow::Kind::kTermRow: {
        const std::string_view term = control::to_string(row.term);
        n = std::snprintf(item, sizeof(item), "%.*s[%d]", static_cast<int>(term.size()),
                          term.data(), row.index);
        break;
      }
      case control::ActiveRow::Kind::kInputBound:
        n = std::snprintf(item, sizeof(item), "input[%d]", row.index);
        break;
      case control::ActiveRow::Kind::kSpeedCap:
        n = std::snprintf(item, sizeof(item), "speed_cap");
        break;
      case control::ActiveRow::Kind::kSlackBound:
        n = std::snprintf(item, sizeof(item), "slack[%d]", row.index - num_inputs);
        break;
    }
    if (n <= 0) continue;
    const std::size_t separator = length > 0 ? 1 : 0;
    // Every item but the last leaves room for " ..." so a cut list can always say so.
    const std::size_t reserve = i + 1 < result.num_active ? 4 : 0;
    if (length + separator + static_cast<std::size_t>(n) + reserve + 1 > out.size()) {
      const char* ellipsis = separator > 0 ? " ..." : "...";
      std::memcpy(out.data() + length, ellipsis, std::strlen(ellipsis) + 1);
      return;
    }
    if (separator > 0) out[length++] = ' ';
    std::memcpy(out.data() + length, item, static_cast<std::size_t>(n));
    length += static_cast<std::size_t>(n);
    out[length] = '\0';
  }
}

}  // namespace cbfstl::sim
