#include "qp/residuals.hpp"

#include <algorithm>
#include <cmath>

namespace cbfstl::qp::internal {

namespace {

double cone_norm(const Cone& cone, const Vector& u) noexcept {
  double sum = 0.0;
  for (int j = 0; j < cone.C.rows(); ++j) {
    const double r = cone.C.row(j).dot(u) + cone.c[j];
    sum += r * r;
  }
  return std::sqrt(sum);
}

}  // namespace

double max_row_violation(const Problem& problem, const Vector& u) noexcept {
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < problem.num_rows(); ++i) {
    const double norm = problem.A.row(i).norm();
    if (norm > 0.0) {
      worst = std::max(worst, (problem.b[i] - problem.A.row(i).dot(u)) / norm);
    }
  }
  return worst;
}

double max_violation(const Problem& problem, const Vector& u, bool rows,
                     const Eigen::VectorXd* inv_norm) noexcept {
  double worst = 0.0;
  if (rows) {
    for (int i = 0; i < problem.num_rows(); ++i) {
      double scale = 0.0;
      if (inv_norm != nullptr) {
        scale = (*inv_norm)[i];
      } else {
        const double norm = problem.A.row(i).norm();
        scale = norm > 0.0 ? 1.0 / norm : 0.0;
      }
      const double gap = problem.b[i] - problem.A.row(i).dot(u);
      worst = std::max(worst, scale > 0.0 ? gap * scale : gap);
    }
  }
  for (int j = 0; j < problem.num_variables(); ++j) {
    worst = std::max({worst, problem.lower[j] - u[j], u[j] - problem.upper[j]});
  }
  for (int k = 0; k < problem.num_cones(); ++k) {
    const Cone& cone = problem.cones[static_cast<std::size_t>(k)];
    worst = std::max(worst, cone_norm(cone, u) - cone.d);
  }
  return worst;
}

void compute_residuals(const Problem& problem, Result& result,
                       const Eigen::VectorXd* inv_norm) noexcept {
  const int n = problem.num_variables();
  const Vector& u = result.u;
  result.primal_residual = max_violation(problem, u, true, inv_norm);
  auto row_norm = [&](int i) {
    if (inv_norm != nullptr) {
      const double s = (*inv_norm)[i];
      return s > 0.0 ? 1.0 / s : 0.0;
    }
    return problem.A.row(i).norm();
  };

  // Stationarity H u + f - A^T lambda - z + sum C^T w, relative to its largest term.
  const Vector hu = problem.H * u;
  Vector stationarity = hu + problem.f;
  double scale = std::max(hu.lpNorm<Eigen::Infinity>(), problem.f.lpNorm<Eigen::Infinity>());
  double largest = 1.0;  // largest multiplier (rows scaled by ||a_i||)
  for (int i = 0; i < problem.num_rows(); ++i) {
    const double lambda = result.row_multipliers[i];
    if (lambda == 0.0) {
      continue;
    }
    largest = std::max(largest, std::abs(lambda) * row_norm(i));
    for (int v = 0; v < n; ++v) {
      const double term = lambda * problem.A(i, v);
      stationarity[v] -= term;
      scale = std::max(scale, std::abs(term));
    }
  }
  for (int j = 0; j < n; ++j) {
    const double z = result.bound_multipliers[j];
    stationarity[j] -= z;
    scale = std::max(scale, std::abs(z));
    largest = std::max(largest, std::abs(z));
  }
  for (int k = 0; k < problem.num_cones(); ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const Cone& cone = problem.cones[ks];
    const auto& w = result.cone_duals[ks];
    if (w.size() != cone.C.rows() || result.cone_multipliers[ks] == 0.0) {
      continue;
    }
    largest = std::max(largest, result.cone_multipliers[ks]);
    for (int v = 0; v < n; ++v) {
      const double term = cone.C.col(v).dot(w);
      stationarity[v] += term;
      scale = std::max(scale, std::abs(term));
    }
  }
  result.dual_residual = stationarity.lpNorm<Eigen::Infinity>() / (1.0 + scale);

  // Complementarity as the NCP function min(|multiplier|, |slack|), both relative.
  double comp = 0.0;
  auto pair = [&](double multiplier, double slack) {
    comp = std::max(comp, std::min(std::abs(multiplier) / largest, std::abs(slack)));
  };
  for (int i = 0; i < problem.num_rows(); ++i) {
    const double lambda = result.row_multipliers[i];
    if (lambda != 0.0) {
      const double norm = row_norm(i);
      const double slack = problem.A.row(i).dot(u) - problem.b[i] + result.relaxation * norm;
      pair(lambda * norm, slack / (norm + std::abs(problem.b[i])));
    }
  }
  for (int j = 0; j < n; ++j) {
    const double z = result.bound_multipliers[j];
    if (z > 0.0) {
      pair(z, (u[j] - problem.lower[j]) / (1.0 + std::abs(problem.lower[j])));
    } else if (z < 0.0) {
      pair(z, (problem.upper[j] - u[j]) / (1.0 + std::abs(problem.upper[j])));
    }
  }
  for (int k = 0; k < problem.num_cones(); ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const Cone& cone = problem.cones[ks];
    if (result.cone_multipliers[ks] != 0.0 && cone.d > 0.0) {
      pair(result.cone_multipliers[ks], (cone.d - cone_norm(cone, u)) / (1.0 + cone.d));
    }
  }
  result.complementarity = comp;
}

}  // namespace cbfstl::qp::internal
