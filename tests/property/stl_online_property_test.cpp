// The online monitor against the offline one on seeded random formulas x random traces:
// every sample answered exactly once, in order, with the offline value, and no later than
// the first sample after t_i + horizon.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/online_monitor.hpp"
#include "support/stl_random.hpp"

namespace cbfstl::stl {
namespace {

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST(StlOnlineProperty, AgreesWithOfflineOnEverySample) {
  std::mt19937 rng(99);
  for (int n = 0; n < 4000; ++n) {
    const Formula f = testing::random_formula(rng, 1 + n % 4);
    const Trace trace = testing::random_trace(rng, 30);
    const std::vector<double> offline = robustness_signal(f, trace);
    OnlineMonitor monitor(f, trace.names());
    const double horizon = monitor.horizon();
    ASSERT_EQ(horizon, future_horizon(f));
    std::vector<double> online;
    const auto t = trace.times();
    std::vector<double> sample(trace.names().size());
    const auto check = [&](const OnlineAnswer& a, std::size_t pushed) {
      ASSERT_EQ(a.index, online.size()) << to_string(f);
      ASSERT_EQ(a.time, t[a.index]);
      online.push_back(a.robustness);
      // Not later than needed: the sample before the one that finalised it was still
      // within t_i + horizon (tolerance: one kTimeTolerance per nesting level).
      if (pushed > a.index && std::isfinite(horizon)) {
        ASSERT_LE(t[pushed - 1], t[a.index] + horizon + 1e-6)
            << to_string(f) << " answered late for sample " << a.index;
      }
    };
    for (std::size_t i = 0; i < trace.size(); ++i) {
      for (std::size_t c = 0; c < sample.size(); ++c) sample[c] = trace.column(c)[i];
      const PushResult r = monitor.push(t[i], sample);
      ASSERT_EQ(r.status, PushStatus::kOk);
      for (const auto& a : r.answers) {
        check(a, i);
        ASSERT_EQ(a.delay, t[i] - a.time);
      }
    }
    for (const auto& a : monitor.finish()) check(a, trace.size());
    ASSERT_EQ(online.size(), offline.size()) << to_string(f);
    for (std::size_t i = 0; i < online.size(); ++i) {
      ASSERT_TRUE(same_value(online[i], offline[i]))
          << to_string(f) << "\nsample " << i << ": online " << online[i] << ", offline "
          << offline[i];
    }
  }
}

}  // namespace
}  // namespace cbfstl::stl
