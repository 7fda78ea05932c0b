#include "cbfstl/stl/barrier.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "cbfstl/stl/monitor.hpp"
#include "stl/barrier_compile.hpp"
#include "stl/barrier_tape.hpp"
#include "stl/ramp.hpp"

namespace cbfstl::stl {

namespace {

using internal::Gradient;
using internal::kNumVariables;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Below this gradient norm [predicate unit / m] the predicate is treated as 1-Lipschitz
/// when choosing the velocity-aware rate (a flat spot says nothing about the slope ahead).
constexpr double kMinLipschitz = 1e-6;
/// A ramp whose target time is closer than this [s] cannot use the deadline rate l_T.
constexpr double kMinRampTime = 1e-9;

/// Terms of the smooth min with eta (v_k - min) above this weigh less than e^-40 ~ 4e-18
/// relative to the smallest and are skipped (their effect is below double round-off).
constexpr double kNegligibleExponent = 40.0;

// Task-level gradient: the five variables, then the explicit time derivative.
constexpr int kTimeSlot = kNumVariables;
using TaskGradient = std::array<double, kNumVariables + 1>;

// Smooth min -(1/eta) ln(sum e^(-eta v_k)) with the log-sum-exp shift, and its softmax-
// weighted gradient. n >= 1.
template <std::size_t N>
double smooth_min(const double* v, const std::array<double, N>* g, int n, double eta,
                  std::array<double, N>& out) noexcept {
  if (n == 1) {
    out = g[0];
    return v[0];
  }
  int argmin = 0;
  bool nan = std::isnan(v[0]);
  for (int k = 1; k < n; ++k) {
    nan = nan || std::isnan(v[k]);
    if (v[k] < v[argmin]) argmin = k;
  }
  if (nan) {
    out.fill(std::numeric_limits<double>::quiet_NaN());
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double m = v[argmin];
  // The smallest term weighs e^0 = 1 exactly.
  double sum = 1.0;
  out = g[argmin];
  for (int k = 0; k < n; ++k) {
    const double z = eta * (v[k] - m);
    if (k == argmin || z > kNegligibleExponent) continue;  // weight below e^-40: round-off
    const double w = std::exp(-z);
    sum += w;
    for (std::size_t c = 0; c < N; ++c) out[c] += w * g[k][c];
  }
  for (std::size_t c = 0; c < N; ++c) out[c] /= sum;
  return m - std::log(sum) / eta;
}

bool ended(TaskPhase p) noexcept { return p == TaskPhase::kSatisfied || p == TaskPhase::kFailed; }

}  // namespace

struct SpecificationBarrier::Impl {
  BarrierSettings settings;
  internal::CompiledProgram program;
  std::vector<TaskStatus> status;
  std::vector<int> order;  // update order: by window end, then start
  bool started = false;
  bool uses_user = false;
  std::array<double, kNumVariables> vars{};
  std::vector<double> literal_value;
  std::vector<Gradient> literal_gradient;
  std::vector<double> task_value;
  std::vector<TaskGradient> task_gradient;
  std::vector<int> hard_tasks;
  std::vector<int> hard_rank;  // task -> its index in hard_tasks, -1 for a soft task

  [[nodiscard]] const internal::CompiledTask& task(int i) const { return program.tasks[i]; }

  void load(const BarrierInput& in) noexcept {
    vars = {in.robot.x(), in.robot.y(), in.robot.z(), in.user_position.x(), in.user_position.y()};
  }

  // Evaluates task i's tape and its literals; returns the literal count.
  int literals(int i) noexcept {
    const internal::CompiledTask& t = task(i);
    program.tape.evaluate(vars.data(), t.node_begin, t.node_end);
    int n = 0;
    for (int k = t.literal_begin; k < t.literal_end; ++k, ++n) {
      const internal::Literal& l = program.literals[k];
      literal_value[n] = l.sign * program.tape.value(l.node);
      const Gradient& g = program.tape.gradient(l.node);
      for (int v = 0; v < kNumVariables; ++v) literal_gradient[n][v] = l.sign * g[v];
    }
    return n;
  }

  // rho~ of task i; writes its gradient to g[0 .. kNumVariables).
  double smooth(int i, double* g) noexcept {
    const internal::CompiledTask& t = task(i);
    if (t.literal_end - t.literal_begin == 1) {
      // A single literal is its own smooth min. Reading the tape directly (rather than through
      // literal_gradient) avoids a wide reload of just-stored scalars, which the CPU cannot
      // forward from its store buffer and which stalled every evaluate().
      program.tape.evaluate(vars.data(), t.node_begin, t.node_end);
      const internal::Literal& l = program.literals[t.literal_begin];
      const Gradient& lg = program.tape.gradient(l.node);
      for (int v = 0; v < kNumVariables; ++v) g[v] = l.sign * lg[v];
      return l.sign * program.tape.value(l.node);
    }
    const int n = literals(i);
    Gradient out{};
    const double rho =
        smooth_min(literal_value.data(), literal_gradient.data(), n, settings.eta, out);
    for (int v = 0; v < kNumVariables; ++v) g[v] = out[v];
    return rho;
  }

  double hard(int i, Gradient& g) noexcept {
    const int n = literals(i);
    int pick = 0;
    for (int k = 1; k < n; ++k) {
      if (std::isnan(literal_value[k])) {
        g.fill(literal_value[k]);
        return literal_value[k];
      }
      if (literal_value[k] < literal_value[pick]) pick = k;
    }
    g = literal_gradient[pick];
    return literal_value[pick];
  }

  [[nodiscard]] double target_time(int i, double t_act) const noexcept {
    const TaskInfo& info = task(i).info;
    switch (info.kind) {
      case TaskKind::kAlways:
        return info.interval.lower;
      case TaskKind::kUntilHold:
        return t_act;  // psi1 must hold from the start
      default:
        return info.interval.upper;
    }
  }

  void activate(int i, double t) noexcept {
    TaskStatus& st = status[i];
    st.phase = TaskPhase::kActive;
    st.activation_time = t;
    Gradient g{};
    const double rho = smooth(i, g.data());
    const double r = settings.margin;
    const double gamma0 = rho - settings.delta;
    if (!(gamma0 < r)) {
      // Already meets the margin with room delta: hold rho~ >= r (no ramp needed).
      st.gamma0 = r;
      st.gamma_inf = r;
      st.rate = 0.0;
      return;
    }
    const double gamma_inf = r + settings.gamma_inf_fraction * (task(i).info.rho_opt - r);
    double lipschitz = std::hypot(g[internal::kRobotX], g[internal::kRobotY]);
    if (!(lipschitz > kMinLipschitz)) lipschitz = 1.0;
    const double rate_v = internal::velocity_rate(
        settings.ramp, lipschitz, settings.kappa * settings.max_speed, gamma0, gamma_inf);
    const double span = target_time(i, t) - t;
    const double rate_t = span > kMinRampTime
                              ? internal::deadline_rate(settings.ramp, gamma0, gamma_inf, r, span)
                              : kInf;
    double rate = 0.0;
    if (settings.policy == BarrierPolicy::kAnytime) {
      rate = std::isfinite(rate_t) ? std::max(rate_v, rate_t) : rate_v;
    } else {
      rate = std::isfinite(rate_t) ? rate_t : rate_v;
    }
    st.gamma0 = gamma0;
    st.gamma_inf = gamma_inf;
    st.rate = rate;
  }

  [[nodiscard]] double gamma(int i, double t, double* slope) const noexcept {
    const TaskStatus& st = status[i];
    if (st.phase == TaskPhase::kPending) {
      if (slope) *slope = 0.0;
      return st.gamma0;
    }
    const internal::Ramp ramp{.shape = settings.ramp,
                              .gamma0 = st.gamma0,
                              .gamma_inf = st.gamma_inf,
                              .margin = settings.margin,
                              .rate = st.rate};
    return internal::ramp_value(ramp, t - st.activation_time, slope);
  }

  void finish(int i, double t, bool satisfied) noexcept {
    status[i].phase = satisfied ? TaskPhase::kSatisfied : TaskPhase::kFailed;
    status[i].end_time = t;
  }

  void update(const BarrierInput& in) noexcept {
    load(in);
    const double t = in.t;
    const double r = settings.margin;
    const bool anytime = settings.policy == BarrierPolicy::kAnytime;
    if (!started) {
      started = true;
      for (int i : order) {
        if (!anytime || task(i).info.predecessor < 0) activate(i, t);
      }
    }
    Gradient g{};
    for (int i : order) {
      TaskStatus& st = status[i];
      const TaskInfo& info = task(i).info;
      if (st.phase == TaskPhase::kPending && info.predecessor >= 0 &&
          ended(status[info.predecessor].phase)) {
        activate(i, t);
      }
      if (st.phase != TaskPhase::kActive || info.kind == TaskKind::kUntilHold) continue;
      const double rho = hard(i, g);
      const double a = info.interval.lower;
      const double b = info.interval.upper;
      const bool in_window = t >= a - kTimeTolerance && t <= b + kTimeTolerance;
      if (info.kind == TaskKind::kAlways) {
        if (in_window) st.min_robustness = std::min(st.min_robustness, rho);
        if (t > b + kTimeTolerance) finish(i, t, st.min_robustness >= r);
        continue;
      }
      if (in_window) st.max_robustness = std::max(st.max_robustness, rho);
      if (anytime && in_window && rho >= r) {
        finish(i, t, true);  // event-based switch-off
      } else if (t > b + kTimeTolerance) {
        finish(i, t, st.max_robustness >= r);
      }
    }
    // The hold half of an until ends with its partner; rho(psi1) counts before that instant.
    for (int i = 0; i < static_cast<int>(status.size()); ++i) {
      TaskStatus& st = status[i];
      const TaskInfo& info = task(i).info;
      if (info.kind != TaskKind::kUntilHold || st.phase != TaskPhase::kActive) continue;
      const TaskStatus& partner = status[info.partner];
      if (ended(partner.phase)) {
        finish(i, t, partner.phase == TaskPhase::kSatisfied && st.min_robustness >= r);
      } else {
        st.min_robustness = std::min(st.min_robustness, hard(i, g));
      }
    }
  }

  // b_i and its gradient (time slot included) into slot n of task_value / task_gradient.
  void task_barrier(int i, double t, int n) noexcept {
    TaskGradient& tg = task_gradient[n];
    const double rho = smooth(i, tg.data());
    double slope = 0.0;
    const double gam = gamma(i, t, &slope);
    task_value[n] = rho - gam;
    tg[kTimeSlot] = -slope;
  }

  bool evaluate(const BarrierInput& in, BarrierValue& out, int hard_left_out) noexcept {
    load(in);
    int n = 0;
    for (int i = 0; i < static_cast<int>(status.size()); ++i) {
      if (status[i].phase != TaskPhase::kActive) continue;
      if (hard_rank[i] >= 0 && hard_rank[i] < hard_left_out) continue;
      task_barrier(i, in.t, n++);
    }
    if (n == 0) return false;
    write(in, n, out);
    return true;
  }

  bool evaluate_task(int i, const BarrierInput& in, BarrierValue& out) noexcept {
    if (status[i].phase != TaskPhase::kActive) return false;
    load(in);
    task_barrier(i, in.t, 0);
    write(in, 1, out);
    return true;
  }

  // B = smooth min of slots [0, n) and its derivatives into out.
  void write(const BarrierInput& in, int n, BarrierValue& out) noexcept {
    TaskGradient g{};
    out.value = smooth_min(task_value.data(), task_gradient.data(), n, settings.eta, g);
    out.d_dx << g[internal::kRobotX], g[internal::kRobotY], g[internal::kRobotTheta];
    out.d_duser << g[internal::kUserX], g[internal::kUserY];
    out.d_dt_explicit = g[kTimeSlot];
    // From the scalars rather than out.d_duser: a vector reload of the two just-stored entries
    // cannot be forwarded from the store buffer. Same products and sum as the dot product.
    out.d_dt = out.d_dt_explicit + (g[internal::kUserX] * in.user_velocity.x() +
                                    g[internal::kUserY] * in.user_velocity.y());
  }
};

SpecificationBarrier::SpecificationBarrier(const Specification& spec,
                                           const BarrierSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  settings.validate();
  impl_->settings = settings;
  impl_->program = internal::compile_program(spec, settings);
  const int n = static_cast<int>(impl_->program.tasks.size());
  impl_->status.resize(n);
  impl_->order.resize(n);
  std::iota(impl_->order.begin(), impl_->order.end(), 0);
  const auto& tasks = impl_->program.tasks;
  std::stable_sort(impl_->order.begin(), impl_->order.end(), [&](int i, int j) {
    return std::make_tuple(tasks[i].info.interval.upper, tasks[i].info.interval.lower) <
           std::make_tuple(tasks[j].info.interval.upper, tasks[j].info.interval.lower);
  });
  int max_literals = 0;
  for (const auto& t : tasks) {
    max_literals = std::max(max_literals, t.literal_end - t.literal_begin);
    impl_->uses_user = impl_->uses_user || t.info.uses_user;
  }
  impl_->hard_rank.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!tasks[i].info.hard) continue;
    impl_->hard_rank[i] = static_cast<int>(impl_->hard_tasks.size());
    impl_->hard_tasks.push_back(i);
  }
  impl_->literal_value.resize(max_literals);
  impl_->literal_gradient.resize(max_literals);
  impl_->task_value.resize(n);
  impl_->task_gradient.resize(n);
}

SpecificationBarrier::~SpecificationBarrier() = default;
SpecificationBarrier::SpecificationBarrier(SpecificationBarrier&&) noexcept = default;
SpecificationBarrier& SpecificationBarrier::operator=(SpecificationBarrier&&) noexcept = default;

void SpecificationBarrier::reset() noexcept {
  impl_->started = false;
  std::fill(impl_->status.begin(), impl_->status.end(), TaskStatus{});
}

void SpecificationBarrier::update(const BarrierInput& input) noexcept { impl_->update(input); }

bool SpecificationBarrier::evaluate(const BarrierInput& input, BarrierValue& out,
                                    int hard_left_out) noexcept {
  return impl_->evaluate(input, out, hard_left_out);
}

bool SpecificationBarrier::evaluate_task(int i, const BarrierInput& input,
                                         BarrierValue& out) noexcept {
  return impl_->evaluate_task(i, input, out);
}

std::span<const int> SpecificationBarrier::hard_tasks() const noexcept { return impl_->hard_tasks; }

int SpecificationBarrier::num_tasks() const noexcept {
  return static_cast<int>(impl_->status.size());
}
const TaskInfo& SpecificationBarrier::task(int i) const noexcept {
  return impl_->program.tasks[i].info;
}
const TaskStatus& SpecificationBarrier::status(int i) const noexcept { return impl_->status[i]; }
bool SpecificationBarrier::active(int i) const noexcept {
  return impl_->status[i].phase == TaskPhase::kActive;
}
double SpecificationBarrier::gamma(int i, double t) const noexcept {
  return impl_->gamma(i, t, nullptr);
}

double SpecificationBarrier::robustness(int i, const BarrierInput& input,
                                        Eigen::RowVector2d* d_dp) noexcept {
  impl_->load(input);
  Gradient g{};
  const double rho = impl_->hard(i, g);
  if (d_dp) *d_dp << g[internal::kRobotX], g[internal::kRobotY];
  return rho;
}

double SpecificationBarrier::smooth_robustness(int i, const BarrierInput& input) noexcept {
  impl_->load(input);
  Gradient g{};
  return impl_->smooth(i, g.data());
}

bool SpecificationBarrier::uses_user() const noexcept { return impl_->uses_user; }
const BarrierSettings& SpecificationBarrier::settings() const noexcept { return impl_->settings; }

}  // namespace cbfstl::stl
