/// \file
/// The method (see docs/design/qp-solver.md):
///
/// 1. Linear rows, box bounds and cones with d = 0 (which are the equalities C u + c = 0)
///    are handled by the Goldfarb-Idnani dual active-set method (DualActiveSet): exact in
///    finitely many steps for strictly convex H, robust to duplicate, parallel and
///    dependent rows (a dependent normal triggers a pure dual step, never a singular
///    factorisation) and it detects infeasibility exactly.
/// 2. Each cone with d > 0 is handled exactly through its squared form
///    ||C u + c||^2 <= d^2 with multiplier mu >= 0: for fixed mu the problem is the linear
///    QP with H + 2 mu C^T C and f + 2 mu C^T c, whose solution u(mu) is unique and
///    continuous, and phi(mu) = ||C u(mu) + c|| - d is non-increasing (it is the derivative
///    of the concave dual function). The cone's mu solves phi(mu) = 0 (or mu = 0 with
///    phi(0) <= 0). Each step on mu goes to the root of the cone's model with the active set
///    held (qp/cone_model.hpp: r(mu + delta) = (I + 2 delta M)^{-1} r(mu), exact while the
///    active set stays), safeguarded by a bisection bracket, to |phi| <= 1e-14 max(1, d).
///    Each evaluation re-runs step 1 warm-started from the previous active set, with the
///    factor of H + 2 mu C^T C made from that of H by a rank-r update while one cone binds
///    (qp/cone_factor.hpp). Two cones nest: the outer mu's Newton slope is the Schur
///    complement that keeps the inner cone on its boundary.
///    A cone whose mu would exceed 1e10 times its natural scale while still violated is
///    unreachable (infeasible).
/// 3. Infeasible rows: bisection on the relaxation t of the scaled rows
///    a_i u / ||a_i|| >= b_i / ||a_i|| - t, with steps 1-2 as the feasibility oracle, from
///    [0, violation at the solution of the box and cones alone] down to 1e-13 (1 + t);
///    the answer is the solution of the QP relaxed by the smallest feasible t found, which
///    is the least-violation point with ties broken by the objective.

#include "cbfstl/qp/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"
#include "qp/borrowed.hpp"
#include "qp/constraint_set.hpp"
#include "qp/dual_active_set.hpp"
#include "qp/fixed_size.hpp"
#include "qp/residuals.hpp"
#include "qp/workspace_parts.hpp"

namespace cbfstl::qp {

void SolverSettings::validate() const {
  const cbfstl::internal::SettingCheck check("qp.settings");
  check.require(max_iterations >= 1, "max_iterations", max_iterations, "must be >= 1");
  check.require(feasibility_tolerance > 0.0 && feasibility_tolerance <= 1e-3,
                "feasibility_tolerance", feasibility_tolerance, "must be in (0, 1e-3]");
}

namespace {

using internal::GiOutcome;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kConeTolerance = 1e-14;        // |phi| / max(1, d) at which mu is accepted
constexpr double kConeStagnation = 1e-11;       // |phi| / max(1, d) accepted once Newton stalls
constexpr double kExpansion = 100.0;            // growth of mu while no upper bracket is known
constexpr double kGeometric = 16.0;             // bracket ratio above which bisection is geometric
constexpr double kSlowProgress = 0.5;           // gap ratio per Newton step counted as slow
constexpr double kAcceleration = 4.0;           // Newton step multiple once progress is slow
constexpr double kMuCap = 1e10;                 // mu beyond kMuCap * natural scale: unreachable
constexpr double kSymmetry = 1e-12;             // |H - H^T| relative to max |H|
constexpr double kPivotRatio = 1e-14;           // Cholesky pivot relative to max H_ii
constexpr double kRelaxationTolerance = 1e-13;  // bisection width on t, relative
constexpr double kRelaxationMargin = 1e-10;     // added to the least t found, relative
constexpr int kMaxBisections = 200;
// The held-active-set step (DualActiveSet::move_along_cone) only where mu moves by at most
// this fraction of itself. Shrinking further, 1 + 2 delta M's eigenvalues approach 0 and
// cancel (from a capped mu down to its root, 20 least-violation problems of the reference
// test ended with dual residuals up to 1e-6); growing further (from 0 at an onset), the
// step from the old factor lost enough to push a solved problem's dual residual to 2e-9
// (reference test, seed 6).
constexpr double kHeldReach = 0.5;
// Where only the multipliers move with mu, the step goes this multiple of the way to the
// first multiplier's zero, so that its row has left the active set there.
constexpr double kPastBreakpoint = 1.01;
// The held cone solve (Workspace::solve_held_cone) moves mu from 0 to its root in one step
// from the factor of H: the residual's part along C changes from ||r(0)|| to d, and the step
// carries rounding of ~eps ||r(0)||. Only while ||r(0)|| <= this multiple of d (two digits at
// most), as the speed cap is, when the command the cap cuts is within 100 times the cap.
constexpr double kHeldSpan = 1e2;

bool finite(double x) noexcept { return std::isfinite(x); }

template <typename Derived>
bool all_finite(const Eigen::PlainObjectBase<Derived>& m) noexcept {
  // x * 0 is 0 for finite x and NaN for NaN and infinities: one branch for the whole block.
  // A plain (dynamic-size) Eigen object stores its size() entries contiguously.
  const double* data = m.data();
  double zero = 0.0;
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    zero += data[k] * 0.0;
  }
  return zero == 0.0;
}

// Bit-for-bit equality of two matrices of the same shape. Used against a matrix that passed
// validation, so a NaN never matches; a 0 against a -0 differs, which only costs a refactor.
bool same_bits(const Matrix& a, const Matrix& b) noexcept {
  // A dynamic-size Eigen matrix stores its rows x cols entries contiguously.
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

struct Solver::Workspace {
  Workspace(const Capacity& cap, const SolverSettings& s)
      : capacity(cap),
        settings(s),
        set(cap),
        gi(cap.max_rows + 2 * cap.num_variables + internal::kMaxEqualities) {}

  // Validates the problem against the capacity and `result`, and (when H is new) checks,
  // symmetrises and factors H into `hessian` and gi.
  [[nodiscard]] bool check_and_factor(const Problem& p, const Result& result) noexcept;
  void use_h_factor() noexcept;  // gi gets the saved factor of H and the problem's f
  [[nodiscard]] bool prepare_cones() noexcept;
  GiOutcome evaluate() noexcept;
  void bounds_first() noexcept;
  bool factor_mu() noexcept;       // factors H + sum 2 mu C^T C into gi
  bool update_mu(int k) noexcept;  // the same when only cone k binds, by ConeFactor
  void prepare_ctc(int k) noexcept;
  void prepare_offset(int k) noexcept;
  void set_f_mu() noexcept;  // f + sum 2 mu C^T c
  GiOutcome solve_level(int level) noexcept;
  [[nodiscard]] bool inner_binding(int level) const noexcept;  // a cone below level binds
  double held_root(int level) noexcept;                        // ConeModel's next mu
  double nested_newton(int level) noexcept;                    // Newton's, inner cones binding
  // The steady solve with one cone binding, tried where the one cone bound at the last answer
  // (inline: every solve of a control loop asks).
  [[nodiscard]] bool solve_held_cone() noexcept;
  [[nodiscard]] bool one_cone_bound() const noexcept { return num_soc == 1 && mu[soc[0]] > 0.0; }
  GiOutcome solve_qp(double shift, bool rows) noexcept;
  double cone_gap(int k) noexcept;     // ||C_k u + c_k|| - d_k; C_k u + c_k into scratch
  void cone_gradient(int k) noexcept;  // its C_k^T (C_k u + c_k), after cone_gap(k)
  void fill(Result& result, Status status, double relaxation) noexcept;
  void fill_point(Result& result, Status status, const Vector& u) noexcept;
  // The point and zero multipliers; no objective, no residuals.
  void set_point(Result& result, Status status, const Vector& u) noexcept;

  Capacity capacity;
  SolverSettings settings;
  internal::ConstraintSet set;
  internal::DualActiveSet gi;
  internal::Borrowed<Problem> problem;  // the problem of this solve
  int n = 0;
  internal::HessianCache hessian;
  // The cones with d > 0 of this solve (their indices), their multipliers and state.
  std::array<int, kMaxCones> soc{};
  int num_soc = 0;
  std::array<double, kMaxCones> mu{};
  std::array<internal::ConeState, kMaxCones> cone_state;
  internal::WarmStart warm;
  internal::Scratch scratch;
  int iterations = 0;
  int iteration_limit = 0;
  bool capped = false;        // some cone's mu hit the cap during the last solve_qp
  bool gi_holds_h = false;    // gi's factorisation is that of H itself (all mu = 0)
  long held_cone_solves = 0;  // solves answered by solve_held_cone
};

bool Solver::Workspace::check_and_factor(const Problem& p, const Result& result) noexcept {
  n = p.num_variables();
  const int m = p.num_rows();
  if (n > capacity.num_variables || m > capacity.max_rows || p.num_cones() > capacity.max_cones ||
      result.row_multipliers.size() < m) {
    return false;
  }
  if (p.H.rows() != n || p.H.cols() != n || p.f.size() != n || p.A.cols() != n || p.A.rows() < m ||
      p.b.size() < m || p.lower.size() != n || p.upper.size() != n) {
    return false;
  }
  if (!all_finite(p.f)) {
    return false;  // A and b: in ConstraintSet::prepare
  }
  for (int j = 0; j < n; ++j) {
    const double lo = p.lower[j];
    const double up = p.upper[j];
    if (!(lo <= up) || lo == kInf || up == -kInf) {  // !(lo <= up): also a NaN
      return false;
    }
  }
  for (int k = 0; k < p.num_cones(); ++k) {
    const Cone& cone = p.cones[k];
    if (cone.C.cols() != n || cone.C.rows() != cone.c.size() || !all_finite(cone.C) ||
        !all_finite(cone.c) || !finite(cone.d) || cone.d < 0.0) {
      return false;
    }
  }
  // A control loop solves with the same H step after step: when it equals (bit for bit, so
  // a NaN never matches) the last valid one, its checks and its factorisation still hold.
  if (!(hessian.valid && same_bits(hessian.given, p.H))) {
    hessian.valid = false;
    if (!all_finite(p.H)) {
      return false;
    }
    const double given_max = p.H.cwiseAbs().maxCoeff();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < i; ++j) {
        if (std::abs(p.H(i, j) - p.H(j, i)) > kSymmetry * given_max) {
          return false;
        }
      }
    }
    hessian.H = 0.5 * (p.H + p.H.transpose());
    hessian.max_abs = hessian.H.cwiseAbs().maxCoeff();
    gi_holds_h = false;
    if (!gi.factor(hessian.H, p.f, kPivotRatio)) {
      return false;
    }
    hessian.factor = gi.factor_matrix();
    hessian.factor_id = gi.factor_id();
    hessian.factor_diagonal = gi.factor_diagonal();
    hessian.given = p.H;
    hessian.diagonal = true;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        hessian.diagonal = hessian.diagonal && (i == j || p.H(i, j) == 0.0);
      }
    }
    hessian.valid = true;
    gi_holds_h = true;
  }
  return true;  // evaluate() puts H's factor and f into gi
}

void Solver::Workspace::use_h_factor() noexcept {
  if (!gi_holds_h) {
    gi.load_factor(hessian.factor, n, hessian.factor_id, hessian.factor_diagonal);
    gi_holds_h = true;
  }
  gi.set_linear(problem->f);
}

bool Solver::Workspace::prepare_cones() noexcept {
  num_soc = 0;
  bool consistent = true;
  for (int k = 0; k < problem->num_cones(); ++k) {
    const Cone& cone = problem->cones[k];
    if (cone.d == 0.0) {
      continue;  // equalities, in the constraint set
    }
    const double c_norm2 = cone.C.squaredNorm();
    if (c_norm2 == 0.0) {
      // ||c|| <= d does not depend on u.
      consistent = consistent && cone.c.norm() <= cone.d * (1.0 + settings.feasibility_tolerance);
      continue;
    }
    cone_state[k].mu_scale = (1.0 + hessian.max_abs) / (2.0 * c_norm2);
    soc[num_soc++] = k;
    cone_state[k].ctc_ready = false;
    cone_state[k].offset_ready = false;
    cone_state[k].factor_ready = false;
  }
  return consistent;
}

double Solver::Workspace::cone_gap(int k) noexcept {
  const Cone& cone = problem->cones[k];
  const int rows = static_cast<int>(cone.C.rows());
  scratch.residual.resize(rows);
  // Raw column-major C (stride: its rows) with n and, for the two-row cone of a planar speed
  // cap, the rows fixed: called at every evaluation.
  const double* C = cone.C.data();
  const double* c = cone.c.data();
  const double* u = gi.u().data();
  double* r = scratch.residual.data();
  const double sum = internal::with_size(n, [&](auto size) {
    constexpr int nn = size();
    if (rows == 2) {
      double r0 = c[0];
      double r1 = c[1];
      for (int v = 0; v < nn; ++v) {
        r0 += C[2 * v] * u[v];
        r1 += C[2 * v + 1] * u[v];
      }
      r[0] = r0;
      r[1] = r1;
      return r0 * r0 + r1 * r1;
    }
    double squares = 0.0;
    for (int j = 0; j < rows; ++j) {
      double rj = c[j];
      for (int v = 0; v < nn; ++v) {
        rj += C[j + v * rows] * u[v];
      }
      r[j] = rj;
      squares += rj * rj;
    }
    return squares;
  });
  cone_state[k].norm = std::sqrt(sum);
  return cone_state[k].norm - cone.d;
}

void Solver::Workspace::cone_gradient(int k) noexcept {
  const Cone& cone = problem->cones[k];
  const int rows = static_cast<int>(cone.C.rows());
  Vector& g = cone_state[k].gradient;
  g.resize(n);
  for (int v = 0; v < n; ++v) {
    double s = 0.0;
    for (int j = 0; j < rows; ++j) {
      s += cone.C(j, v) * scratch.residual[j];
    }
    g[v] = s;
  }
}

GiOutcome Solver::Workspace::evaluate() noexcept {
  int binding = 0;
  int last = -1;
  for (int l = 0; l < num_soc; ++l) {
    const int k = soc[l];
    if (mu[k] > 0.0) {
      ++binding;
      last = k;
    }
  }
  if (binding == 0) {
    use_h_factor();
  } else {
    gi_holds_h = false;
    if (!(binding == 1 && update_mu(last)) && !factor_mu()) {
      return GiOutcome::kInfeasible;
    }
  }
  const GiOutcome outcome = gi.solve(set, warm.active.data(), warm.num_active, iteration_limit,
                                     iterations, settings.reuse_box_prefix);
  if (outcome == GiOutcome::kOptimal) {
    warm.num_active = gi.num_active();
    for (int j = 0; j < warm.num_active; ++j) {
      warm.active[j] = gi.active(j);
    }
  }
  return outcome;
}

// The next solve's warm start lists the box bounds first: their share of it is kept
// (DualActiveSet's BoxPrefix). Only between solves: within one, the evaluations keep the
// order the method found, which in the cone's Newton steps and the relaxation bisection
// needs the fewest partial steps.
void Solver::Workspace::bounds_first() noexcept {
  std::array<int, kMaxVariables> order{};
  int count = 0;
  for (const bool bounds : {true, false}) {
    for (int j = 0; j < warm.num_active; ++j) {
      const int p = warm.active[j];
      if (set.is_bound(p) == bounds) {
        order[count++] = p;
      }
    }
  }
  warm.active = order;
}

// C^T C and C^T c do not change with mu: once per solve, when the cone first binds.
void Solver::Workspace::prepare_ctc(int k) noexcept {
  if (cone_state[k].ctc_ready) {
    return;
  }
  const Cone& cone = problem->cones[k];
  const auto rows = cone.C.rows();
  cone_state[k].ctc.resize(n, n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      double sum = 0.0;
      for (Eigen::Index j = 0; j < rows; ++j) {
        sum += cone.C(j, a) * cone.C(j, b);
      }
      cone_state[k].ctc(a, b) = sum;
    }
  }
  cone_state[k].ctc_ready = true;
}

void Solver::Workspace::prepare_offset(int k) noexcept {
  if (cone_state[k].offset_ready) {
    return;
  }
  const Cone& cone = problem->cones[k];
  const auto rows = cone.C.rows();
  cone_state[k].ctc_offset.resize(n);
  bool zero = true;
  for (int a = 0; a < n; ++a) {
    double sum = 0.0;
    for (Eigen::Index j = 0; j < rows; ++j) {
      sum += cone.C(j, a) * cone.c[j];
    }
    cone_state[k].ctc_offset[a] = sum;
    zero = zero && sum == 0.0;
  }
  cone_state[k].offset_zero = zero;
  cone_state[k].offset_ready = true;
}

void Solver::Workspace::set_f_mu() noexcept {
  scratch.f_mu = problem->f;
  for (int l = 0; l < num_soc; ++l) {
    const int k = soc[l];
    if (mu[k] > 0.0) {
      prepare_offset(k);
      if (cone_state[k].offset_zero) {
        continue;
      }
      const double w = 2.0 * mu[k];
      for (int a = 0; a < n; ++a) {
        scratch.f_mu[a] += w * cone_state[k].ctc_offset[a];
      }
    }
  }
}

bool Solver::Workspace::update_mu(int k) noexcept {
  if (!cone_state[k].factor_ready) {
    cone_state[k].factor.prepare(hessian.factor, hessian.factor_diagonal, problem->cones[k].C, n);
    cone_state[k].factor_ready = true;
  }
  if (!cone_state[k].factor.factor(mu[k], scratch.j_mu)) {
    return false;
  }
  set_f_mu();
  gi.set_factor(scratch.j_mu, n, scratch.f_mu);
  return true;
}

bool Solver::Workspace::factor_mu() noexcept {
  scratch.H_mu = hessian.H;
  for (int l = 0; l < num_soc; ++l) {
    const auto k = soc[l];
    if (mu[k] <= 0.0) {
      continue;
    }
    prepare_ctc(k);
    const double w = 2.0 * mu[k];
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        scratch.H_mu(a, b) += w * cone_state[k].ctc(a, b);
      }
    }
  }
  set_f_mu();
  return gi.factor(scratch.H_mu, scratch.f_mu, 0.0);
}

bool Solver::Workspace::inner_binding(int level) const noexcept {
  for (int l = level + 1; l < num_soc; ++l) {
    if (mu[soc[l]] > 0.0) {
      return true;
    }
  }
  return false;
}

// The root of the cone's scratch.model with the active set held (qp/cone_model.hpp); cone_gap(k)
// has left the scratch.residual at this mu.
double Solver::Workspace::held_root(int level) noexcept {
  const int k = soc[level];
  const Cone& cone = problem->cones[k];
  scratch.model.rows = static_cast<int>(cone.C.rows());
  for (int j = 0; j < scratch.model.rows; ++j) {
    scratch.model.r0[j] = scratch.residual[j];
  }
  gi.reduced_gram(cone.C, scratch.model.gram);
  return scratch.model.root(mu[k], cone.d);
}

// The steady solve of a control loop with a binding cone (the speed cap): the last answer's
// active set is optimal again, at another mu. With that set held on the factor of H itself
// (no cone factor, the kept box bounds reused), the cone's residual is exactly its model's
// from mu = 0 on, so the root and the point and multipliers there follow in closed form
// (DualActiveSet::hold, held_cone_model, move_held; ConeModel::root from the last mu). The
// answer is the method's: the KKT conditions at it are checked (the multipliers' signs, one
// scan of the constraints, the cone's gap at u); where any check fails, the method runs as
// usual.
bool Solver::Workspace::solve_held_cone() noexcept {
  const int k = soc[0];
  const Cone& cone = problem->cones[k];
  use_h_factor();
  if (!gi.hold(set, warm.active.data(), warm.num_active, settings.reuse_box_prefix)) {
    return false;
  }
  gi.held_cone_model(cone.C, cone.c, scratch.model);
  double norm2 = 0.0;
  for (int j = 0; j < scratch.model.rows; ++j) {
    norm2 += scratch.model.r0[j] * scratch.model.r0[j];
  }
  const double d = cone.d;
  if (!(norm2 > d * d && norm2 <= kHeldSpan * kHeldSpan * d * d)) {
    return false;  // not binding with this active set, or too far out for one step
  }
  const double root = scratch.model.root(0.0, d, mu[k]);
  if (!(root > 0.0 && root <= kMuCap * cone_state[k].mu_scale) ||
      !gi.move_held(set, scratch.model, root)) {
    return false;
  }
  const double gap = cone_gap(k);
  if (!(std::abs(gap) <= kConeTolerance * std::max(1.0, d))) {
    return false;
  }
  mu[k] = root;
  iterations = 1;  // one step on mu
  ++held_cone_solves;
  return true;
}

// With an inner cone binding too, one Newton step on psi = 1/||r|| - 1/d: psi' = 2 g^T G g /
// ||r||^3, G the reduced inverse Hessian, less the part each inner binding cone takes back to
// stay on its boundary.
double Solver::Workspace::nested_newton(int level) noexcept {
  const int k = soc[level];
  cone_gradient(k);
  double slope = gi.reduced_product(cone_state[k].gradient, cone_state[k].gradient);
  for (int l = level + 1; l < num_soc; ++l) {
    const auto k2 = soc[l];
    if (mu[k2] > 0.0) {
      cone_gap(k2);  // its scratch.residual at this u, for its gradient
      cone_gradient(k2);
      const double m12 = gi.reduced_product(cone_state[k].gradient, cone_state[k2].gradient);
      const double m22 = gi.reduced_product(cone_state[k2].gradient, cone_state[k2].gradient);
      if (m22 > 0.0) {
        slope -= m12 * m12 / m22;
      }
    }
  }
  const double r = cone_state[k].norm;
  const double d = problem->cones[k].d;
  if (r > 0.0 && slope > 0.0) {
    return mu[k] + (1.0 / d - 1.0 / r) * r * r * r / (2.0 * slope);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

GiOutcome Solver::Workspace::solve_level(int level) noexcept {
  if (level == num_soc) {
    return evaluate();
  }
  const int k = soc[level];
  const double d = problem->cones[k].d;
  const double tolerance = kConeTolerance * std::max(1.0, d);
  const double cap = kMuCap * cone_state[k].mu_scale;
  double lo = 0.0;
  double hi = kInf;
  double last_gap = 0.0;  // the previous gap while it was positive (mu still too small)
  bool zero_done = false;
  double& mu_k = mu[k];
  mu_k = std::clamp(mu_k, 0.0, cap);
  for (;;) {
    const GiOutcome outcome = solve_level(level + 1);
    if (outcome != GiOutcome::kOptimal) {
      return outcome;
    }
    const double gap = cone_gap(k);
    zero_done = zero_done || mu_k == 0.0;
    if (gap <= tolerance && (mu_k == 0.0 || gap >= -tolerance)) {
      return GiOutcome::kOptimal;
    }
    (gap > 0.0 ? lo : hi) = mu_k;
    if (lo >= cap) {
      // No finite multiplier: the cone only touches the rest (accepted within tolerance)
      // or misses it.
      capped = true;
      return gap <= settings.feasibility_tolerance * (1.0 + d) ? GiOutcome::kOptimal
                                                               : GiOutcome::kInfeasible;
    }
    if (hi < kInf && hi - lo <= 4.0 * kEps * hi) {
      return GiOutcome::kOptimal;  // phi is continuous: the root is pinned to rounding
    }
    const bool held = !inner_binding(level);
    double next = held ? held_root(level) : nested_newton(level);
    const double model_root = next;
    if (std::abs(next - mu_k) <= 4.0 * kEps * mu_k) {
      if (std::abs(gap) <= kConeStagnation * std::max(1.0, d)) {
        return GiOutcome::kOptimal;  // Newton has converged to rounding
      }
      next = std::numeric_limits<double>::quiet_NaN();  // stalled far from the root
    }
    if (hi == kInf && gap > 0.0 && last_gap > 0.0 && gap > kSlowProgress * last_gap &&
        next > mu_k) {
      // Still below the root and the steps only creep towards it (the active set changes at
      // every step, so that each scratch.model's root lies short of the real one): overshoot, so
      // that an upper bracket is found and the bracketed steps below take over.
      next = mu_k + kAcceleration * (next - mu_k);
    }
    last_gap = gap > 0.0 ? gap : 0.0;
    if (!(next > lo && next < hi)) {
      if (hi == kInf) {
        // No usable slope (the active rows pin u along C): only the multipliers move with
        // mu, linearly. Just past the first of them to reach 0 that row leaves and u starts
        // to move (a cap that starts to bind under rows which held the speed below it). No
        // further than the far jump that reaches the cap quickly where none decreases (or
        // one decreases only slowly).
        const double breakpoint = held && std::isnan(model_root)
                                      ? gi.held_breakpoint(set, problem->cones[k].C, scratch.model)
                                      : kInf;
        next = std::min(mu_k + kPastBreakpoint * breakpoint,
                        std::max(kExpansion * lo, cone_state[k].mu_scale));
      } else if (lo == 0.0 && !zero_done) {
        next = 0.0;
      } else if (lo == 0.0 && hi > kGeometric * cone_state[k].mu_scale) {
        next = hi / kGeometric;
      } else if (lo > 0.0 && hi > kGeometric * lo) {
        next = std::sqrt(lo * hi);  // brackets spanning decades shrink geometrically
      } else {
        next = 0.5 * (lo + hi);
      }
    }
    next = std::min(next, cap);
    if (++iterations > iteration_limit) {
      return GiOutcome::kIterationLimit;
    }
    const double delta = next - mu_k;
    mu_k = next;
    // The scratch.model's root with the active set held: where that active set is still optimal
    // there, its point and multipliers follow in closed form, and the evaluation below (a
    // factor update, the warm constraints re-added, a scan) is not needed.
    if (held && next == model_root && num_soc == 1 &&
        std::abs(delta) <= kHeldReach * (next - delta) &&
        gi.move_along_cone(set, problem->cones[k].C, scratch.model, delta)) {
      const double moved_gap = cone_gap(k);
      if (moved_gap <= tolerance && (mu_k == 0.0 || moved_gap >= -tolerance)) {
        return GiOutcome::kOptimal;
      }
    }
  }
}

GiOutcome Solver::Workspace::solve_qp(double shift, bool rows) noexcept {
  set.set_shift(shift);
  set.set_rows_enabled(rows);
  iteration_limit = iterations + settings.max_iterations;
  capped = false;
  return solve_level(0);
}

void Solver::Workspace::fill_point(Result& result, Status status, const Vector& u) noexcept {
  set_point(result, status, u);
  internal::compute_objective_and_residuals(*problem, result, set.inv_norms(),
                                            {.diagonal_h = hessian.diagonal}, settings.certificate);
}

void Solver::Workspace::set_point(Result& result, Status status, const Vector& u) noexcept {
  result.status = status;
  // Plain loops, not Eigen's assignments: for a handful of entries their set-up costs more
  // than the copy (callgrind).
  result.u.resize(n);
  result.bound_multipliers.resize(n);
  for (int j = 0; j < n; ++j) {
    result.u[j] = u[j];
    result.bound_multipliers[j] = 0.0;
  }
  result.iterations = iterations;
  std::fill_n(result.row_multipliers.data(), problem->num_rows(), 0.0);
  result.cone_multipliers.fill(0.0);
  for (int k = 0; k < kMaxCones; ++k) {
    result.cone_duals[k].setZero(k < problem->num_cones() ? problem->cones[k].c.size() : 0);
  }
  result.num_active = 0;
  result.relaxation = 0.0;
}

void Solver::Workspace::fill(Result& result, Status status, double relaxation) noexcept {
  set_point(result, status, gi.u());
  result.relaxation = relaxation;
  std::array<bool, kMaxCones> cone_active{};
  const int m = problem->num_rows();
  for (int j = 0; j < gi.num_active(); ++j) {
    const int p = gi.active(j);
    const double lambda = gi.multiplier(j);
    ActiveConstraint entry;
    if (p < m) {
      result.row_multipliers[p] = lambda * set.inv_norm(p);
      entry = {ConstraintKind::kRow, p};
    } else if (p < m + n) {
      result.bound_multipliers[p - m] += lambda;
      entry = {ConstraintKind::kLower, p - m};
    } else if (p < m + 2 * n) {
      result.bound_multipliers[p - m - n] -= lambda;
      entry = {ConstraintKind::kUpper, p - m - n};
    } else {
      const auto k = set.equality_cone(p);
      result.cone_duals[k][set.equality_row(p)] -= lambda * set.equality_scale(p);
      cone_active[k] = true;
      continue;
    }
    result.active[result.num_active++] = entry;
  }
  for (int l = 0; l < num_soc; ++l) {
    const auto k = soc[l];
    if (mu[k] > 0.0) {
      cone_gap(k);
      result.cone_duals[k] = 2.0 * mu[k] * scratch.residual;
      cone_active[k] = true;
    }
  }
  for (int k = 0; k < problem->num_cones(); ++k) {
    if (cone_active[k]) {
      result.cone_multipliers[k] = result.cone_duals[k].norm();
      result.active[result.num_active++] = {ConstraintKind::kCone, k};
    }
  }
  // The method's last scan of the rows was at this u (it found none violated) and measured
  // their violation on the way; the residuals then read the norms of the active rows only,
  // computed above.
  if (set.scanned_at(result.u)) {
    const double row_violation = set.scanned_row_violation();
    internal::compute_objective_and_residuals(
        *problem, result, set.known_inv_norms(),
        {.row_violation = &row_violation, .diagonal_h = hessian.diagonal}, settings.certificate);
  } else {
    internal::compute_objective_and_residuals(
        *problem, result, set.inv_norms(), {.diagonal_h = hessian.diagonal}, settings.certificate);
  }
}

Solver::Solver(const Capacity& capacity, const SolverSettings& settings) {
  capacity.validate();
  settings.validate();
  workspace_ = std::make_unique<Workspace>(capacity, settings);
}

Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

const SolverSettings& Solver::settings() const noexcept { return workspace_->settings; }

long Solver::box_prefix_starts() const noexcept { return workspace_->gi.box_prefix_starts(); }

long Solver::held_cone_solves() const noexcept { return workspace_->held_cone_solves; }

void Solver::reset() noexcept { workspace_->warm.forget(); }

namespace {
void fill_invalid(const Problem& problem, Result& result) noexcept {
  result.status = Status::kInvalidInput;
  result.u.setZero(std::min(problem.num_variables(), kMaxVariables));
  result.objective = 0.0;
  result.iterations = 0;
  result.num_active = 0;
  result.primal_residual = kInf;
  result.dual_residual = kInf;
  result.complementarity = kInf;
  result.relaxation = 0.0;
}
}  // namespace

Status Solver::solve(const Problem& problem, Result& result) noexcept {
  Workspace& ws = *workspace_;
  ws.problem = internal::Borrowed<Problem>(problem);
  ws.iterations = 0;
  if (!ws.check_and_factor(problem, result)) {
    fill_invalid(problem, result);
    return result.status;
  }
  const int m = problem.num_rows();
  if (!ws.settings.warm_start || !ws.warm.fits(ws.n, m, problem.num_cones())) {
    ws.warm.reshape(ws.n, m, problem.num_cones());
  }
  ws.mu = ws.warm.mu;
  const double tol = ws.settings.feasibility_tolerance;
  const bool equalities_consistent = ws.set.prepare(problem, tol);
  const bool hard_consistent = equalities_consistent && ws.prepare_cones();

  Status status = Status::kInfeasible;
  GiOutcome outcome = GiOutcome::kInfeasible;
  // A held answer keeps the warm start's active set as it was, bounds first.
  const bool held = hard_consistent && ws.one_cone_bound() && ws.solve_held_cone();
  if (held) {
    outcome = GiOutcome::kOptimal;
  } else if (hard_consistent) {
    outcome = ws.solve_qp(0.0, true);
  }
  // The method's scan of the rows checks each for NaN and infinity and finds the zero rows;
  // without a scan of them all (no optimum), one pass here. A row found not finite was never
  // used, and the answer is invalid input.
  if (!ws.set.rows_checked()) {
    ws.set.check_rows();
  }
  if (!ws.set.finite_rows()) {
    fill_invalid(problem, result);
    return result.status;
  }
  const bool zero_rows_hold = ws.set.zero_row_violation() <= tol;
  if (hard_consistent) {
    if (outcome == GiOutcome::kOptimal) {
      status = zero_rows_hold ? Status::kSolved : Status::kInfeasible;
      ws.fill(result, status, 0.0);
    } else if (outcome == GiOutcome::kInfeasible && !ws.settings.least_violation) {
      ws.fill_point(result, Status::kInfeasible,
                    ws.gi.u().cwiseMax(problem.lower).cwiseMin(problem.upper));
      outcome = GiOutcome::kOptimal;  // answered: no least-violation search
    } else if (outcome == GiOutcome::kInfeasible) {
      outcome = ws.solve_qp(0.0, false);
      if (outcome == GiOutcome::kOptimal) {
        // Rows alone are the conflict: bisect on their relaxation.
        double lo = 0.0;
        double hi = std::max(0.0, internal::max_row_violation(problem, ws.gi.u()));
        std::array<double, kMaxCones> hi_mu = ws.mu;
        bool kept = false;  // result holds the answer at the feasible hi
        for (int step = 0; step < kMaxBisections && hi - lo > kRelaxationTolerance * (1.0 + hi);
             ++step) {
          // Feasible only with finite cone multipliers, so that the answer has a KKT
          // certificate; the margin keeps those multipliers moderate where a cone touches.
          const double mid = 0.5 * (lo + hi);
          if (ws.solve_qp(mid, true) == GiOutcome::kOptimal && !ws.capped) {
            hi = mid;
            hi_mu = ws.mu;
            // Kept: where a cone only touches the relaxed rows, the re-solve below (a margin
            // above, from another warm start) can still need a multiplier beyond the cap.
            ws.fill(result, Status::kInfeasible, mid);
            kept = true;
          } else {
            lo = mid;
            ws.mu = hi_mu;  // a capped mu is a poor start for the next try
          }
        }
        const double relaxed = hi + kRelaxationMargin * (1.0 + hi);
        ws.mu = hi_mu;
        outcome = ws.solve_qp(relaxed, true);
        if (outcome == GiOutcome::kOptimal) {
          ws.fill(result, Status::kInfeasible, relaxed);
        } else if (kept) {
          outcome = GiOutcome::kOptimal;  // the answer at hi stands
          result.iterations = ws.iterations;
          ws.mu = hi_mu;
        }
      }
    }
  }
  if (outcome == GiOutcome::kIterationLimit) {
    // Give the caller a point within the box and the cones when one is at hand.
    ws.iterations = 0;
    if (hard_consistent && ws.solve_qp(0.0, false) == GiOutcome::kOptimal) {
      ws.fill_point(result, Status::kIterationLimit, ws.gi.u());
    } else {
      ws.fill_point(result, Status::kIterationLimit,
                    ws.gi.u().cwiseMax(problem.lower).cwiseMin(problem.upper));
    }
  } else if (outcome == GiOutcome::kInfeasible) {
    // The box and the cones alone are empty.
    ws.fill_point(result, Status::kInfeasible,
                  ws.gi.u().cwiseMax(problem.lower).cwiseMin(problem.upper));
  }
  if (!held) {
    ws.bounds_first();
  }
  ws.warm.mu = ws.mu;
  return result.status;
}

}  // namespace cbfstl::qp
