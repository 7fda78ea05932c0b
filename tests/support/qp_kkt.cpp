#include "support/qp_kkt.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace cbfstl::qp::testing {

std::string KktReport::describe() const {
  std::ostringstream out;
  out << "primal " << primal << ", dual " << dual << ", complementarity " << complementarity
      << ", sign " << sign << ", cone alignment " << cone_alignment;
  return out.str();
}

KktReport check_kkt(const Problem& p, const Result& result) {
  KktReport report;
  const int n = p.num_variables();
  const Eigen::VectorXd u = result.u;
  const Eigen::MatrixXd H = p.H;
  const Eigen::VectorXd hu = H * u;
  Eigen::VectorXd grad = hu + Eigen::VectorXd(p.f);
  double scale = 1.0 + std::max(hu.cwiseAbs().maxCoeff(), p.f.cwiseAbs().maxCoeff());
  double multiplier_scale = 1.0;
  std::vector<std::pair<double, double>> pairs;  // (|multiplier|, relative |slack|)

  for (int i = 0; i < p.num_rows(); ++i) {
    const Eigen::VectorXd a = p.A.row(i).transpose();
    const double norm = a.norm();
    const double lambda = result.row_multipliers[i];
    multiplier_scale = std::max(multiplier_scale, std::abs(lambda) * norm);
    const double slack = a.dot(u) - p.b[i] + result.relaxation * norm;
    if (norm > 0.0) {
      report.primal = std::max(report.primal, -slack / (norm + std::abs(p.b[i])));
    }
    report.sign = std::max(report.sign, -lambda * norm);
    pairs.push_back({std::abs(lambda) * norm, std::abs(slack) / (norm + std::abs(p.b[i]))});
    grad -= lambda * a;
    scale = std::max(scale, (lambda * a).cwiseAbs().maxCoeff());
  }
  for (int j = 0; j < n; ++j) {
    const double z = result.bound_multipliers[j];
    report.primal = std::max({report.primal, (p.lower[j] - u[j]) / (1.0 + std::abs(p.lower[j])),
                              (u[j] - p.upper[j]) / (1.0 + std::abs(p.upper[j]))});
    if (z > 0.0) {
      report.sign = std::max(report.sign, std::isfinite(p.lower[j]) ? 0.0 : z);
      if (std::isfinite(p.lower[j])) {
        pairs.push_back({z, std::abs(u[j] - p.lower[j]) / (1.0 + std::abs(p.lower[j]))});
      }
    } else if (z < 0.0) {
      report.sign = std::max(report.sign, std::isfinite(p.upper[j]) ? 0.0 : -z);
      if (std::isfinite(p.upper[j])) {
        pairs.push_back({-z, std::abs(p.upper[j] - u[j]) / (1.0 + std::abs(p.upper[j]))});
      }
    }
    grad[j] -= z;
    scale = std::max(scale, std::abs(z));
    multiplier_scale = std::max(multiplier_scale, std::abs(z));
  }
  for (int k = 0; k < p.num_cones(); ++k) {
    const Cone& cone = p.cones[static_cast<std::size_t>(k)];
    const Eigen::VectorXd r = cone.C * u + cone.c;
    const double lambda = result.cone_multipliers[static_cast<std::size_t>(k)];
    report.primal = std::max(report.primal, (r.norm() - cone.d) / (1.0 + cone.d));
    report.sign = std::max(report.sign, -lambda);
    const auto& w_stored = result.cone_duals[static_cast<std::size_t>(k)];
    Eigen::VectorXd w = Eigen::VectorXd::Zero(r.size());
    if (w_stored.size() == r.size()) {
      w = w_stored;
    } else if (lambda != 0.0) {
      report.cone_alignment = 1.0;  // a multiplier without its vector
    }
    multiplier_scale = std::max(multiplier_scale, lambda);
    report.cone_alignment =
        std::max(report.cone_alignment, std::abs(w.norm() - lambda) / (1.0 + lambda));
    if (cone.d > 0.0) {
      report.cone_alignment =
          std::max(report.cone_alignment, (w - lambda * r / cone.d).norm() / (1.0 + lambda));
      pairs.push_back({std::abs(lambda), std::abs(cone.d - r.norm()) / (1.0 + cone.d)});
    }
    const Eigen::VectorXd term = cone.C.transpose() * w;
    grad += term;
    if (term.size() > 0) {
      scale = std::max(scale, term.cwiseAbs().maxCoeff());
    }
  }
  report.dual = grad.cwiseAbs().maxCoeff() / scale;
  // Complementarity through the NCP function min(multiplier, slack), each relative to its
  // scale: one of the two must vanish.
  for (const auto& [multiplier, slack] : pairs) {
    report.complementarity =
        std::max(report.complementarity, std::min(multiplier / multiplier_scale, slack));
  }
  report.sign /= multiplier_scale;
  return report;
}

}  // namespace cbfstl::qp::testing
