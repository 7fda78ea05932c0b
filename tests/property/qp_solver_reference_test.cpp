// qp::Solver against the enumeration reference on seeded random small problems, with the
// KKT conditions of every solve checked independently from the returned multipliers.
#include <gtest/gtest.h>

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
  ok = ok && (status == Status::kSolved) == ref.feasible;
  EXPECT_TRUE(ok) << "problem " << index << ": status " << to_string(status) << ", reference "
                  << (ref.feasible ? "feasible" : "infeasible") << ", KKT " << report.describe();
  if (status == Status::kSolved && ref.feasible) {
    ++tally.solved;
    // Objective values are compared relative to the size of its terms: nearly dependent
    // rows make u, the multipliers and the terms large, and both solvers round.
    const double scale = 1.0 + std::abs(ref.objective) + std::abs(ref.u.dot(problem.f));
    EXPECT_NEAR(result.objective, ref.objective, 1e-8 * scale) << "problem " << index;
    EXPECT_LE((Eigen::VectorXd(result.u) - ref.u).norm(), 1e-6 * (1.0 + ref.u.norm()))
        << "problem " << index;
    ok = ok && std::abs(result.objective - ref.objective) <= 1e-8 * scale;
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
      const auto at_t = testing::reference_solve(testing::relaxed(rows, t));
      EXPECT_TRUE(at_t.feasible) << "problem " << index;
      if (at_t.feasible) {
        EXPECT_NEAR(result.objective, at_t.objective, 1e-7 * (1.0 + std::abs(at_t.objective)))
            << "problem " << index;
      }
    }
  }
  if (!ok) {
    ++tally.failures;
  }
}

TEST(QpSolverReference, RandomSmallProblems) {
  std::mt19937 rng(20240611);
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
  std::printf("solved %d, infeasible %d, cone active %d, box and cones empty %d, far %d\n",
              tally.solved, tally.infeasible, tally.cone_active, tally.hard_empty, tally.far_away);
}

}  // namespace
}  // namespace cbfstl::qp
