#include "sim/suggest.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace cbfstl::sim::internal {

int edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic programme: row[j] = distance between a[0..i) and b[0..j).
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string nearest_name(std::string_view name, std::span<const std::string> candidates) {
  const std::string* best = nullptr;
  int best_distance = 0;
  for (const std::string& candidate : candidates) {
    const int d = edit_distance(name, candidate);
    if (best == nullptr || d < best_distance) {
      best = &candidate;
      best_distance = d;
    }
  }
  if (best == nullptr) return {};
  const auto longer = static_cast<int>(std::max(name.size(), best->size()));
  // Beyond half the letters changed the "suggestion" is just some other name.
  return 2 * best_distance <= longer ? *best : std::string();
}

std::string unknown_name_message(std::string_view what, std::string_view name,
                                 std::span<const std::string> candidates) {
  std::string message = std::string(what) + ": unknown name '" + std::string(name) + "'";
  if (candidates.empty()) return message + " (none defined)";
  const std::string nearest = nearest_name(name, candidates);
  if (!nearest.empty()) return message + " (did you mean '" + nearest + "'?)";
  message += " (known:";
  for (const std::string& candidate : candidates) message += " '" + candidate + "'";
  return message + ")";
}

}  // namespace cbfstl::sim::internal
