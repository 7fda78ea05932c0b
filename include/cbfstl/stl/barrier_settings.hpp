#pragma once
/// \file
/// Settings of the compilation of a specification into the time-varying barrier B(x, t)
/// (method.md sections 3 and 4; docs/design/stl-barrier.md).

namespace cbfstl::stl {

/// How the gamma ramps of the tasks are scheduled (method.md section 3).
enum class BarrierPolicy {
  /// The project's reconstruction (default): activation-relative ramps, velocity-aware rate,
  /// event-based switch-off of eventually-tasks, sequences activated in window order.
  kAnytime,
  /// Plain Lindemann & Dimarogonas: every ramp starts at t = 0 with gamma0 from x(0), the
  /// rate reaches r exactly at the fixed t* (a for G, b for F), switch-off at the fixed time.
  kLindemann,
};

/// The shape of a task's gamma ramp from gamma0 (activation) towards gammaInf.
enum class RampShape {
  /// Linear at the velocity-aware slope c = kappa L v_max (or the deadline's, if steeper) until
  /// gamma reaches r, then an exponential approach to gammaInf with the same slope at r (C1):
  /// a task is met as soon as the robot can get there (default, beyond the paper).
  kLinear,
  /// The paper's exponential gammaInf + (gamma0 - gammaInf) e^(-l t), which moves fastest at
  /// activation and then creeps, so a task is met only near its deadline.
  kExponential,
};

/// Which always-tasks the controller enforces as hard rows instead of inside the soft STL row
/// (docs/specification.md "Hard safety tasks").
enum class HardSafety {
  /// A static avoidance task is hard: `always` (unbounded or always[0,b]) over predicates
  /// that read only the robot's position (not its heading, not the user), so that its set is
  /// fixed like a wall's (default, beyond the paper).
  kAuto,
  /// Every task stays in the one soft STL row (the paper).
  kNone,
};

struct BarrierSettings {
  BarrierPolicy policy = BarrierPolicy::kAnytime;
  RampShape ramp = RampShape::kLinear;
  HardSafety hard_safety = HardSafety::kAuto;
  /// Smooth-min sharpness eta [1/predicate unit], > 0: B = -(1/eta) ln(sum o_i e^(-eta b_i)).
  /// method.md suggests 5-10; the smooth min undershoots the min by at most ln(p)/eta.
  double eta = 8.0;
  /// Robustness margin r [predicate unit, m for distance predicates], > 0: b_i >= 0 at the
  /// task's time implies rho(psi_i) >= r.
  double margin = 0.1;
  /// delta [predicate unit], > 0: gamma0 = rho~(psi_i)(x(t_act)) - delta, so every barrier
  /// starts strictly positive.
  double delta = 0.05;
  /// Where gammaInf lies in (r, rho_opt): gammaInf = r + fraction (rho_opt - r), in (0, 1).
  double gamma_inf_fraction = 0.5;
  /// kappa, in (0, 1]: the velocity-aware rate (linear slope c_v = kappa L v_max, exponential
  /// l_v = kappa L v_max / (gammaInf - gamma0)) uses this fraction of the speed cap (headroom
  /// for obstacles and the FOV).
  double kappa = 0.7;
  /// Planar speed cap v_max [m/s], > 0 (the controller's max_speed).
  double max_speed = 1.0;
  /// rho_opt [predicate unit] assumed for a task whose best robustness has no finite bound
  /// (e.g. `robot.x > 3`), > margin. Distance and region predicates get theirs from the
  /// formula (eps for `dist(...) < eps`, the inscribed radius for `in(...)`).
  double unbounded_rho_opt = 1.0;

  /// Throws cbfstl::Error naming the field and the value, e.g.
  /// `barrier.eta = 0: must be > 0`.
  void validate() const;
};

}  // namespace cbfstl::stl
