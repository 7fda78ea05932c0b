#pragma once
/// \file
/// A cone's residual as a function of its multiplier while the active set stays put. At
/// multiplier mu the dual active-set method's factor has free columns J2 (the null space of
/// the active normals in the H_mu metric); moving mu by delta with the same active set
/// changes the residual r = C u + c to
///
///     r(mu + delta) = (I + 2 delta M)^{-1} r(mu),   M = (C J2)(C J2)^T   (r x r),
///
/// exactly (the offset of the active rows cancels). With M = Q diag(lambda) Q^T and
/// w = Q^T r(mu), ||r(mu + delta)||^2 = sum_i w_i^2 / (1 + 2 delta lambda_i)^2, so the root
/// of ||r|| = d on the model costs scalar work only. The solver's steps on mu take it
/// instead of a single Newton step of the real function: where psi = 1/||r|| - 1/d bends
/// (M's eigenvalues differ), one evaluation then lands where several Newton steps did
/// (docs/design/qp-solver.md, "Method", step 2).

#include <array>

#include "cbfstl/qp/problem.hpp"

namespace cbfstl::qp::internal {

struct ConeModel {
  using Gram = std::array<std::array<double, kMaxConeSize>, kMaxConeSize>;

  int rows = 0;                           // r
  Gram gram{};                            // M, symmetric positive semidefinite
  std::array<double, kMaxConeSize> r0{};  // r(mu)

  /// The multiplier mu' >= 0 with ||r(mu')|| = d on the model, by Newton on 1/||r|| - 1/d
  /// (concave and increasing in mu', so the iterates approach the root from below after
  /// at most one step), or 0 when the model's residual at mu' = 0 is already within d. NaN
  /// when the model gives no slope (M r(mu) = 0: u does not move along C as mu changes).
  /// A two-row model of rank one (one free direction) has its root in closed form.
  [[nodiscard]] double root(double mu, double d) const noexcept;
  /// The same with the iterates starting at `start` >= 0 (where a root is expected) instead
  /// of at mu.
  [[nodiscard]] double root(double mu, double d, double start) const noexcept;
  /// r(mu + delta) = (I + 2 delta M)^{-1} r(mu), by Cholesky; false where I + 2 delta M is
  /// not positive definite (a delta < 0 beyond the model's reach).
  [[nodiscard]] bool residual_at(double delta, std::array<double, kMaxConeSize>& r) const noexcept;

 private:
  template <int R>
  [[nodiscard]] bool residual_at_n(double delta,
                                   std::array<double, kMaxConeSize>& r) const noexcept;
};

}  // namespace cbfstl::qp::internal
