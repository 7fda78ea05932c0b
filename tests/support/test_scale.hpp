#pragma once
// Size of the randomized test campaigns. The release pass of `make test` runs every campaign
// at full size; the sanitizer pass (10-50x slower per operation) sets CBFSTL_TEST_SCALE in its
// ctest preset to run a seeded prefix of the same campaign, so both passes stay within CI time.

#include <algorithm>
#include <cstdlib>

namespace cbfstl::test {

/// `full` scaled by CBFSTL_TEST_SCALE (a number in (0, 1], default 1), at least `minimum`.
inline int scaled_count(int full, int minimum = 100) {
  const char* text = std::getenv("CBFSTL_TEST_SCALE");
  const double scale = text != nullptr ? std::strtod(text, nullptr) : 1.0;
  if (!(scale > 0.0 && scale <= 1.0)) return full;
  return std::max(std::min(minimum, full), static_cast<int>(full * scale));
}

/// `seed`, or CBFSTL_TEST_SEED when it is set: to run a campaign on other seeds by hand.
inline unsigned campaign_seed(unsigned seed) {
  const char* text = std::getenv("CBFSTL_TEST_SEED");
  return text != nullptr ? static_cast<unsigned>(std::strtoul(text, nullptr, 10)) : seed;
}

}  // namespace cbfstl::test
