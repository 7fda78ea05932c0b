// qp::Solver against the enumeration reference on seeded random small problems, with the
// KKT conditions of every solve checked independently from the returned multipliers.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "cbfstl/qp/solver.hpp"
#include "support/qp_kkt.hpp"
#include "support/qp_random.hpp"
#include "support/qp_reference.hpp"
#include "support/test_scale.hpp"

namespace cbfstl::qp {
namespace {

constexpr double kKkt = 1e-9;
constexpr double kFarAway = 1e3;  // |u| of a reference optimum; the data are O(1)

struct Tally {
  int solved = 0;
  int infeasible = 0;
  int cone_active = 0;
  int hard_empty = 0;
  int far_away = 0;
  int touching = 0;
  int failures = 0;
};

// A copy where zero rows with b > 0 (which no u can influence) are made harmless, so the
// least-violation value of the remaining rows can be checked.
Problem without_violated_zero_rows(const Problem& problem) {
  Problem out = problem;
  for (int i = 0; i < problem.num_rows(); ++i) {
    if (problem.A.row(i).norm() == 0.0 && problem.b[i] > 0.0) {
      out.b[i] = 0.0;
    }
  }
  return out;
}

// result.primal_residual by its definition (result.hpp), from the problem and result.u alone:
// the solver takes the rows' share from its last scan, and this checks that it is the same.
double primal_residual_by_definition(const Problem& problem, const Vector& u) {
  double worst = 0.0;
  for (int i = 0; i < problem.num_rows(); ++i) {
    const double norm = problem.A.row(i).norm();
    const double gap = problem.b[i] - (problem.A.row(i) * u).value();
    worst = std::max(worst, norm > 0.0 ? gap / norm : gap);
  }
  for (int j = 0; j < problem.num_variables(); ++j) {
    worst = std::max({worst, problem.lower[j] - u[j], u[j] - problem.upper[j]});
  }
  for (int k = 0; k < problem.num_cones(); ++k) {
    const Cone& cone = problem.cones[static_cast<std::size_t>(k)];
    worst = std::max(worst, (cone.C * u + cone.c).norm() - cone.d);
  }
  return worst;
}

// Objective values are compared relative to the size of their terms: nearly dependent rows
// make u, the multipliers and the terms large, and both solvers round.
double objective_scale(const Problem& problem, const testing::ReferenceSolution& ref) {
  return 1.0 + std::abs(ref.objective) + std::abs(ref.u.dot(problem.f));
}

// A "solved" answer where the reference finds the rows infeasible is still right when the
// rows only touch: relaxed by the accuracy bar they are feasible, the answer violates them by
// no more than that bar (its KKT certificate is checked by the caller), and no point of the
// relaxed set is better than it. Which side of the bar a touching point falls on depends on
// rounding, so it differs between compilers (clang 14 gives two on the suite's seed).
bool touches(const Problem& problem, const Result& result) {
  const auto loose = testing::reference_solve(testing::relaxed(problem, kKkt));
  if (!loose.feasible || result.primal_residual > kKkt) {
    return false;
  }
  return result.objective >= loose.objective - 1e-8 * objective_scale(problem, loose);
}

// How far below our objective a point v may lie when it violates the constraints a little:
// the Lagrangian with our multipliers is convex and least at our KKT point, so
// f(v) >= f(u) - sum_i lambda_i (b_i - a_i v)_+ - (the same for bounds and cones). The
// reference accepts points that violate rows by its feasibility tolerance; where our
// multipliers are large (nearly dependent active rows), that tolerance alone buys it this
// much objective, and its point moves by up to sqrt(2 allowance / lambda_min(H)).
double lagrangian_allowance(const Problem& problem, const Result& result,
                            const Eigen::VectorXd& v) {
  double allowance = 0.0;
  for (int i = 0; i < problem.num_rows(); ++i) {
    const double violation = problem.b[i] - (problem.A.row(i) * v).value();
    allowance += std::max(0.0, result.row_multipliers[i]) * std::max(0.0, violation);
  }
  for (int j = 0; j < problem.num_variables(); ++j) {
    const double z = result.bound_multipliers[j];
    allowance += z > 0.0 ? z * std::max(0.0, problem.lower[j] - v[j])
                         : -z * std::max(0.0, v[j] - problem.upper[j]);
  }
  for (int k = 0; k < problem.num_cones(); ++k) {
    const Cone& cone = problem.cones[static_cast<std::size_t>(k)];
    const double violation = (cone.C * v + cone.c).norm() - cone.d;
    allowance += result.cone_multipliers[static_cast<std::size_t>(k)] * std::max(0.0, violation);
  }
  return allowance;
}

// Our objective against the reference's f_v: no lower than f_v, and no higher than f_v plus
// the allowance of the reference point's own violations, both up to `tolerance`.
bool objective_agrees(const Result& result, double f_v, double allowance, double tolerance,
                      int index) {
  const double below = f_v - result.objective;
  const double above = result.objective - f_v - allowance;
  EXPECT_LE(below, tolerance) << "problem " << index << ": objective below the reference's";
  EXPECT_LE(above, tolerance) << "problem " << index << ": objective above the reference's " << f_v
                              << " by more than its allowance " << allowance;
  return below <= tolerance && above <= tolerance;
}

// Our optimum against the reference's: the objective as above, and the point within the
// distance that the reference's allowance permits.
bool agrees_with_reference(const Problem& problem, const Result& result,
                           const testing::ReferenceSolution& ref, int index) {
  const double allowance = lagrangian_allowance(problem, result, ref.u);
  const bool objective_ok = objective_agrees(result, ref.objective, allowance,
                                             1e-8 * objective_scale(problem, ref), index);
  const Eigen::MatrixXd H = problem.H;
  const double curvature = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues()[0];
  const double distance = (Eigen::VectorXd(result.u) - ref.u).norm();
  const double reach = 1e-6 * (1.0 + ref.u.norm()) + std::sqrt(2.0 * allowance / curvature);
  EXPECT_LE(distance, reach) << "problem " << index;
  return objective_ok && distance <= reach;
}

void check_one(const Problem& problem, Solver& solver, Result& result, int index, Tally& tally,
               bool check_least_violation) {
  const Status status = solver.solve(problem, result);
  const testing::ReferenceSolution ref = testing::reference_solve(problem);
  if (ref.feasible && ref.u.cwiseAbs().maxCoeff() > kFarAway) {
    // Outside the solver's scale: a cone that only reaches the rest this far away needs a
    // multiplier beyond the solver's cap (1e10 times the cone's natural scale).
    ++tally.far_away;
    return;
  }
  if (!ref.feasible) {
    Problem hard = problem;
    hard.set_num_rows(0);
    if (!testing::reference_solve(hard).feasible) {
      // The box and the cones alone are empty: no least-violation point exists.
      EXPECT_EQ(status, Status::kInfeasible) << "problem " << index;
      EXPECT_TRUE(result.u.allFinite());
      ++tally.hard_empty;
      tally.failures += status == Status::kInfeasible ? 0 : 1;
      return;
    }
  }
  const auto report = testing::check_kkt(problem, result);
  const double primal = primal_residual_by_definition(problem, result.u);
  EXPECT_NEAR(result.primal_residual, primal, 1e-12 * (1.0 + std::abs(primal)))
      << "problem " << index;
  bool ok = report.ok(kKkt) && status != Status::kIterationLimit && status != Status::kInvalidInput;
  if (ok && status == Status::kSolved && !ref.feasible) {
    if (touches(problem, result)) {
      ++tally.touching;
      return;
    }
    if (Eigen::VectorXd(result.u).cwiseAbs().maxCoeff() > kFarAway) {
      // Ours is certified by the KKT check above; the reference does not find optima this
      // far outside the data's scale (other seeds have a few, with |u| from 3e3 to 3e4).
      ++tally.far_away;
      return;
    }
  }
  ok = ok && (status == Status::kSolved) == ref.feasible;
  EXPECT_TRUE(ok) << "problem " << index << ": status " << to_string(status) << ", reference "
                  << (ref.feasible ? "feasible" : "infeasible") << ", KKT " << report.describe();
  if (status == Status::kSolved && ref.feasible) {
    ++tally.solved;
    ok = agrees_with_reference(problem, result, ref, index) && ok;
    for (int k = 0; k < problem.num_cones(); ++k) {
      if (result.cone_multipliers[static_cast<std::size_t>(k)] > 0.0) {
        ++tally.cone_active;
        const Cone& cone = problem.cones[static_cast<std::size_t>(k)];
        const double norm = (cone.C * result.u + cone.c).norm();
        // exact cone: active means on the boundary, not inside it
        EXPECT_NEAR(norm, cone.d, 1e-9 * (1.0 + cone.d)) << "problem " << index;
      }
    }
  } else if (status == Status::kInfeasible && !ref.feasible) {
    ++tally.infeasible;
    if (check_least_violation) {
      const Problem rows = without_violated_zero_rows(problem);
      const double t = result.relaxation;
      const double delta = 1e-7 * (1.0 + t);
      // t is least: a little less is infeasible, and at t the best objective is ours.
      if (t > delta) {
        EXPECT_FALSE(testing::reference_solve(testing::relaxed(rows, t - delta)).feasible)
            << "problem " << index << ": violation " << t << " is not the least";
      }
      const Problem rows_at_t = testing::relaxed(rows, t);  // our multipliers are its
      const auto at_t = testing::reference_solve(rows_at_t);
      EXPECT_TRUE(at_t.feasible) << "problem " << index;
      if (at_t.feasible) {
        const double allowance = lagrangian_allowance(rows_at_t, result, at_t.u);
        objective_agrees(result, at_t.objective, allowance, 1e-7 * (1.0 + std::abs(at_t.objective)),
                         index);
      }
    }
  }
  if (!ok) {
    ++tally.failures;
  }
}

TEST(QpSolverReference, RandomSmallProblems) {
  std::mt19937 rng(cbfstl::test::campaign_seed(20240611));
  testing::RandomProblemOptions options;
  Solver solver(testing::random_capacity(options));
  Result result(testing::random_capacity(options));
  Tally tally;
  // 100,000 in the release pass; a seeded prefix under the sanitizers (support/test_scale.hpp).
  const int kProblems = cbfstl::test::scaled_count(100000);
  for (int i = 0; i < kProblems && tally.failures < 20; ++i) {
    const Problem problem = testing::random_problem(rng, options);
    check_one(problem, solver, result, i, tally, i % 20 == 0);
  }
  // The mix must exercise every branch.
  EXPECT_GT(tally.solved, kProblems / 2);
  EXPECT_GT(tally.infeasible, kProblems / 50);
  EXPECT_GT(tally.cone_active, kProblems / 20);
  EXPECT_LT(tally.far_away, kProblems / 1000);
  EXPECT_LE(tally.touching, kProblems / 10000);
  std::printf(
      "solved %d, infeasible %d, cone active %d, box and cones empty %d, far %d, "
      "touching %d\n",
      tally.solved, tally.infeasible, tally.cone_active, tally.hard_empty, tally.far_away,
      tally.touching);
}

}  // namespace
}  // namespace cbfstl::qp
