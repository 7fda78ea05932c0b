#include "cbfstl/stl/trace.hpp"

#include <cmath>
#include <set>

#include "cbfstl/error.hpp"

namespace cbfstl::stl {

Trace::Trace(std::vector<std::string> names, std::vector<double> times,
             std::vector<std::vector<double>> columns)
    : names_(std::move(names)), times_(std::move(times)), columns_(std::move(columns)) {
  if (names_.size() != columns_.size()) {
    throw Error("trace: " + std::to_string(names_.size()) + " column names for " +
                std::to_string(columns_.size()) + " columns");
  }
  std::set<std::string> seen;
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c].empty()) throw Error("trace: column " + std::to_string(c) + " has an empty name");
    if (!seen.insert(names_[c]).second) throw Error("trace: column '" + names_[c] + "' repeated");
    if (columns_[c].size() != times_.size()) {
      throw Error("trace: column '" + names_[c] + "' has " + std::to_string(columns_[c].size()) +
                  " samples, expected " + std::to_string(times_.size()));
    }
  }
  for (std::size_t i = 0; i < times_.size(); ++i) {
    if (!std::isfinite(times_[i])) {
      throw Error("trace: time[" + std::to_string(i) + "] = " + std::to_string(times_[i]) +
                  ": must be finite");
    }
    if (i > 0 && !(times_[i] > times_[i - 1])) {
      throw Error("trace: time[" + std::to_string(i) + "] = " + std::to_string(times_[i]) +
                  ": must be greater than time[" + std::to_string(i - 1) +
                  "] = " + std::to_string(times_[i - 1]));
    }
  }
}

std::optional<std::size_t> Trace::find(const std::string& name) const noexcept {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == name) return c;
  }
  return std::nullopt;
}

}  // namespace cbfstl::stl
