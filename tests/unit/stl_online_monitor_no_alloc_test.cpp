// The online monitor allocates nothing per sample once its buffers have reached their final
// size (operator new is counted: tests/support/counting/).

#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "cbfstl/stl/online_monitor.hpp"
#include "cbfstl/stl/parser.hpp"

using cbfstl::testing::AllocationCounter;

namespace cbfstl::stl {
namespace {

TEST(StlOnlineMonitorNoAlloc, CounterSeesAllocations) {
  const AllocationCounter counter;
  cbfstl::testing::allocate_and_free_probe();
  EXPECT_EQ(counter.count(), 1);
}

TEST(StlOnlineMonitor, SteadyStateAllocatesNothing) {
  for (const char* spec : {"always[0,10](eventually[0,2](x > 0))", "x until[0.5,3] y > 0",
                           "historically[0,2] x > 0 and once y > 0", "x since[1,4] y",
                           "historically (x > -10)", "true since y"}) {
    OnlineMonitor m(parse_formula(spec), {"x", "y"});
    double sample[2];
    const auto feed = [&](int from, int to) {
      for (int i = from; i < to; ++i) {
        sample[0] = std::sin(0.37 * i);
        sample[1] = std::cos(0.11 * i);
        ASSERT_EQ(m.push(0.01 * i, sample).status, PushStatus::kOk);
      }
    };
    feed(0, 5000);  // buffers reach their final size
    long allocations = -1;
    {
      const AllocationCounter counter;
      feed(5000, 20000);
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << spec;
  }
}

}  // namespace
}  // namespace cbfstl::stl
