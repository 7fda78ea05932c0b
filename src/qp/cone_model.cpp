#include "qp/cone_model.hpp"

#include <cmath>
#include <limits>

namespace cbfstl::qp::internal {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Newton on a concave increasing function converges monotonically and quadratically; the
// limit only bounds a rounding cycle.
constexpr int kMaxSteps = 40;
constexpr int kMaxSweeps = 12;  // Jacobi sweeps; r <= 3 converges in a few

using Column = std::array<double, kMaxConeSize>;

// Eigenvalues of the symmetric r x r matrix A (overwritten) by cyclic Jacobi rotations, each
// also applied to w, which ends as Q^T w. For r = 2 one rotation is exact.
void diagonalise(ConeModel::Gram& A, Column& w, int r) noexcept {
  if (r == 2) {
    // The planar speed cap's model, at every cone step: the one rotation, written out
    // (the sweep's loops and convergence test cost more than the rotation itself).
    if (A[0][1] == 0.0) {
      return;
    }
    const double theta = (A[1][1] - A[0][0]) / (2.0 * A[0][1]);
    const double t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
    const double c = 1.0 / std::sqrt(t * t + 1.0);
    const double s = t * c;
    A[0][0] -= t * A[0][1];  // the rotated diagonal (Golub and Van Loan, the Jacobi method)
    A[1][1] += t * A[0][1];
    A[0][1] = 0.0;
    A[1][0] = 0.0;
    const double w0 = w[0];
    w[0] = c * w0 - s * w[1];
    w[1] = s * w0 + c * w[1];
    return;
  }
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double off = 0.0;
    double diag = 0.0;
    for (int p = 0; p < r; ++p) {
      diag += A[p][p] * A[p][p];
      for (int q = p + 1; q < r; ++q) {
        off += A[p][q] * A[p][q];
      }
    }
    if (off <= kEps * kEps * diag) {
      return;
    }
    for (int p = 0; p < r; ++p) {
      for (int q = p + 1; q < r; ++q) {
        if (A[p][q] == 0.0) {
          continue;
        }
        // The rotation (c, s) that zeroes A[p][q], through t = tan of the smaller angle.
        const double theta = (A[q][q] - A[p][p]) / (2.0 * A[p][q]);
        const double t =
            std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < r; ++k) {
          const double akp = A[k][p];
          const double akq = A[k][q];
          A[k][p] = c * akp - s * akq;
          A[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < r; ++k) {
          const double apk = A[p][k];
          const double aqk = A[q][k];
          A[p][k] = c * apk - s * aqk;
          A[q][k] = s * apk + c * aqk;
        }
        const double wp = w[p];
        const double wq = w[q];
        w[p] = c * wp - s * wq;
        w[q] = s * wp + c * wq;
      }
    }
  }
}

}  // namespace

double ConeModel::root(double mu, double d) const noexcept { return root(mu, d, mu); }

double ConeModel::root(double mu, double d, double start) const noexcept {
  Gram A = gram;
  Column w = r0;
  diagonalise(A, w, rows);
  Column lambda{};
  Column w2{};
  for (int i = 0; i < rows; ++i) {
    lambda[i] = std::max(A[i][i], 0.0);  // rounding below 0 for a semidefinite M
    w2[i] = w[i] * w[i];
  }
  if (rows == 2) {
    // One free direction along C (M of rank one to rounding, as with one column of the factor
    // free): ||r||^2 = w_big^2 / (1 + 2 delta lambda_big)^2 + w_small^2, whose root is closed
    // form. Where it lies below 0 or is not reached, the iteration below decides.
    const int big = lambda[0] >= lambda[1] ? 0 : 1;
    const int small = 1 - big;
    const double rest = d * d - w2[small];
    if (lambda[small] <= kEps * lambda[big] && rest > 0.0 && w2[big] > 0.0) {
      const double next = mu + (std::sqrt(w2[big] / rest) - 1.0) / (2.0 * lambda[big]);
      if (next >= 0.0) {
        return next;
      }
    }
  }
  double lower = 0.0;
  double upper = std::numeric_limits<double>::infinity();
  double at = start;
  bool zero_tried = false;
  for (int step = 0; step < kMaxSteps; ++step) {
    // f = ||r||^2 at mu' = at and its derivative; 1 + 2 delta lambda_i > 0 for mu' >= 0.
    const double delta = at - mu;
    double f = 0.0;
    double slope = 0.0;  // -df/d(mu') / 4
    for (int i = 0; i < rows; ++i) {
      const double inv = 1.0 / (1.0 + 2.0 * delta * lambda[i]);
      const double term = w2[i] * inv * inv;
      f += term;
      slope += lambda[i] * term * inv;
    }
    if (!(f > 0.0 && slope > 0.0)) {
      return kNaN;
    }
    const double norm = std::sqrt(f);
    const double psi = 1.0 / norm - 1.0 / d;
    if (psi == 0.0) {
      return at;
    }
    (psi < 0.0 ? lower : upper) = at;
    if (at == 0.0 && psi > 0.0) {
      return 0.0;  // within d without the cone's multiplier
    }
    // psi' = -f' / (2 f^{3/2}) = 2 slope / f^{3/2}.
    double next = at - psi * norm * f / (2.0 * slope);
    if (next < 0.0 && !zero_tried) {
      next = 0.0;  // the root may be mu' = 0: look there once
      zero_tried = true;
    } else if (!(next > lower && next < upper)) {
      if (!(upper < std::numeric_limits<double>::infinity())) {
        return kNaN;
      }
      next = 0.5 * (lower + upper);
    }
    if (std::abs(next - at) <= 4.0 * kEps * next) {
      return next;
    }
    at = next;
  }
  return at;
}

bool ConeModel::residual_at(double delta, std::array<double, kMaxConeSize>& r) const noexcept {
  static_assert(kMaxConeSize == 3, "residual_at lists the sizes 1..3");
  switch (rows) {  // with the size fixed, the loops unroll (the speed cap's 2 at every step)
    case 1:
      return residual_at_n<1>(delta, r);
    case 2:
      return residual_at_n<2>(delta, r);
    default:
      return residual_at_n<3>(delta, r);
  }
}

template <int R>
bool ConeModel::residual_at_n(double delta, std::array<double, kMaxConeSize>& r) const noexcept {
  // Positive definite for a multiplier that stays >= 0, as 2 mu M <= I.
  std::array<std::array<double, kMaxConeSize>, kMaxConeSize> l{};
  for (int j = 0; j < R; ++j) {
    double diag = 1.0 + 2.0 * delta * gram[j][j];
    for (int k = 0; k < j; ++k) {
      diag -= l[j][k] * l[j][k];
    }
    if (!(diag > 0.0)) {
      return false;
    }
    l[j][j] = std::sqrt(diag);
    for (int i = j + 1; i < R; ++i) {
      double x = 2.0 * delta * gram[i][j];
      for (int k = 0; k < j; ++k) {
        x -= l[i][k] * l[j][k];
      }
      l[i][j] = x / l[j][j];
    }
  }
  for (int i = 0; i < R; ++i) {  // L x = r0
    double x = r0[i];
    for (int k = 0; k < i; ++k) {
      x -= l[i][k] * r[k];
    }
    r[i] = x / l[i][i];
  }
  for (int i = R - 1; i >= 0; --i) {  // L^T r = x
    double x = r[i];
    for (int k = i + 1; k < R; ++k) {
      x -= l[k][i] * r[k];
    }
    r[i] = x / l[i][i];
  }
  return true;
}

}  // namespace cbfstl::qp::internal
