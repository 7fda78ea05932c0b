#include "stl/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace cbfstl::stl::internal {
namespace {

bool same_letter(char a, char b) {
  return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
}

// Case-insensitive edit distance where swapping two neighbours counts as one edit (the
// "optimal string alignment" distance): a case slip and a transposition ("widht") are the
// commonest typos.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic programme: d(i-2, .), d(i-1, .), d(i, .).
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (same_letter(a[i - 1], b[j - 1]) ? 0 : 1);
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && same_letter(a[i - 1], b[j - 2]) && same_letter(a[i - 2], b[j - 1])) {
        row[j] = std::min(row[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return previous[b.size()];
}

}  // namespace

std::string nearest_name(std::string_view name, std::span<const std::string> candidates) {
  // Accept up to a third of the longer name, at least one edit: "Hom" -> "Home",
  // "robto.x" -> "robot.x", but not "x" -> "y".
  std::string best;
  std::size_t best_distance = 0;
  for (const std::string& candidate : candidates) {
    if (candidate == name) continue;
    const std::size_t d = edit_distance(name, candidate);
    const std::size_t limit = std::max<std::size_t>(1, std::max(name.size(), candidate.size()) / 3);
    // A one-letter name is never a typo of another one-letter name: that is a different name.
    if (d > limit || d >= std::max(name.size(), candidate.size())) continue;
    if (best.empty() || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view name, std::span<const std::string> candidates) {
  const std::string best = nearest_name(name, candidates);
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

std::string unknown_name_rule(std::string_view name, std::span<const std::string> candidates) {
  std::string message = "unknown name '" + std::string(name) + "'";
  if (candidates.empty()) return message + " (none defined)";
  const std::string hint = did_you_mean(name, candidates);
  if (!hint.empty()) return message + hint;
  message += " (known:";
  for (const std::string& candidate : candidates) message += " '" + candidate + "'";
  return message + ")";
}

}  // namespace cbfstl::stl::internal
