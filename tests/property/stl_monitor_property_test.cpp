// The offline monitor against the brute-force reference (tests/support/stl_reference) on
// seeded random formulas x random traces, and the text form of every formula read back.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/parser.hpp"
#include "support/stl_random.hpp"
#include "support/stl_reference.hpp"

namespace cbfstl::stl {
namespace {

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST(StlMonitorProperty, OfflineMatchesBruteForceReference) {
  std::mt19937 rng(20240611);
  int compared = 0;
  for (int n = 0; n < 10000; ++n) {
    const Formula f = testing::random_formula(rng, 1 + n % 4);
    const Trace trace = testing::random_trace(rng, 24);
    const std::vector<double> fast = robustness_signal(f, trace);
    const std::vector<double> reference = testing::reference_robustness(f, trace);
    ASSERT_EQ(fast.size(), reference.size());
    for (std::size_t i = 0; i < fast.size(); ++i) {
      ASSERT_TRUE(same_value(fast[i], reference[i]))
          << "formula " << to_string(f) << "\nsample " << i << " of " << fast.size()
          << " at t = " << trace.times()[i] << ": monitor " << fast[i] << ", reference "
          << reference[i];
      ++compared;
    }
  }
  EXPECT_GT(compared, 100000);
}

TEST(StlMonitorProperty, TextFormReadsBackToTheSameFormula) {
  std::mt19937 rng(7);
  for (int n = 0; n < 3000; ++n) {
    const Formula f = testing::random_formula(rng, 1 + n % 5);
    const std::string text = to_string(f);
    const Formula g = parse_formula(text);
    ASSERT_TRUE(same_structure(f, g)) << text << "\nread back as\n" << to_string(g);
  }
}

}  // namespace
}  // namespace cbfstl::stl
