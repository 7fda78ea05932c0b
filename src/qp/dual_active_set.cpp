#include "qp/dual_active_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "qp/fixed_size.hpp"

namespace cbfstl::qp::internal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A new normal whose component outside the span of the active normals (in the H^{-1}
// metric) is below this fraction of its length is treated as linearly dependent: exact
// duplicates and combinations leave ~1e-16, genuine constraints far more.
constexpr double kDependence = 1e-12;
// Entries of d to zero from which add_constraint reflects a row in instead of rotating it
// (measured on the QP and controller benchmarks; docs/design/qp-solver.md, "Where the time
// goes").
constexpr int kReflectFrom = 3;

// Rotates (a, b) to (h, 0); returns false when b is already 0.
bool givens(double a, double b, double& c, double& s) noexcept {
  if (b == 0.0) {
    return false;
  }
  // Through the ratio of the smaller to the larger entry, not sqrt(a^2 + b^2): no under- or
  // overflow for tiny or huge entries, and rounding within an ulp or two of std::hypot's
  // (the plain formula's extra rounding pushed one least-violation problem of the reference
  // test past 1e-9 in dual residual), at a fraction of a libm call.
  if (std::abs(a) >= std::abs(b)) {
    const double t = b / a;
    c = std::copysign(1.0 / std::sqrt(1.0 + t * t), a);
    s = c * t;
  } else {
    const double t = a / b;
    s = std::copysign(1.0 / std::sqrt(1.0 + t * t), b);
    c = s * t;
  }
  return true;
}

}  // namespace

DualActiveSet::DualActiveSet(int max_constraints) : is_active_(max_constraints, 0) {}

bool DualActiveSet::factor(const Matrix& H, const Vector& f, double min_pivot_ratio) noexcept {
  factor_id_ = ++next_factor_id_;
  n_ = static_cast<int>(H.rows());
  f_ = Borrowed<Vector>(f);
  return with_size(n_, [&](auto size) { return factor_n<size()>(H, min_pivot_ratio); });
}

template <int N>
bool DualActiveSet::factor_n(const Matrix& H, double min_pivot_ratio) noexcept {
  constexpr int n = N;
  double max_diag = 0.0;
  for (int i = 0; i < n; ++i) {
    max_diag = std::max(max_diag, H(i, i));
  }
  for (int j = 0; j < n; ++j) {
    double diag = H(j, j);
    for (int k = 0; k < j; ++k) {
      diag -= L_(j, k) * L_(j, k);
    }
    if (!(diag > min_pivot_ratio * max_diag)) {
      return false;
    }
    const double ljj = std::sqrt(diag);
    L_(j, j) = ljj;
    for (int i = j + 1; i < n; ++i) {
      double s = H(i, j);
      for (int k = 0; k < j; ++k) {
        s -= L_(i, k) * L_(j, k);
      }
      L_(i, j) = s / ljj;
    }
  }
  // J = L^{-T}: column j of J is row j of L^{-1}; solve L X = I column by column.
  J_.setZero();
  for (int c = 0; c < n; ++c) {
    for (int i = c; i < n; ++i) {
      double s = i == c ? 1.0 : 0.0;
      for (int k = c; k < i; ++k) {
        s -= L_(i, k) * J_(c, k);
      }
      J_(c, i) = s / L_(i, i);  // X(i, c) stored transposed
    }
  }
  J0_ = J_;
  j0_ = Borrowed<Square>(J0_);
  bool diagonal = true;  // as L^{-T} is for a diagonal H: its exact zeros are then skipped
  for (int c = 1; c < n; ++c) {
    for (int i = 0; i < c; ++i) {
      diagonal = diagonal && J0_(i, c) == 0.0;
    }
  }
  j0_diagonal_ = diagonal;
  return true;
}

void DualActiveSet::load_factor(const Square& inverse_factor, int n, long id,
                                bool diagonal) noexcept {
  factor_id_ = id;
  n_ = n;
  j0_ = Borrowed<Square>(inverse_factor);
  j0_diagonal_ = diagonal;
}

void DualActiveSet::set_factor(const Square& inverse_factor, int n, const Vector& f) noexcept {
  factor_id_ = ++next_factor_id_;
  n_ = n;
  j0_ = Borrowed<Square>(inverse_factor);
  j0_diagonal_ = false;
  f_ = Borrowed<Vector>(f);
}

double DualActiveSet::reduced_product(const Vector& g, const Vector& h) const noexcept {
  double sum = 0.0;
  for (int j = q_; j < n_; ++j) {
    double a = 0.0;
    double b = 0.0;
    for (int i = 0; i < n_; ++i) {
      a += J_(i, j) * g[i];
      b += J_(i, j) * h[i];
    }
    sum += a * b;
  }
  return sum;
}

void DualActiveSet::reduced_gram(const ConeMatrix& C, ConeModel::Gram& M) const noexcept {
  with_size(n_, [&](auto size) { reduced_gram_n<size()>(C, M); });
}

template <int N>
void DualActiveSet::reduced_gram_n(const ConeMatrix& C, ConeModel::Gram& M) const noexcept {
  constexpr int n = N;
  const auto rows = static_cast<int>(C.rows());
  // W = C J2 row by row (C's rows copied out first: its stride is a run-time size); M = W W^T.
  std::array<std::array<double, n>, kMaxConeSize> w{};
  for (int a = 0; a < rows; ++a) {
    std::array<double, n> c{};
    for (int i = 0; i < n; ++i) {
      c[i] = C(a, i);
    }
    for (int j = q_; j < n; ++j) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) {
        s += J_(i, j) * c[i];
      }
      w[a][j] = s;
    }
  }
  for (int a = 0; a < rows; ++a) {
    for (int b = 0; b <= a; ++b) {
      double s = 0.0;
      for (int j = q_; j < n; ++j) {
        s += w[a][j] * w[b][j];
      }
      M[a][b] = s;
      M[b][a] = s;
    }
  }
}

bool DualActiveSet::move_along_cone(ConstraintSet& set, const ConeMatrix& C, const ConeModel& model,
                                    double delta) noexcept {
  return with_size(n_, [&](auto size) { return move_along_cone_n<size()>(set, C, model, delta); });
}

template <int N>
bool DualActiveSet::move_along_cone_n(ConstraintSet& set, const ConeMatrix& C,
                                      const ConeModel& model, double delta) noexcept {
  constexpr int n = N;
  const int rows = model.rows;
  std::array<double, kMaxConeSize> s{};
  if (!model.residual_at(delta, s)) {
    return false;
  }
  // t = J^T C^T s: its free part moves u, its active part the multipliers.
  std::array<double, n> g{};
  for (int v = 0; v < n; ++v) {
    double x = 0.0;
    for (int j = 0; j < rows; ++j) {
      x += C(j, v) * s[j];
    }
    g[v] = x;
  }
  std::array<double, n> t{};
  times_jt<N>(g.data(), t.data());
  std::array<double, n> t2{};
  for (int j = 0; j < n; ++j) {
    t2[j] = j >= q_ ? t[j] : 0.0;
  }
  std::array<double, n> step{};
  times_j<N>(t2.data(), step.data());
  for (int i = 0; i < n; ++i) {
    u_[i] -= 2.0 * delta * step[i];
  }
  bool dual_feasible = true;
  for (int j = q_ - 1; j >= 0; --j) {  // R x = t1, backward
    double x = t[j];
    for (int k = j + 1; k < q_; ++k) {
      x -= R_(j, k) * r_[k];
    }
    r_[j] = x / R_(j, j);
  }
  for (int j = 0; j < q_; ++j) {
    lambda_[j] += 2.0 * delta * r_[j];
    dual_feasible = dual_feasible && (lambda_[j] >= 0.0 || set.is_equality(active_[j]));
  }
  if (!dual_feasible) {
    return false;
  }
  double slack = 0.0;
  return set.most_violated(u_, is_active_, slack) < 0;
}

double DualActiveSet::held_breakpoint(const ConstraintSet& set, const ConeMatrix& C,
                                      const ConeModel& model) const noexcept {
  std::array<double, kMaxVariables> g{};  // C^T r
  for (int v = 0; v < n_; ++v) {
    double x = 0.0;
    for (int j = 0; j < model.rows; ++j) {
      x += C(j, v) * model.r0[j];
    }
    g[v] = x;
  }
  std::array<double, kMaxVariables> t{};  // J1^T C^T r
  for (int j = 0; j < q_; ++j) {
    double x = 0.0;
    for (int i = 0; i < n_; ++i) {
      x += J_(i, j) * g[i];
    }
    t[j] = x;
  }
  std::array<double, kMaxVariables> rate{};  // R^{-1} t: half the multipliers' rate
  double breakpoint = kInf;
  for (int j = q_ - 1; j >= 0; --j) {
    double x = t[j];
    for (int k = j + 1; k < q_; ++k) {
      x -= R_(j, k) * rate[k];
    }
    rate[j] = x / R_(j, j);
    if (rate[j] < 0.0 && !set.is_equality(active_[j])) {
      breakpoint = std::min(breakpoint, -lambda_[j] / (2.0 * rate[j]));
    }
  }
  return breakpoint;
}

GiOutcome DualActiveSet::solve(ConstraintSet& set, const int* warm, int num_warm,
                               int iteration_limit, int& iterations,
                               bool reuse_box_prefix) noexcept {
  return with_size(n_, [&](auto size) {
    return solve_n<size()>(set, warm, num_warm, iteration_limit, iterations, reuse_box_prefix);
  });
}

void DualActiveSet::clear_active() noexcept {
  for (int j = 0; j < q_; ++j) {
    is_active_[active_[j]] = 0;
  }
  q_ = 0;
}

int DualActiveSet::leading_bounds(const ConstraintSet& set, const int* warm, int num_warm,
                                  bool reuse_box_prefix) noexcept {
  int prefix = 0;
  while (reuse_box_prefix && prefix < num_warm && prefix < kMaxVariables &&
         set.is_bound(warm[prefix])) {
    ++prefix;
  }
  return prefix;
}

template <int N>
GiOutcome DualActiveSet::solve_n(ConstraintSet& set, const int* warm, int num_warm,
                                 int iteration_limit, int& iterations,
                                 bool reuse_box_prefix) noexcept {
  constexpr int n = N;
  clear_active();
  // The leading warm entries that are box bounds: the factors they leave are kept.
  const int prefix = leading_bounds(set, warm, num_warm, reuse_box_prefix);
  int warm_pos = 0;
  bool save_pending = false;
  if (prefix > 0 && prefix_matches(set, warm, prefix) && restore_prefix<N>(set)) {
    ++box_prefix_starts_;  // the warm loop below skips the bounds already active
  } else {
    start_unconstrained<N>();
    save_pending = prefix > 0;
  }
  // Called where the state is complete (no constraint half added): before each warm entry is
  // looked at, and once the warm list is used up.
  auto save_once_prefix_done = [&] {
    if (save_pending && warm_pos == prefix) {
      save_prefix(set, warm, prefix);
      save_pending = false;
    }
  };

  for (;;) {
    // Choose a violated constraint: the warm ones first, then the most violated.
    int p = -1;
    bool from_warm = false;
    double p_slack = 0.0;  // slack(p, u_) at the u_ where p was chosen
    while (warm_pos < num_warm && p < 0) {
      save_once_prefix_done();
      const int w = warm[warm_pos++];
      if (w < set.size() && is_active_[w] == 0) {
        if (set.is_equality(w)) {
          set.orient_equality(w, u_);
        }
        const double s = set.slack(w, u_);
        if (s < -set.tolerance(w)) {
          p = w;
          p_slack = s;
          from_warm = true;
        }
      }
    }
    if (p < 0) {
      save_once_prefix_done();  // the warm list is used up (it may be all prefix)
      save_pending = false;     // past the prefix: what follows depends on the rows
      p = set.most_violated(u_, is_active_, p_slack);
      if (p < 0) {
        return GiOutcome::kOptimal;
      }
      if (set.is_equality(p)) {
        set.orient_equality(p, u_);
      }
    }
    set.normal(p, np_.data());
    double lambda_p = 0.0;
    bool u_moved = false;  // by a partial step: p's slack is then computed afresh
    for (;;) {
      // d = J^T np, z = J2 d2, r = R^{-1} d1.
      times_jt<N>(np_.data(), d_.data());
      double d_norm2 = 0.0;
      for (int j = 0; j < n; ++j) {
        d_norm2 += d_[j] * d_[j];
      }
      // d2 = d[q..n) as d masked to 0 before q: the loops below then run over all n columns
      // (unrolled), and a masked term adds only a zero to its sum.
      std::array<double, n> d2{};
      double tail2 = 0.0;
      for (int j = 0; j < n; ++j) {
        d2[j] = j >= q_ ? d_[j] : 0.0;
        tail2 += d2[j] * d2[j];
      }
      const bool dependent = tail2 <= kDependence * kDependence * d_norm2;
      times_j<N>(d2.data(), z_.data());
      if (dependent) {
        z_.fill(0.0);
      }
      for (int j = q_ - 1; j >= 0; --j) {
        double s = d_[j];
        for (int k = j + 1; k < q_; ++k) {
          s -= R_(j, k) * r_[k];
        }
        r_[j] = s / R_(j, j);
      }
      // Partial step: largest dual step keeping the inequality multipliers >= 0.
      double t1 = kInf;
      int k_drop = -1;
      for (int j = 0; j < q_; ++j) {
        if (r_[j] > 0.0 && !set.is_equality(active_[j])) {
          const double t = lambda_[j] / r_[j];
          if (t < t1) {
            t1 = t;
            k_drop = j;
          }
        }
      }
      // Full step: onto the constraint.
      const double slack = u_moved ? set.slack(p, u_) : p_slack;
      const double t2 = dependent ? kInf : -slack / tail2;
      if (t1 == kInf && t2 == kInf) {
        return GiOutcome::kInfeasible;
      }
      const double t = std::min(t1, t2);
      if (t2 < kInf) {
        for (int i = 0; i < n; ++i) {
          u_[i] += t * z_[i];
        }
        u_moved = true;
      }
      for (int j = 0; j < q_; ++j) {
        lambda_[j] -= t * r_[j];
      }
      lambda_p += t;
      if (t2 <= t1) {
        lambda_[q_] = lambda_p;
        active_[q_] = p;
        add_constraint<N>(set.is_bound(p));
        is_active_[p] = 1;
        if (!from_warm && ++iterations > iteration_limit) {
          return GiOutcome::kIterationLimit;
        }
        break;
      }
      is_active_[active_[k_drop]] = 0;
      drop_constraint<N>(k_drop);
      from_warm = false;
      if (++iterations > iteration_limit) {
        return GiOutcome::kIterationLimit;
      }
    }
  }
}

template <int N>
void DualActiveSet::start_unconstrained() noexcept {
  constexpr int n = N;
  // A fresh factor (rotations of earlier solves would accumulate rounding); only the n x n
  // block in use (rows n.. of J are never read), in an unrolled copy.
  const Square& J0 = *j0_;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      J_(i, j) = J0(i, j);
    }
  }
  j_diagonal_ = j0_diagonal_;
  const Vector& f = *f_;
  // R needs no clearing: add_constraint writes all of column q (zeros below the diagonal).
  // Unconstrained minimiser u = -J J^T f.
  times_jt<N>(f.data(), d_.data());
  std::array<double, n> jd{};
  times_j<N>(d_.data(), jd.data());
  u_.resize(n);
  for (int i = 0; i < n; ++i) {
    u_[i] = -jd[i];
  }
}

// While J is still the diagonal factor of a diagonal H, the products skip its exact zeros:
// the same sums, but for the sign of a zero.
template <int N>
void DualActiveSet::times_jt(const double* x, double* out) const noexcept {
  constexpr int n = N;
  for (int j = 0; j < n; ++j) {
    double s = 0.0;
    if (j_diagonal_) {
      s = J_(j, j) * x[j];
    } else {
      for (int i = 0; i < n; ++i) {
        s += J_(i, j) * x[i];
      }
    }
    out[j] = s;
  }
}

template <int N>
void DualActiveSet::times_j(const double* x, double* out) const noexcept {
  constexpr int n = N;
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    if (j_diagonal_) {
      s = J_(i, i) * x[i];
    } else {
      for (int j = 0; j < n; ++j) {
        s += J_(i, j) * x[j];
      }
    }
    out[i] = s;
  }
}

bool DualActiveSet::prefix_matches(const ConstraintSet& set, const int* warm,
                                   int length) const noexcept {
  const BoxPrefix& c = prefix_;
  if (!c.valid || c.factor_id != factor_id_ || c.n != n_ || c.m != set.num_rows() ||
      c.length != length) {
    return false;
  }
  bool same = true;
  for (int j = 0; j < length; ++j) {
    same = same && c.warm[j] == warm[j];
  }
  return same;
}

void DualActiveSet::save_prefix(const ConstraintSet& set, const int* warm, int length) noexcept {
  BoxPrefix& c = prefix_;
  c.factor_id = factor_id_;
  c.n = n_;
  c.m = set.num_rows();
  c.length = length;
  for (int j = 0; j < length; ++j) {
    c.warm[j] = warm[j];
  }
  c.q = q_;
  c.active = active_;
  c.J = J_;
  c.R = R_;
  c.valid = true;
}

// With u = J y, the held constraints N^T u = rhs read R^T y1 = rhs (J^T N = [R; 0]) and the
// objective is 1/2 |y|^2 + g^T y with g = J^T f, so the minimiser over them has
// y1 = R^{-T} rhs, y2 = -g2, and its multipliers (H u + f = N lambda, times J^T)
// R lambda = y1 + g1. Inlined into both callers: called, its arrays went through memory and
// every box-prefix start cost ~50 instructions more (callgrind, replayed QPs 2000-2100).
template <int N>
[[gnu::always_inline]] inline bool DualActiveSet::held_minimiser(
    const ConstraintSet& set, const Square& J, const Square& R,
    const std::array<int, kMaxVariables>& active, int q, std::array<double, kMaxVariables>& y,
    std::array<double, kMaxVariables>& g) const noexcept {
  constexpr int n = N;
  const Vector& f = *f_;
  for (int j = 0; j < n; ++j) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      s += J(i, j) * f[i];
    }
    g[j] = s;
  }
  for (int j = 0; j < q; ++j) {  // R^T y1 = rhs, forward
    double s = set.rhs(active[j]);
    if (!std::isfinite(s)) {
      return false;  // an infinite bound (the box changed under a kept one) or a zero row
    }
    for (int k = 0; k < j; ++k) {
      s -= R(k, j) * y[k];
    }
    y[j] = s / R(j, j);
  }
  for (int j = q; j < n; ++j) {
    y[j] = -g[j];
  }
  return true;
}

// The kept bounds' minimiser starts the method only when its multipliers are >= 0 (dual
// feasible).
template <int N>
bool DualActiveSet::restore_prefix(const ConstraintSet& set) noexcept {
  constexpr int n = N;
  const BoxPrefix& c = prefix_;
  const int q = c.q;
  std::array<double, kMaxVariables> y;  // entries [0, n) written by held_minimiser
  std::array<double, kMaxVariables> g;
  if (!held_minimiser<N>(set, c.J, c.R, c.active, q, y, g)) {
    return false;
  }
  std::array<double, kMaxVariables> lambda{};
  bool dual_feasible = true;
  for (int j = q - 1; j >= 0; --j) {  // R lambda = y1 + g1, backward
    double s = y[j] + g[j];
    for (int k = j + 1; k < q; ++k) {
      s -= c.R(j, k) * lambda[k];
    }
    lambda[j] = s / c.R(j, j);
    dual_feasible = dual_feasible && lambda[j] >= 0.0;
  }
  if (!dual_feasible) {
    return false;
  }
  u_.resize(n);
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int j = 0; j < n; ++j) {
      s += c.J(i, j) * y[j];
    }
    u_[i] = s;
  }
  q_ = q;
  j_diagonal_ = false;
  // Only the blocks in use: J's n x n, R's first q columns (the rest is rewritten before
  // use), in unrolled copies.
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      J_(i, j) = c.J(i, j);
    }
    if (j < q) {
      for (int i = 0; i < n; ++i) {
        R_(i, j) = c.R(i, j);
      }
    }
  }
  active_ = c.active;
  lambda_ = lambda;
  for (int j = 0; j < q_; ++j) {
    is_active_[active_[j]] = 1;
  }
  return true;
}

bool DualActiveSet::hold(const ConstraintSet& set, const int* warm, int num_warm,
                         bool reuse_box_prefix) noexcept {
  return with_size(
      n_, [&](auto size) { return hold_n<size()>(set, warm, num_warm, reuse_box_prefix); });
}

template <int N>
bool DualActiveSet::hold_n(const ConstraintSet& set, const int* warm, int num_warm,
                           bool reuse_box_prefix) noexcept {
  constexpr int n = N;
  clear_active();
  if (num_warm > n) {
    return false;  // more than n normals cannot be independent
  }
  const int prefix = leading_bounds(set, warm, num_warm, reuse_box_prefix);
  // The kept factors serve when they hold every one of the leading bounds (a solve that
  // found some of them satisfied keeps fewer).
  const bool restored = prefix > 0 && prefix_matches(set, warm, prefix) && prefix_.q == prefix;
  const Square& from = restored ? prefix_.J : *j0_;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      J_(i, j) = from(i, j);
    }
  }
  j_diagonal_ = !restored && j0_diagonal_;
  if (restored) {
    for (int j = 0; j < prefix; ++j) {
      for (int i = 0; i < n; ++i) {
        R_(i, j) = prefix_.R(i, j);
      }
      active_[j] = prefix_.active[j];
      is_active_[active_[j]] = 1;
    }
    q_ = prefix;
  }
  for (int w = q_; w < num_warm; ++w) {
    const int p = warm[w];
    if (p >= set.size() || is_active_[p] != 0 || set.is_equality(p)) {
      return false;
    }
    set.normal(p, np_.data());
    times_jt<N>(np_.data(), d_.data());
    double d_norm2 = 0.0;
    double tail2 = 0.0;
    for (int j = 0; j < n; ++j) {
      d_norm2 += d_[j] * d_[j];
      tail2 += j >= q_ ? d_[j] * d_[j] : 0.0;
    }
    if (!(tail2 > kDependence * kDependence * d_norm2)) {
      return false;  // dependent, or a zero (or not finite) row's zero normal
    }
    active_[q_] = p;
    add_constraint<N>(set.is_bound(p));
    is_active_[p] = 1;
    if (q_ == prefix) {
      save_prefix(set, warm, prefix);
    }
  }
  return held_minimiser<N>(set, J_, R_, active_, q_, held_y_, held_g_);
}

void DualActiveSet::held_cone_model(const ConeMatrix& C, const Vector& c,
                                    ConeModel& model) noexcept {
  with_size(n_, [&](auto size) { held_cone_model_n<size()>(C, c, model); });
}

template <int N>
void DualActiveSet::held_cone_model_n(const ConeMatrix& C, const Vector& c,
                                      ConeModel& model) noexcept {
  constexpr int n = N;
  const auto rows = static_cast<int>(C.rows());
  model.rows = rows;
  for (int a = 0; a < rows; ++a) {
    std::array<double, n> row{};  // C's row a (its stride is a run-time size)
    for (int i = 0; i < n; ++i) {
      row[i] = C(a, i);
    }
    auto& w = held_w_[a];
    double r = c[a];
    for (int j = 0; j < n; ++j) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) {
        s += J_(i, j) * row[i];
      }
      w[j] = s;
      r += s * held_y_[j];
    }
    model.r0[a] = r;
  }
  for (int a = 0; a < rows; ++a) {
    for (int b = 0; b <= a; ++b) {
      double s = 0.0;
      for (int j = 0; j < n; ++j) {  // over the free columns j >= q, the others masked
        s += j >= q_ ? held_w_[a][j] * held_w_[b][j] : 0.0;
      }
      model.gram[a][b] = s;
      model.gram[b][a] = s;
    }
  }
}

bool DualActiveSet::move_held(ConstraintSet& set, const ConeModel& model, double mu) noexcept {
  return with_size(n_, [&](auto size) { return move_held_n<size()>(set, model, mu); });
}

template <int N>
bool DualActiveSet::move_held_n(ConstraintSet& set, const ConeModel& model, double mu) noexcept {
  constexpr int n = N;
  const int rows = model.rows;
  std::array<double, kMaxConeSize> s{};
  if (!model.residual_at(mu, s)) {
    return false;
  }
  // v = 2 mu W^T s, the cone's part of the stationarity condition in y.
  std::array<double, n> v{};
  for (int j = 0; j < n; ++j) {
    double x = 0.0;
    for (int a = 0; a < rows; ++a) {
      x += held_w_[a][j] * s[a];
    }
    v[j] = 2.0 * mu * x;
  }
  std::array<double, n> y{};
  for (int j = 0; j < n; ++j) {
    y[j] = j < q_ ? held_y_[j] : -held_g_[j] - v[j];
  }
  u_.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = 0.0;
    for (int j = 0; j < n; ++j) {
      x += J_(i, j) * y[j];
    }
    u_[i] = x;
  }
  bool dual_feasible = true;
  for (int j = q_ - 1; j >= 0; --j) {  // R lambda = y1 + g1 + v1, backward
    double x = y[j] + held_g_[j] + v[j];
    for (int k = j + 1; k < q_; ++k) {
      x -= R_(j, k) * lambda_[k];
    }
    lambda_[j] = x / R_(j, j);
    dual_feasible = dual_feasible && lambda_[j] >= 0.0;  // (no equality is held)
  }
  if (!dual_feasible) {
    return false;
  }
  double slack = 0.0;
  return set.most_violated(u_, is_active_, slack) < 0;
}

template <int N>
void DualActiveSet::add_constraint(bool bound) noexcept {
  constexpr int n = N;
  // Zero d[q+1..n). Rotations take a division and a root per entry in a chain of dependent
  // steps; one Householder reflection takes one of each for all of them, at 2 n^2 products.
  // With three or more entries to zero (the first rows of a solve) the chain costs more
  // than the products (the QP benchmark's p50 ~10 % faster); nearer a full active set the
  // rotations are cheaper. A box bound's normal is a unit vector, and rotations keep the
  // exact zeros it leaves (a controller with nothing to do commands exactly 0; a reflection
  // left ~1e-16 there), so bounds are always rotated in.
  if (!bound && n - 1 - q_ >= kReflectFrom) {
    reflect<N>();
  } else {
    rotate<N>();
  }
  j_diagonal_ = false;
  for (int i = 0; i < n; ++i) {
    R_(i, q_) = i <= q_ ? d_[i] : 0.0;
  }
  ++q_;
}

// d[q] becomes beta = -sign(alpha) ||d[q..n)||, alpha = d[q], by P = I - v v^T / (beta (beta -
// alpha)) on the columns q..n-1 of J, v = (alpha - beta, d[q+1..n)) (no cancellation in
// alpha - beta). d[q+1..n) is left as it was: only d[0..q] is read afterwards.
template <int N>
void DualActiveSet::reflect() noexcept {
  constexpr int n = N;
  // v = (0 before q, alpha - beta at q, d after q). The loops run over all n columns
  // (unrolled, n is fixed): a masked entry adds +0 to a sum, and the columns before q are
  // left exactly as they were (x - w * 0 = x). First v holds d after q only, for its norm.
  std::array<double, n> v{};
  double tail = 0.0;
  for (int j = 0; j < n; ++j) {
    v[j] = j > q_ ? d_[j] : 0.0;
    tail += v[j] * v[j];
  }
  if (tail == 0.0) {
    return;
  }
  const double alpha = d_[q_];
  const double beta = -std::copysign(std::sqrt(alpha * alpha + tail), alpha);
  v[q_] = alpha - beta;
  const double scale = 1.0 / (beta * (beta - alpha));
  std::array<double, n> w{};  // J v
  times_j<N>(v.data(), w.data());
  for (int i = 0; i < n; ++i) {
    const double wi = w[i] * scale;
    for (int j = 0; j < n; ++j) {
      J_(i, j) -= wi * v[j];
    }
  }
  d_[q_] = beta;
}

// From the bottom, rotations of neighbouring columns of J.
template <int N>
void DualActiveSet::rotate() noexcept {
  constexpr int n = N;
  for (int j = n - 1; j > q_ && j > 0; --j) {  // (j > 0 always holds; it tells the compiler)
    double c = 0.0;
    double s = 0.0;
    if (!givens(d_[j - 1], d_[j], c, s)) {
      continue;
    }
    d_[j - 1] = c * d_[j - 1] + s * d_[j];
    d_[j] = 0.0;
    for (int i = 0; i < n; ++i) {
      const double a = J_(i, j - 1);
      const double b = J_(i, j);
      J_(i, j - 1) = c * a + s * b;
      J_(i, j) = -s * a + c * b;
    }
  }
}

template <int N>
void DualActiveSet::drop_constraint(int k) noexcept {
  constexpr int n = N;
  for (int j = k; j < q_ - 1; ++j) {
    active_[j] = active_[j + 1];
    lambda_[j] = lambda_[j + 1];
    for (int i = 0; i <= j + 1; ++i) {
      R_(i, j) = R_(i, j + 1);
    }
  }
  --q_;
  for (int i = 0; i < n; ++i) {
    R_(i, q_) = 0.0;
  }
  // Restore the triangle: rotate rows j, j+1 to zero R(j+1, j).
  for (int j = k; j < q_; ++j) {
    double c = 0.0;
    double s = 0.0;
    if (!givens(R_(j, j), R_(j + 1, j), c, s)) {
      continue;
    }
    for (int l = j; l < q_; ++l) {
      const double a = R_(j, l);
      const double b = R_(j + 1, l);
      R_(j, l) = c * a + s * b;
      R_(j + 1, l) = -s * a + c * b;
    }
    R_(j + 1, j) = 0.0;
    for (int i = 0; i < n; ++i) {
      const double a = J_(i, j);
      const double b = J_(i, j + 1);
      J_(i, j) = c * a + s * b;
      J_(i, j + 1) = -s * a + c * b;
    }
  }
}

}  // namespace cbfstl::qp::internal
