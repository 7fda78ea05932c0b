#include "support/qp_reference.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace cbfstl::qp::testing {

namespace {

using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;

constexpr double kFeasible = 1e-9;
constexpr double kSign = 1e-9;

struct Linear {
  Vec normal;  // n
  double rhs = 0.0;
};

class Enumerator {
 public:
  explicit Enumerator(const Problem& p) : p_(p), n_(p.num_variables()) {
    H_ = 0.5 * (p.H + p.H.transpose());
    Hinv_ = H_.llt().solve(Mat::Identity(n_, n_));
    for (int i = 0; i < p.num_rows(); ++i) {
      const double norm = p.A.row(i).norm();
      if (norm == 0.0) {
        zero_rows_ok_ = zero_rows_ok_ && p.b[i] <= 0.0;
        continue;
      }
      inequalities_.push_back({p.A.row(i).transpose() / norm, p.b[i] / norm});
    }
    for (int j = 0; j < n_; ++j) {
      if (std::isfinite(p.lower[j])) {
        inequalities_.push_back({Vec::Unit(n_, j), p.lower[j]});
      }
      if (std::isfinite(p.upper[j])) {
        inequalities_.push_back({-Vec::Unit(n_, j), -p.upper[j]});
      }
    }
    if (p.num_cones() == 1) {
      const Cone& cone = p.cones[0];
      if (cone.d == 0.0) {
        equalities_from_cone(cone);
      } else {
        has_cone_ = true;
      }
    } else if (p.num_cones() > 1) {
      throw std::invalid_argument("reference_solve: at most one cone");
    }
  }

  ReferenceSolution run() {
    ReferenceSolution best;
    if (!zero_rows_ok_ || !equalities_ok_) {
      return best;
    }
    const int free_dims = n_ - static_cast<int>(equalities_.size());
    const int count = static_cast<int>(inequalities_.size());
    std::vector<int> subset;
    for (int size = 0; size <= std::min(free_dims, count); ++size) {
      subset.assign(static_cast<std::size_t>(size), 0);
      for (int i = 0; i < size; ++i) {
        subset[static_cast<std::size_t>(i)] = i;
      }
      for (;;) {
        try_subset(subset, best);
        // next combination
        int i = size - 1;
        while (i >= 0 && subset[static_cast<std::size_t>(i)] == count - size + i) {
          --i;
        }
        if (i < 0) {
          break;
        }
        ++subset[static_cast<std::size_t>(i)];
        for (int j = i + 1; j < size; ++j) {
          subset[static_cast<std::size_t>(j)] = subset[static_cast<std::size_t>(j - 1)] + 1;
        }
      }
      if (best.feasible) {
        break;  // the optimum is unique: the smallest active sets that certify it suffice
      }
    }
    return best;
  }

 private:
  void equalities_from_cone(const Cone& cone) {
    if (cone.C.rows() == 0) {
      return;
    }
    const Eigen::MatrixXd C = cone.C;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto& s = svd.singularValues();
    const double smax = s.size() > 0 ? s[0] : 0.0;
    Eigen::VectorXd c_left = cone.c;
    for (int j = 0; j < s.size(); ++j) {
      if (s[j] > 1e-10 * std::max(1.0, smax)) {
        const Eigen::VectorXd uj = svd.matrixU().col(j);
        const Eigen::VectorXd vj = svd.matrixV().col(j);
        // v_j^T u = -(u_j^T c) / s_j
        equalities_.push_back({Vec(vj), -uj.dot(cone.c) / s[j]});
        c_left -= uj * uj.dot(cone.c);
      }
    }
    equalities_ok_ = c_left.norm() <= kFeasible;
  }

  bool feasible(const Vec& u) const {
    for (const Linear& l : inequalities_) {
      if (l.normal.dot(u) - l.rhs < -kFeasible * (1.0 + std::abs(l.rhs))) {
        return false;
      }
    }
    for (const Linear& l : equalities_) {
      if (std::abs(l.normal.dot(u) - l.rhs) > kFeasible * (1.0 + std::abs(l.rhs))) {
        return false;
      }
    }
    if (has_cone_) {
      const Cone& cone = p_.cones[0];
      if ((cone.C * u + cone.c).norm() > cone.d + kFeasible * (1.0 + cone.d)) {
        return false;
      }
    }
    return true;
  }

  void accept(const Vec& u, ReferenceSolution& best) const {
    const double objective = 0.5 * u.dot(H_ * u) + p_.f.dot(u);
    if (!best.feasible || objective < best.objective) {
      best.feasible = true;
      best.u = u;
      best.objective = objective;
    }
  }

  void try_subset(const std::vector<int>& subset, ReferenceSolution& best) {
    const int e = static_cast<int>(equalities_.size());
    const int k = e + static_cast<int>(subset.size());
    Mat N(k, n_);
    Vec beta(k);
    for (int i = 0; i < e; ++i) {
      N.row(i) = equalities_[static_cast<std::size_t>(i)].normal.transpose();
      beta[i] = equalities_[static_cast<std::size_t>(i)].rhs;
    }
    for (int i = e; i < k; ++i) {
      const Linear& l =
          inequalities_[static_cast<std::size_t>(subset[static_cast<std::size_t>(i - e)])];
      N.row(i) = l.normal.transpose();
      beta[i] = l.rhs;
    }
    if (!independent(N)) {
      return;
    }
    // Cone inactive (or absent): Schur complement of the KKT system.
    Vec lambda = Vec::Zero(k);
    Vec u;
    if (k > 0) {
      const Mat G = N * Hinv_ * N.transpose();
      const Eigen::LDLT<Mat> ldlt(G);
      lambda = ldlt.solve(beta + N * Hinv_ * p_.f);
      u = Hinv_ * (N.transpose() * lambda - p_.f);
      // Iterative refinement where it matters: nearly parallel rows make G ill-conditioned.
      for (int step = 0; step < 2; ++step) {
        const Vec r1 = -(H_ * u + p_.f - N.transpose() * lambda);
        const Vec r2 = beta - N * u;
        if (r1.cwiseAbs().maxCoeff() + r2.cwiseAbs().maxCoeff() <=
            1e-13 * (1.0 + lambda.cwiseAbs().maxCoeff())) {
          break;
        }
        const Vec d_lambda = ldlt.solve(r2 - N * (Hinv_ * r1));
        u += Hinv_ * (r1 + N.transpose() * d_lambda);
        lambda += d_lambda;
      }
    } else {
      u = -(Hinv_ * p_.f);
    }
    if (signs_ok(lambda, e) && feasible(u)) {
      accept(u, best);
    }
    // Along this set ||C u(mu) + c|| does not grow with mu: a cone that holds at mu = 0
    // cannot be active here.
    if (has_cone_ && (p_.cones[0].C * u + p_.cones[0].c).norm() > p_.cones[0].d) {
      try_cone_active(N, beta, e, best);
    }
  }

  // Modified Gram-Schmidt on the (unit) rows: a row left with less than 1e-9 of its length
  // is a combination of the others.
  static bool independent(const Mat& N) {
    Mat Q = N;
    for (int i = 0; i < Q.rows(); ++i) {
      for (int j = 0; j < i; ++j) {
        Q.row(i) -= Q.row(i).dot(Q.row(j)) * Q.row(j);
      }
      const double norm = Q.row(i).norm();
      if (norm <= 1e-9 * N.row(i).norm()) {
        return false;
      }
      Q.row(i) /= norm;
    }
    return true;
  }

  bool signs_ok(const Vec& lambda, int e) const {
    const double scale = 1.0 + (lambda.size() > 0 ? lambda.cwiseAbs().maxCoeff() : 0.0);
    for (int i = e; i < lambda.size(); ++i) {
      if (lambda[i] < -kSign * scale) {
        return false;
      }
    }
    return true;
  }

  void try_cone_active(const Mat& N, const Vec& beta, int e, ReferenceSolution& best) const {
    const Cone& cone = p_.cones[0];
    const int k = static_cast<int>(N.rows());
    const int nz = n_ - k;
    if (nz == 0 || cone.C.rows() == 0) {
      return;
    }
    Mat Q = Mat::Identity(n_, n_);
    Mat R;
    Vec u0 = Vec::Zero(n_);
    if (k > 0) {
      Eigen::HouseholderQR<Mat> qr(N.transpose());
      Q = qr.householderQ() * Mat::Identity(n_, n_);
      R = qr.matrixQR().topLeftCorner(k, k).triangularView<Eigen::Upper>();
      const Vec y1 = R.transpose().triangularView<Eigen::Lower>().solve(beta);
      u0 = Q.leftCols(k) * y1;
    }
    const Mat Z = Q.rightCols(nz);
    const Mat Hz = Z.transpose() * H_ * Z;
    const Vec fz = Z.transpose() * (H_ * u0 + p_.f);
    const Mat Cz = cone.C * Z;
    const Vec cz = cone.C * u0 + cone.c;
    const Mat Linv = Hz.llt().matrixL().solve(Mat::Identity(nz, nz));
    const Mat M = Linv * (Cz.transpose() * Cz) * Linv.transpose();
    Eigen::SelfAdjointEigenSolver<Mat> eig(M);
    const Mat P = Linv.transpose() * eig.eigenvectors();
    const Vec alpha = P.transpose() * fz;
    const Vec gamma = P.transpose() * (Cz.transpose() * cz);
    const Vec lam = eig.eigenvalues();
    const Mat B = Cz * P;
    auto w_of = [&](double mu) {
      Vec w(nz);
      for (int i = 0; i < nz; ++i) {
        w[i] = -(alpha[i] + 2.0 * mu * gamma[i]) / (1.0 + 2.0 * mu * lam[i]);
      }
      return w;
    };
    // g(mu) = 1/||r(mu)|| - 1/d grows with mu; bracket its root, then Illinois regula falsi.
    auto g = [&](double mu) {
      const double norm = (B * w_of(mu) + cz).norm();
      return norm > 0.0 ? 1.0 / norm - 1.0 / cone.d : std::numeric_limits<double>::infinity();
    };
    double lo = 0.0;
    double g_lo = g(lo);
    if (!(g_lo < 0.0)) {
      return;
    }
    double hi = 1.0;
    double g_hi = g(hi);
    while (g_hi < 0.0) {
      lo = hi;
      g_lo = g_hi;
      hi *= 10.0;
      if (hi > 1e13) {
        return;
      }
      g_hi = g(hi);
    }
    double mu = hi;
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      mu = std::isfinite(g_hi) ? (lo * g_hi - hi * g_lo) / (g_hi - g_lo) : 0.5 * (lo + hi);
      if (!(mu > lo && mu < hi)) {
        mu = 0.5 * (lo + hi);
      }
      const double gm = g(mu);
      if (gm == 0.0) {
        break;
      }
      if (gm < 0.0) {
        lo = mu;
        g_lo = gm;
        if (side == -1) {
          g_hi *= 0.5;
        }
        side = -1;
      } else {
        hi = mu;
        g_hi = gm;
        if (side == 1) {
          g_lo *= 0.5;
        }
        side = 1;
      }
    }
    const Vec u = u0 + Z * (P * w_of(mu));
    const Vec r = cone.C * u + cone.c;
    Vec lambda = Vec::Zero(k);
    if (k > 0) {
      const Vec grad = H_ * u + p_.f + 2.0 * mu * (cone.C.transpose() * r);
      lambda = R.triangularView<Eigen::Upper>().solve(Q.leftCols(k).transpose() * grad);
    }
    if (signs_ok(lambda, e) && feasible(u)) {
      accept(u, best);
    }
  }

  const Problem& p_;
  int n_;
  Mat H_;
  Mat Hinv_;
  std::vector<Linear> inequalities_;
  std::vector<Linear> equalities_;
  bool has_cone_ = false;
  bool zero_rows_ok_ = true;
  bool equalities_ok_ = true;
};

}  // namespace

ReferenceSolution reference_solve(const Problem& problem) { return Enumerator(problem).run(); }

Problem relaxed(const Problem& problem, double t) {
  Problem out = problem;
  for (int i = 0; i < problem.num_rows(); ++i) {
    out.b[i] -= t * problem.A.row(i).norm();
  }
  return out;
}

}  // namespace cbfstl::qp::testing
