#include "cbfstl/stl/preflight.hpp"

#include <algorithm>
#include <cmath>

#include "common/number_format.hpp"
#include "stl/ramp.hpp"

namespace cbfstl::stl {

namespace {

/// Step [m] and iteration limit of the (sub)gradient ascent that finds where a task is met.
constexpr double kAscentStep = 0.02;
constexpr int kAscentIterations = 5000;
/// A gradient norm below this is a flat spot [predicate unit / m].
constexpr double kFlat = 1e-9;

// Three significant digits: a pre-flight line compares distances, speeds and times.
std::string num(double v) { return cbfstl::internal::format_number(v, 3); }

BarrierInput at(const Eigen::Vector2d& p) {
  BarrierInput in;
  in.robot = Eigen::Vector3d(p.x(), p.y(), 0.0);
  return in;
}

std::string name(const SpecificationBarrier& b, int i) {
  return "task " + std::to_string(i + 1) + " '" + b.task(i).text + "'";
}

// Walks up min over `tasks` of rho from p until it reaches `target` (or stops improving);
// returns the best point, its value in `best`.
Eigen::Vector2d ascend(SpecificationBarrier& b, const std::vector<int>& tasks, Eigen::Vector2d p,
                       double target, double& best) {
  Eigen::Vector2d best_point = p;
  best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kAscentIterations; ++k) {
    double value = std::numeric_limits<double>::infinity();
    Eigen::RowVector2d g = Eigen::RowVector2d::Zero();
    for (int i : tasks) {
      Eigen::RowVector2d gi;
      const double v = b.robustness(i, at(p), &gi);
      if (v < value) {
        value = v;
        g = gi;
      }
    }
    if (value > best) {
      best = value;
      best_point = p;
    }
    if (value >= target || g.norm() < kFlat) break;
    p += kAscentStep * g.transpose() / g.norm();
  }
  return best_point;
}

bool depends_on_user(const SpecificationBarrier& b, int i) { return b.task(i).uses_user; }

double target_time(const TaskInfo& info, double t_act) {
  switch (info.kind) {
    case TaskKind::kAlways:
      return info.interval.lower;
    case TaskKind::kUntilHold:
      return t_act;
    default:
      return info.interval.upper;
  }
}

}  // namespace

std::string PreflightReport::text() const {
  std::string out;
  for (const auto& t : tasks) out += t.line + "\n";
  for (const auto& e : errors) out += "error: " + e + "\n";
  for (const auto& w : warnings) out += "warning: " + w + "\n";
  return out;
}

PreflightReport preflight(SpecificationBarrier& b, const Eigen::Vector2d& start) {
  const BarrierSettings& s = b.settings();
  const double r = s.margin;
  const double v_max = s.max_speed;
  const bool anytime = s.policy == BarrierPolicy::kAnytime;
  const int n = b.num_tasks();
  PreflightReport report;
  report.tasks.resize(n);
  std::vector<Eigen::Vector2d> begin(n, start);
  std::vector<Eigen::Vector2d> goal(n, start);
  std::vector<double> end_time(n, 0.0);

  // Tasks in the order their predecessors allow (a predecessor ends no later than a start).
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
    return b.task(i).interval.upper < b.task(j).interval.upper;
  });
  for (int i : order) {
    const TaskInfo& info = b.task(i);
    PreflightTask& pt = report.tasks[i];
    pt.task = i;
    const int pred = anytime ? info.predecessor : -1;
    pt.activation_time = pred >= 0 ? end_time[pred] : 0.0;
    begin[i] = pred >= 0 ? goal[pred] : start;
    const double t_star = target_time(info, pt.activation_time);
    pt.time_available = t_star - pt.activation_time;
    if (depends_on_user(b, i)) {
      pt.checked = false;
      goal[i] = begin[i];
      end_time[i] = info.kind == TaskKind::kAlways ? info.interval.upper : info.interval.lower;
      pt.line = name(b, i) + ": depends on the user's motion: not checked";
      continue;
    }
    Eigen::RowVector2d grad;
    const double rho = b.robustness(i, at(begin[i]), &grad);
    double lipschitz = grad.norm();
    if (!(lipschitz > kFlat)) lipschitz = 1.0;
    pt.distance = std::max(0.0, r - rho) / lipschitz;
    const double gamma_inf = r + s.gamma_inf_fraction * (info.rho_opt - r);
    double reached = 0.0;
    goal[i] = ascend(b, {i}, begin[i], gamma_inf, reached);
    const double earliest = pt.activation_time + pt.distance / v_max;
    end_time[i] = info.kind == TaskKind::kAlways || info.kind == TaskKind::kUntilHold
                      ? info.interval.upper
                      : std::max(info.interval.lower, earliest);
    if (reached < r) {
      pt.ok = false;
      report.errors.push_back(name(b, i) + ": its predicate reaches at most rho = " + num(reached) +
                              " < r = " + num(r) + " from (" + num(begin[i].x()) + ", " +
                              num(begin[i].y()) + "): not satisfiable with margin");
    }
    if (pt.distance == 0.0) {
      pt.line = name(b, i) + ": already met at activation (rho = " + num(rho) +
                " >= r = " + num(r) + "): ok";
      continue;
    }
    const std::string needs =
        name(b, i) + ": needs " + num(pt.distance) + " m in " + num(pt.time_available) + " s";
    if (pt.time_available <= 0.0) {
      pt.ok = false;
      pt.line = needs + ": must already hold at activation t = " + num(pt.activation_time) +
                " s (rho = " + num(rho) + " < r = " + num(r) + ")";
      report.errors.push_back(pt.line);
      continue;
    }
    pt.straight_speed = pt.distance / pt.time_available;
    const double gamma0 = b.smooth_robustness(i, at(begin[i])) - s.delta;
    internal::Ramp ramp{
        .shape = s.ramp, .gamma0 = gamma0, .gamma_inf = gamma_inf, .margin = r, .rate = 0.0};
    ramp.rate = internal::deadline_rate(s.ramp, gamma0, gamma_inf, r, pt.time_available);
    pt.ramp_speed = internal::ramp_peak_slope(ramp) / lipschitz;
    // The rate the barrier will pick (BarrierPolicy), and when its ramp reaches r.
    const double rate_v =
        internal::velocity_rate(s.ramp, lipschitz, s.kappa * v_max, gamma0, gamma_inf);
    if (anytime) ramp.rate = std::max(ramp.rate, rate_v);
    pt.expected_completion = pt.activation_time + internal::ramp_reach_time(ramp);
    std::string line = needs + " = " + num(pt.straight_speed) + " m/s (ramp " + num(pt.ramp_speed) +
                       " m/s at activation; expected met at t = " + num(pt.expected_completion) +
                       " s)";
    if (pt.straight_speed > v_max || pt.ramp_speed > v_max) {
      pt.ok = false;
      line += " > v_max = " + num(v_max) + " m/s: deadline not reachable";
      report.errors.push_back(line);
    } else if (anytime && pt.ramp_speed > s.kappa * v_max) {
      line += " > kappa v_max = " + num(s.kappa * v_max) +
              " m/s: the deadline rate l_T replaces the velocity-aware rate";
      report.warnings.push_back(line);
    } else {
      line += " <= v_max = " + num(v_max) + " m/s: ok";
    }
    pt.line = line;
  }

  // The smooth min undershoots the min by up to ln(p)/eta.
  const double undershoot = std::log(static_cast<double>(n)) / s.eta;
  if (!(undershoot < r)) {
    report.errors.push_back("ln(p)/eta = ln(" + std::to_string(n) + ")/" + num(s.eta) + " = " +
                            num(undershoot) + " >= r = " + num(r) +
                            ": the smooth min can hide the margin; raise eta");
  }

  // Joint satisfiability: tasks that must hold over overlapping times need a common point
  // with rho >= r for both (an always/hold window overlapping another task's window).
  const auto hold_window = [&](int i) {
    const TaskInfo& info = b.task(i);
    return info.kind == TaskKind::kAlways || info.kind == TaskKind::kUntilHold;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (depends_on_user(b, i) || depends_on_user(b, j)) continue;
      const TimeInterval wi = b.task(i).interval;
      const TimeInterval wj = b.task(j).interval;
      const double lo = std::max(wi.lower, wj.lower);
      const double hi = std::min(wi.upper, wj.upper);
      if (lo > hi) continue;
      if (hold_window(i) || hold_window(j)) {
        // Until halves are met at different times by design (psi1 before psi2).
        if (b.task(i).partner == j) continue;
        double best = 0.0;
        ascend(b, {i, j}, start, r, best);
        if (best < r) {
          report.errors.push_back(name(b, i) + " and " + name(b, j) + " must hold together over [" +
                                  num(lo) + ", " + num(hi) + "] s but reach at most min rho = " +
                                  num(best) + " < r = " + num(r) + ": not jointly satisfiable");
        }
        continue;
      }
      // Two eventually-tasks active at once (neither follows the other): one order of
      // visiting their goals must meet both deadlines at v_max.
      if (anytime && (b.task(i).predecessor == j || b.task(j).predecessor == i)) continue;
      const auto visit = [&](int first, int second) {
        const PreflightTask& f = report.tasks[first];
        const double t1 = std::max(b.task(first).interval.lower, f.distance / v_max);
        const double leg = (goal[second] - goal[first]).norm();
        return t1 <= b.task(first).interval.upper &&
               t1 + leg / v_max <= b.task(second).interval.upper;
      };
      if (!visit(i, j) && !visit(j, i)) {
        report.errors.push_back(
            name(b, i) + " and " + name(b, j) + " are active together, but their goals are " +
            num((goal[i] - goal[j]).norm()) +
            " m apart: no visiting order meets both deadlines at v_max = " + num(v_max) + " m/s");
      }
    }
  }
  return report;
}

}  // namespace cbfstl::stl
