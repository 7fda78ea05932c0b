#include "qp/residuals.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "qp/fixed_size.hpp"

namespace cbfstl::qp::internal {

namespace {

// Row i of the row-major A times u; raw loops because n <= 8 and Eigen's dynamic-size
// dot/gemv set-up costs more than the arithmetic here.
double row_dot(const Problem& problem, int i, const Vector& u) noexcept {
  const int n = problem.num_variables();
  const double* a = problem.A.data() + static_cast<Eigen::Index>(i) * problem.A.cols();
  double s = 0.0;
  for (int v = 0; v < n; ++v) {
    s += a[v] * u[v];
  }
  return s;
}

double row_norm2(const Problem& problem, int i) noexcept {
  const int n = problem.num_variables();
  const double* a = problem.A.data() + static_cast<Eigen::Index>(i) * problem.A.cols();
  double s = 0.0;
  for (int v = 0; v < n; ++v) {
    s += a[v] * a[v];
  }
  return s;
}

double cone_norm(const Cone& cone, const Vector& u) noexcept {
  const auto rows = cone.C.rows();
  const auto cols = cone.C.cols();
  double sum = 0.0;
  for (Eigen::Index j = 0; j < rows; ++j) {
    double r = cone.c[j];
    for (Eigen::Index v = 0; v < cols; ++v) {
      r += cone.C(j, v) * u[v];
    }
    sum += r * r;
  }
  return std::sqrt(sum);
}

}  // namespace

double max_row_violation(const Problem& problem, const Vector& u) noexcept {
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < problem.num_rows(); ++i) {
    const double norm = std::sqrt(row_norm2(problem, i));
    if (norm > 0.0) {
      worst = std::max(worst, (problem.b[i] - row_dot(problem, i, u)) / norm);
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
        const double norm = std::sqrt(row_norm2(problem, i));
        scale = norm > 0.0 ? 1.0 / norm : 0.0;
      }
      const double gap = problem.b[i] - row_dot(problem, i, u);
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

namespace {

template <int N>
void compute_residuals_n(const Problem& problem, Result& result,
                         const Eigen::VectorXd* inv_norm) noexcept {
  constexpr int n = N;
  const int m = problem.num_rows();
  const Vector& u_vector = result.u;
  std::array<double, n> u{};
  for (int v = 0; v < n; ++v) {
    u[static_cast<std::size_t>(v)] = u_vector[v];
  }
  auto row_norm = [&](int i) {
    if (inv_norm != nullptr) {
      const double s = (*inv_norm)[i];
      return s > 0.0 ? 1.0 / s : 0.0;
    }
    return std::sqrt(row_norm2(problem, i));
  };

  // One pass over the rows: the primal violation of every row and, for the rows with a
  // multiplier (few), their stationarity terms. Stationarity is
  // H u + f - A^T lambda - z + sum C^T w, relative to its largest term.
  std::array<double, kMaxVariables> stationarity{};
  double scale = 0.0;
  for (int v = 0; v < n; ++v) {
    double hu = 0.0;
    for (int w = 0; w < n; ++w) {
      hu += problem.H(v, w) * u[w];
    }
    stationarity[static_cast<std::size_t>(v)] = hu + problem.f[v];
    scale = std::max({scale, std::abs(hu), std::abs(problem.f[v])});
  }
  double primal = 0.0;
  double largest = 1.0;  // largest multiplier (rows scaled by ||a_i||)
  const Eigen::Index stride = problem.A.cols();
  for (int i = 0; i < m; ++i) {
    const double* a = problem.A.data() + static_cast<Eigen::Index>(i) * stride;
    double dot = 0.0;
    for (int v = 0; v < n; ++v) {
      dot += a[v] * u[v];
    }
    const double gap = problem.b[i] - dot;
    double s = 0.0;
    if (inv_norm != nullptr) {
      s = (*inv_norm)[i];
    } else {
      const double norm = std::sqrt(row_norm2(problem, i));
      s = norm > 0.0 ? 1.0 / norm : 0.0;
    }
    primal = std::max(primal, s > 0.0 ? gap * s : gap);
    const double lambda = result.row_multipliers[i];
    if (lambda == 0.0) {
      continue;
    }
    largest = std::max(largest, std::abs(lambda) * row_norm(i));
    for (int v = 0; v < n; ++v) {
      const double term = lambda * a[v];
      stationarity[static_cast<std::size_t>(v)] -= term;
      scale = std::max(scale, std::abs(term));
    }
  }
  for (int j = 0; j < n; ++j) {
    primal = std::max({primal, problem.lower[j] - u[j], u[j] - problem.upper[j]});
    const double z = result.bound_multipliers[j];
    stationarity[static_cast<std::size_t>(j)] -= z;
    scale = std::max(scale, std::abs(z));
    largest = std::max(largest, std::abs(z));
  }
  std::array<double, kMaxCones> cone_norms{};
  for (int k = 0; k < problem.num_cones(); ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const Cone& cone = problem.cones[ks];
    cone_norms[ks] = cone_norm(cone, u_vector);
    primal = std::max(primal, cone_norms[ks] - cone.d);
    const auto& w = result.cone_duals[ks];
    if (w.size() != cone.C.rows() || result.cone_multipliers[ks] == 0.0) {
      continue;
    }
    largest = std::max(largest, result.cone_multipliers[ks]);
    for (int v = 0; v < n; ++v) {
      double term = 0.0;
      for (Eigen::Index j = 0; j < cone.C.rows(); ++j) {
        term += cone.C(j, v) * w[j];
      }
      stationarity[static_cast<std::size_t>(v)] += term;
      scale = std::max(scale, std::abs(term));
    }
  }
  result.primal_residual = primal;
  double dual = 0.0;
  for (int v = 0; v < n; ++v) {
    dual = std::max(dual, std::abs(stationarity[static_cast<std::size_t>(v)]));
  }
  result.dual_residual = dual / (1.0 + scale);

  // Complementarity as the NCP function min(|multiplier|, |slack|), both relative.
  double comp = 0.0;
  auto pair = [&](double multiplier, double slack) {
    comp = std::max(comp, std::min(std::abs(multiplier) / largest, std::abs(slack)));
  };
  for (int i = 0; i < m; ++i) {
    const double lambda = result.row_multipliers[i];
    if (lambda != 0.0) {
      const double norm = row_norm(i);
      const double slack = row_dot(problem, i, u_vector) - problem.b[i] + result.relaxation * norm;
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
      pair(result.cone_multipliers[ks], (cone.d - cone_norms[ks]) / (1.0 + cone.d));
    }
  }
  result.complementarity = comp;
}

}  // namespace

void compute_residuals(const Problem& problem, Result& result,
                       const Eigen::VectorXd* inv_norm) noexcept {
  with_size(problem.num_variables(),
            [&](auto size) { compute_residuals_n<size()>(problem, result, inv_norm); });
}

}  // namespace cbfstl::qp::internal
