// The kept box-bound factors (SolverSettings::reuse_box_prefix) on controller-like QP
// sequences: H mostly fixed, f, rows and the box changing every step, the slacks' lower
// bounds active most of the time. A solver that reuses them must give what a solver that
// never does gives, with a KKT certificate on every solve, and must actually reuse them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cbfstl/qp/solver.hpp"
#include "support/qp_kkt.hpp"
#include "support/test_scale.hpp"

namespace cbfstl::qp {
namespace {

constexpr int kInputs = 3;
constexpr int kVariables = kInputs + 2;  // + STL and FOV slacks
constexpr int kRows = 12;

// H = diag(2q, 2q, 2q, 2w_s, 2w_f) plus a small coupling of the inputs; `variant` picks
// one of a few, so that H changes now and then (a new factor must drop the kept one).
Matrix cost_matrix(int variant) {
  Matrix H = Matrix::Zero(kVariables, kVariables);
  for (int i = 0; i < kInputs; ++i) H(i, i) = 2.0;
  H(0, 1) = H(1, 0) = 0.2 * variant;
  H(3, 3) = 2e3;
  H(4, 4) = 2e2 * (1 + variant);
  return H;
}

Problem next_problem(std::mt19937& rng, int step, int h_variant) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Problem p(Capacity{kVariables, kRows, 1});
  const double s = 0.01 * step;
  p.H = cost_matrix(h_variant);
  p.f.setZero();
  for (int i = 0; i < kInputs; ++i) p.f[i] = -2.0 * (std::sin(s + i) + 0.3 * normal(rng));
  p.f[3] = 10.0 + unit(rng);  // linear slack weights: a slack is 0 unless a row needs it
  p.f[4] = 1.0 + unit(rng);
  for (int i = 0; i < kInputs; ++i) {
    p.lower[i] = -0.8;  // tight enough to bind now and then
    p.upper[i] = 0.8;
  }
  p.lower[3] = 0.0;
  p.lower[4] = 0.0;
  // Now and then a slack column has no row and is pinned to 0, as the controller does.
  p.upper[3] = unit(rng) < 0.1 ? 0.0 : std::numeric_limits<double>::infinity();
  p.upper[4] = std::numeric_limits<double>::infinity();
  Eigen::RowVectorXd a(kVariables);
  for (int k = 0; k < kRows; ++k) {
    a.setZero();
    for (int i = 0; i < kInputs; ++i) a[i] = std::cos(0.7 * k + i + 0.2 * s) + 0.05 * normal(rng);
    if (k == 0) a[3] = 1.0;            // the STL row
    if (k == 1 || k == 2) a[4] = 1.0;  // the FOV rows
    // Rows 0-2 ask for more than the inputs give at times, so the slacks move off 0.
    const double rhs = k < 3 ? 0.5 + std::sin(3.0 * s + k) : -0.8 + 0.9 * std::sin(s + k);
    p.add_row(a, rhs);
  }
  p.cones[0].C.setZero(2, kVariables);
  p.cones[0].C(0, 0) = 0.6;
  p.cones[0].C(1, 1) = 0.6;
  p.cones[0].C(0, 2) = 0.1;
  p.cones[0].c.setZero(2);
  p.cones[0].d = 0.9;
  p.set_num_cones(1);
  return p;
}

TEST(QpBoxPrefix, SameAnswersAsAddingTheBoundsEachTime) {
  SolverSettings reuse;
  SolverSettings fresh;
  fresh.reuse_box_prefix = false;
  const Capacity capacity{kVariables, kRows, 1};
  Solver with_reuse(capacity, reuse);
  Solver without_reuse(capacity, fresh);
  Result a(capacity);
  Result b(capacity);
  std::mt19937 rng(42);
  const int steps = cbfstl::test::scaled_count(20000);
  int slack_positive = 0;
  for (int step = 0; step < steps; ++step) {
    const int h_variant = (step / 500) % 3;
    const Problem problem = next_problem(rng, step, h_variant);
    const Status sa = with_reuse.solve(problem, a);
    const Status sb = without_reuse.solve(problem, b);
    ASSERT_EQ(sa, sb) << "step " << step;
    const auto kkt = testing::check_kkt(problem, a);
    ASSERT_TRUE(kkt.ok(1e-9)) << "step " << step << ": " << kkt.describe();
    ASSERT_LE((a.u - b.u).norm(), 1e-9 * (1.0 + b.u.norm())) << "step " << step;
    ASSERT_NEAR(a.objective, b.objective, 1e-9 * (1.0 + std::abs(b.objective))) << "step " << step;
    slack_positive += a.u[3] > 1e-9 || a.u[4] > 1e-9 ? 1 : 0;
  }
  // The sequence exercises both cases, and the kept factors are used for most solves.
  EXPECT_GT(slack_positive, steps / 20);
  EXPECT_LT(slack_positive, steps - steps / 20);
  EXPECT_GT(with_reuse.box_prefix_starts(), steps / 2);
  EXPECT_EQ(without_reuse.box_prefix_starts(), 0);
}

// A kept start whose multipliers turn negative (the bound no longer binds) must not be used:
// the solve starts afresh and still finds the optimum.
TEST(QpBoxPrefix, NotUsedWhenTheBoundNoLongerBinds) {
  const Capacity capacity{2, 1, 0};
  Solver solver(capacity);
  Result result(capacity);
  Problem p(capacity);
  p.H = Matrix::Identity(2, 2) * 2.0;
  p.lower << 0.5, -10.0;
  p.upper << 10.0, 10.0;
  p.A.row(0) << 0.0, 1.0;
  p.b[0] = -5.0;
  p.set_num_rows(1);
  // min (u0 + 1)^2 + u1^2: u0 = 0.5 on its lower bound. The second solve adds that bound
  // first (from the warm start) and keeps its factors, the third starts from them.
  p.f << 2.0, 0.0;
  for (int k = 0; k < 3; ++k) ASSERT_EQ(solver.solve(p, result), Status::kSolved);
  EXPECT_EQ(solver.box_prefix_starts(), 1);
  EXPECT_NEAR(result.u[0], 0.5, 1e-12);
  EXPECT_NEAR(result.objective, 0.5 * 0.5 + 2.0 * 0.5, 1e-12);
  // Now the minimum is inside the box: the bound's multiplier would be negative.
  p.f << -2.0, 0.0;
  ASSERT_EQ(solver.solve(p, result), Status::kSolved);
  EXPECT_EQ(solver.box_prefix_starts(), 1);
  EXPECT_NEAR(result.u[0], 1.0, 1e-12);
  EXPECT_NEAR(result.u[1], 0.0, 1e-12);
}

}  // namespace
}  // namespace cbfstl::qp
