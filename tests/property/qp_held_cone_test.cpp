// The held cone solve (Solver::held_cone_solves; docs/design/qp-solver.md, "Method", step 4)
// on controller-like QP sequences under a planar speed cap that turns with the heading: the
// cap binds for stretches and lets go between them, rows come and go from the active set. A
// warm solver, which answers the steady cap-binding solves by holding its last active set,
// must give what a cold solver gives (the method from scratch every time), with a KKT
// certificate on every solve; it must take that way for most cap-binding solves and fall back
// to the method for the others.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "cbfstl/qp/solver.hpp"
#include "support/qp_kkt.hpp"
#include "support/test_scale.hpp"

namespace cbfstl::qp {
namespace {

constexpr int kInputs = 3;               // vx, vy in the robot frame, yaw rate
constexpr int kVariables = kInputs + 2;  // + STL and FOV slacks
constexpr int kRows = 10;
constexpr double kSpeedCap = 1.0;

// The planar speed cap || R(heading) (vx, vy) || <= kSpeedCap, as the controller writes it.
void set_speed_cap(Problem& p, double heading) {
  p.cones[0].C.setZero(2, kVariables);
  p.cones[0].C(0, 0) = std::cos(heading);
  p.cones[0].C(0, 1) = -std::sin(heading);
  p.cones[0].C(1, 0) = std::sin(heading);
  p.cones[0].C(1, 1) = std::cos(heading);
  p.cones[0].c.setZero(2);
  p.cones[0].d = kSpeedCap;
  p.set_num_cones(1);
}

// Step `step` of a slow closed loop: the nominal command's speed swings between 0.3 and 2.1
// times the cap, so that the cap binds in stretches of a few hundred steps; the rows (a few
// of them binding now and then, two with the slacks) drift with it.
Problem next_problem(std::mt19937& rng, int step) {
  std::normal_distribution<double> noise(0.0, 1.0);
  const double s = 0.004 * step;
  Problem p(Capacity{kVariables, kRows, 1});
  p.H = Matrix::Zero(kVariables, kVariables);
  for (int i = 0; i < kInputs; ++i) {
    p.H(i, i) = 2.0;
  }
  p.H(3, 3) = 2e3;
  p.H(4, 4) = 2e2;
  const double speed = kSpeedCap * (1.2 + 0.9 * std::sin(3.0 * s));
  const double direction = 0.8 * std::sin(s);
  p.f.setZero();
  p.f[0] = -2.0 * speed * std::cos(direction) + 1e-3 * noise(rng);
  p.f[1] = -2.0 * speed * std::sin(direction) + 1e-3 * noise(rng);
  p.f[2] = -2.0 * 0.5 * std::sin(2.0 * s);
  p.f[3] = 10.0;  // linear slack weights: a slack is 0 unless a row needs it
  p.f[4] = 1.0;
  for (int i = 0; i < kInputs; ++i) {
    p.lower[i] = -3.0;
    p.upper[i] = 3.0;
  }
  p.lower[3] = 0.0;
  p.lower[4] = 0.0;
  p.upper[3] = std::numeric_limits<double>::infinity();
  p.upper[4] = std::numeric_limits<double>::infinity();
  Eigen::RowVectorXd a(kVariables);
  for (int k = 0; k < kRows; ++k) {
    a.setZero();
    const double angle = 0.9 * k + 0.3 * std::sin(s + k);
    a[0] = -std::cos(angle);  // a half-plane of the velocity, as an obstacle's row is
    a[1] = -std::sin(angle);
    a[2] = 0.1 * std::cos(k + s);
    if (k == 0) a[3] = 1.0;            // the STL row
    if (k == 1 || k == 2) a[4] = 1.0;  // the FOV rows
    p.add_row(a, -0.8 - 0.6 * (1.0 + std::sin(2.0 * s + 1.3 * k)));
  }
  set_speed_cap(p, 0.5 * s);
  return p;
}

TEST(QpHeldCone, SameAnswersAsTheMethodFromScratch) {
  SolverSettings cold_settings;
  cold_settings.warm_start = false;
  const Capacity capacity{kVariables, kRows, 1};
  Solver warm(capacity);
  Solver cold(capacity, cold_settings);
  Result a(capacity);
  Result b(capacity);
  std::mt19937 rng(7);
  const int steps = cbfstl::test::scaled_count(20000);
  int cap_binding = 0;
  int held_with_rows = 0;  // held solves with a row active beside the cap
  for (int step = 0; step < steps; ++step) {
    const Problem problem = next_problem(rng, step);
    const long held_before = warm.held_cone_solves();
    const Status sa = warm.solve(problem, a);
    const Status sb = cold.solve(problem, b);
    ASSERT_EQ(sa, Status::kSolved) << "step " << step;
    ASSERT_EQ(sb, Status::kSolved) << "step " << step;
    const auto kkt = testing::check_kkt(problem, a);
    ASSERT_TRUE(kkt.ok(1e-9)) << "step " << step << ": " << kkt.describe();
    ASSERT_LE((a.u - b.u).norm(), 1e-9 * (1.0 + b.u.norm())) << "step " << step;
    ASSERT_NEAR(a.objective, b.objective, 1e-9 * (1.0 + std::abs(b.objective))) << "step " << step;
    ASSERT_NEAR(a.cone_multipliers[0], b.cone_multipliers[0], 1e-9 * (1.0 + b.cone_multipliers[0]))
        << "step " << step;
    cap_binding += b.cone_multipliers[0] > 0.0 ? 1 : 0;
    bool row_active = false;
    for (int j = 0; j < a.num_active; ++j) {
      row_active = row_active || a.active[j].kind == ConstraintKind::kRow;
    }
    held_with_rows += warm.held_cone_solves() > held_before && row_active ? 1 : 0;
  }
  EXPECT_EQ(cold.held_cone_solves(), 0);
  // The cap binds in a good share of the sequence, most of those solves hold the last
  // active set (some with rows in it), and some (the cap's onsets, a row joining or
  // leaving) run the method.
  EXPECT_GT(cap_binding, steps / 5);
  EXPECT_GT(warm.held_cone_solves(), cap_binding / 2);
  EXPECT_LT(warm.held_cone_solves(), cap_binding);
  EXPECT_GT(held_with_rows, warm.held_cone_solves() / 20);
}

// min |u - u_nom|^2 under ||u|| <= 1: u = u_nom / |u_nom|. The second solve of the same
// problem is a held one where the nominal is within kHeldSpan (100) times the cap, and the
// method's where it is farther out; both give the projection.
TEST(QpHeldCone, OnlyWithinTheHeldSpan) {
  const Capacity capacity{2, 0, 1};
  for (const double scale : {3.0, 1e3}) {
    Solver solver(capacity);
    Result result(capacity);
    Problem p(capacity);
    p.H = 2.0 * Matrix::Identity(2, 2);
    p.f << -2.0 * 0.6 * scale, -2.0 * 0.8 * scale;
    p.cones[0].C = Matrix::Identity(2, 2);
    p.cones[0].c.setZero(2);
    p.cones[0].d = 1.0;
    p.set_num_cones(1);
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(solver.solve(p, result), Status::kSolved);
      EXPECT_NEAR(result.u[0], 0.6, 1e-12) << scale;
      EXPECT_NEAR(result.u[1], 0.8, 1e-12) << scale;
      EXPECT_NEAR(result.cone_multipliers[0], 2.0 * (scale - 1.0), 1e-9 * scale) << scale;
    }
    EXPECT_EQ(solver.held_cone_solves(), scale < 100.0 ? 1 : 0) << scale;
  }
}

}  // namespace
}  // namespace cbfstl::qp
