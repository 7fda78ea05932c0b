// qp::Solver::solve must not allocate: this executable links the counting operator new
// (tests/support/counting/).
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "cbfstl/qp/solver.hpp"
#include "support/qp_random.hpp"

using cbfstl::testing::AllocationCounter;

namespace cbfstl::qp {
namespace {

TEST(QpNoAlloc, SolveNeverAllocates) {
  testing::RandomProblemOptions options;
  options.max_variables = 8;
  options.max_rows = 40;
  options.max_cones = 2;
  std::mt19937 rng(7);
  std::vector<Problem> problems;
  for (int i = 0; i < 2000; ++i) {
    problems.push_back(testing::random_problem(rng, options));
  }
  // An invalid one too.
  problems.push_back(problems.front());
  problems.back().f[0] = std::numeric_limits<double>::quiet_NaN();
  Solver solver(testing::random_capacity(options));
  Result result(testing::random_capacity(options));
  int statuses[4] = {0, 0, 0, 0};

  long allocations = -1;
  {
    const AllocationCounter counter;
    for (const Problem& problem : problems) {
      ++statuses[static_cast<int>(solver.solve(problem, result))];
    }
    solver.reset();
    solver.solve(problems.front(), result);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  // The counter itself works.
  {
    const AllocationCounter counter;
    cbfstl::testing::allocate_and_free_probe();
    EXPECT_EQ(counter.count(), 1);
  }
  EXPECT_GT(statuses[static_cast<int>(Status::kSolved)], 100);
  EXPECT_GT(statuses[static_cast<int>(Status::kInfeasible)], 10);
  EXPECT_EQ(statuses[static_cast<int>(Status::kInvalidInput)], 1);
}

}  // namespace
}  // namespace cbfstl::qp
