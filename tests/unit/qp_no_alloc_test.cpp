// qp::Solver::solve must not allocate: this executable replaces the global operator new and
// counts calls while a flag is set.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "cbfstl/qp/solver.hpp"
#include "support/qp_random.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_alloc(size); }
void* operator new[](std::size_t size) { return counted_alloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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

  g_allocations = 0;
  g_counting = true;
  for (const Problem& problem : problems) {
    ++statuses[static_cast<int>(solver.solve(problem, result))];
  }
  solver.reset();
  solver.solve(problems.front(), result);
  g_counting = false;

  EXPECT_EQ(g_allocations.load(), 0);
  // The counter itself works.
  g_counting = true;
  void* probe = ::operator new(16);
  g_counting = false;
  ::operator delete(probe);
  EXPECT_EQ(g_allocations.load(), 1);
  EXPECT_GT(statuses[static_cast<int>(Status::kSolved)], 100);
  EXPECT_GT(statuses[static_cast<int>(Status::kInfeasible)], 10);
  EXPECT_EQ(statuses[static_cast<int>(Status::kInvalidInput)], 1);
}

}  // namespace
}  // namespace cbfstl::qp
