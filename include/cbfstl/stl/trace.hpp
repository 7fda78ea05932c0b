#pragma once
/// \file
/// A sampled trace: strictly increasing sample times t_0 < t_1 < ... [s] (not necessarily
/// uniform) and named numeric columns, stored column-major.

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace cbfstl::stl {

class Trace {
 public:
  Trace() = default;
  /// Throws cbfstl::Error if a column's length differs from the number of times, a name is
  /// empty or repeated, or the times are not finite and strictly increasing.
  Trace(std::vector<std::string> names, std::vector<double> times,
        std::vector<std::vector<double>> columns);

  [[nodiscard]] std::size_t size() const noexcept { return times_.size(); }
  [[nodiscard]] bool empty() const noexcept { return times_.empty(); }
  [[nodiscard]] std::span<const double> times() const noexcept { return times_; }
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  [[nodiscard]] std::span<const double> column(std::size_t c) const noexcept { return columns_[c]; }
  [[nodiscard]] std::optional<std::size_t> find(const std::string& name) const noexcept;

 private:
  std::vector<std::string> names_;
  std::vector<double> times_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace cbfstl::stl
