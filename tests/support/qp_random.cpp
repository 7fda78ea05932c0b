#include "support/qp_random.hpp"

#include <cmath>

namespace cbfstl::qp::testing {

Capacity random_capacity(const RandomProblemOptions& options) {
  Capacity capacity;
  capacity.num_variables = options.max_variables;
  capacity.max_rows = options.max_rows;
  capacity.max_cones = options.max_cones;
  return capacity;
}

Problem random_problem(std::mt19937& rng, const RandomProblemOptions& options) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto chance = [&](double p) { return unit(rng) < p; };
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };

  const int n = pick(1, options.max_variables);
  Capacity capacity = random_capacity(options);
  capacity.num_variables = n;
  Problem problem(capacity);

  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      M(i, j) = normal(rng);
    }
  }
  if (chance(0.2)) {
    problem.H.setZero();
    for (int i = 0; i < n; ++i) {
      problem.H(i, i) = 0.1 + 4.0 * unit(rng);
    }
  } else {
    problem.H = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  }
  for (int i = 0; i < n; ++i) {
    problem.f[i] = 3.0 * normal(rng);
  }
  Eigen::VectorXd feasible(n);
  for (int i = 0; i < n; ++i) {
    feasible[i] = normal(rng);
  }

  const int rows = pick(0, options.max_rows);
  for (int r = 0; r < rows; ++r) {
    Eigen::RowVectorXd a(n);
    double b = 0.0;
    const int kind = r == 0 ? 0 : pick(0, 9);
    const int other = r == 0 ? 0 : pick(0, r - 1);
    const Eigen::RowVectorXd prev = problem.A.row(other);
    if (kind == 1) {  // exact duplicate
      a = prev;
      b = problem.b[other];
    } else if (kind == 2) {  // parallel, possibly another offset
      const double s = 0.1 + 3.0 * unit(rng);
      a = s * prev;
      b = chance(0.5) ? s * problem.b[other] : a.dot(feasible) - unit(rng);
    } else if (kind == 3) {  // opposite direction: a slab
      a = -(0.1 + 3.0 * unit(rng)) * prev;
      b = a.dot(feasible) - unit(rng);
    } else if (kind == 4) {  // zero row, usually harmless
      a.setZero();
      b = chance(0.9) ? -unit(rng) : (chance(0.5) ? 0.0 : 0.5 * unit(rng));
    } else if (kind == 5 && r >= 2) {  // dependent on two earlier rows, through the point
      const int third = pick(0, r - 1);
      a = normal(rng) * prev + normal(rng) * Eigen::RowVectorXd(problem.A.row(third));
      b = a.dot(feasible);
    } else {
      for (int j = 0; j < n; ++j) {
        a[j] = normal(rng);
      }
      b = chance(options.conflict_probability) ? 2.0 * normal(rng)
                                               : a.dot(feasible) - 0.5 * unit(rng);
      if (chance(0.2)) {
        b = a.dot(feasible);  // through the feasible point: degenerate vertices
      }
    }
    problem.add_row(a, b);
  }

  if (chance(options.box_probability)) {
    for (int j = 0; j < n; ++j) {
      if (chance(0.05)) {
        problem.lower[j] = problem.upper[j] = feasible[j];
        continue;
      }
      if (chance(0.8)) {
        problem.lower[j] = feasible[j] - 1.5 * unit(rng);
      }
      if (chance(0.8)) {
        problem.upper[j] = feasible[j] + 1.5 * unit(rng);
      }
    }
  }

  int cones = 0;
  for (int k = 0; k < options.max_cones; ++k) {
    if (!chance(options.cone_probability)) {
      continue;
    }
    Cone& cone = problem.cones[static_cast<std::size_t>(cones++)];
    const int size = pick(1, kMaxConeSize);
    cone.C.resize(size, n);
    cone.c.resize(size);
    for (int i = 0; i < size; ++i) {
      for (int j = 0; j < n; ++j) {
        cone.C(i, j) = normal(rng);
      }
      cone.c[i] = normal(rng);
    }
    if (chance(0.15)) {  // rank one
      for (int i = 1; i < size; ++i) {
        cone.C.row(i) = normal(rng) * cone.C.row(0);
      }
    }
    const double at_feasible = (cone.C * feasible + cone.c).norm();
    const int kind = pick(0, 9);
    if (kind == 0) {  // the equality C u + c = 0 through the feasible point
      cone.c = -(cone.C * feasible);
      cone.d = 0.0;
    } else if (kind == 1) {  // boundary through the origin
      cone.d = cone.c.norm();
    } else if (kind == 2) {  // feasible point on the boundary
      cone.d = at_feasible;
    } else if (kind == 3) {  // maybe unreachable
      cone.d = 0.5 * unit(rng) * at_feasible;
    } else {
      cone.d = at_feasible + unit(rng);
    }
  }
  problem.set_num_cones(cones);
  return problem;
}

}  // namespace cbfstl::qp::testing
