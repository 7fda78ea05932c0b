// The offline monitor allocates nothing once its workspace has grown to the trace length
// (operator new is counted: tests/support/counting/), for every operator, until and since
// included (issue 15 item 13b: they used to allocate eight trace-length arrays per call).

#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/parser.hpp"

using cbfstl::testing::AllocationCounter;

namespace cbfstl::stl {
namespace {

Trace sine_trace(int samples) {
  std::vector<double> t;
  std::vector<double> x;
  std::vector<double> y;
  for (int i = 0; i < samples; ++i) {
    t.push_back(0.01 * i);
    x.push_back(std::sin(0.37 * i));
    y.push_back(std::cos(0.11 * i));
  }
  return Trace({"x", "y"}, std::move(t), {std::move(x), std::move(y)});
}

TEST(StlMonitorNoAlloc, CounterSeesAllocations) {
  const AllocationCounter counter;
  cbfstl::testing::allocate_and_free_probe();
  EXPECT_EQ(counter.count(), 1);
}

TEST(StlMonitorNoAlloc, EvaluateAllocatesNothingOnceGrown) {
  const Trace longer = sine_trace(20000);
  const Trace shorter = sine_trace(7000);
  for (const char* spec :
       {"always[0,10](eventually[0,2](x > 0))", "x until[0.5,3] y > 0", "x since[1,4] y",
        "(x until y) until[0,1] (y since[0.2,0.4] x)", "historically[0,2] x > 0 and once y > 0",
        "not (x > 0 -> abs(y) + norm(x, y) < 2) or max(x, y, 0.5) > 0", "true since y"}) {
    OfflineMonitor monitor(parse_formula(spec), {"x", "y"});
    (void)monitor.evaluate(longer);  // the workspace reaches the trace length
    long allocations = -1;
    double sink = 0.0;
    {
      const AllocationCounter counter;
      sink += monitor.evaluate(longer)[0];
      sink += monitor.evaluate(shorter)[0];
      sink += monitor.evaluate(longer)[19999];
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << spec;
    EXPECT_FALSE(std::isnan(sink));
  }
}

}  // namespace
}  // namespace cbfstl::stl
