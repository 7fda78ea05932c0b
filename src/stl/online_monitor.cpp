#include "cbfstl/stl/online_monitor.hpp"

#include <cmath>

#include "cbfstl/stl/monitor.hpp"
#include "stl/ring.hpp"
#include "stl/robustness_ops.hpp"
#include "stl/window.hpp"

namespace cbfstl::stl {

using internal::kMinusInf;
using internal::kPlusInf;
using internal::Ring;

namespace {

// One formula node, evaluated incrementally. `out` holds its final values by sample index;
// out.end() is the number of samples it has answered.
struct Node {
  const Formula* formula = nullptr;
  std::vector<int> kids;
  Ring<double> out;
  long lo = 0;  // window [lo, hi] of the sample being answered
  long hi = -1;
  long next = 0;  // next child sample to enter the deque / the back stack
  Ring<long> deque;
  long next2 = 0;  // until: lead min of phi; since: trail min of phi
  Ring<long> deque2;
  long f0 = 0;  // two-stack queue: front [f0, f1) with suffix aggregates, back [f1, next)
  long f1 = 0;
  double back_v = kMinusInf;
  double back_p = kPlusInf;
  Ring<double> suffix_v;
  Ring<double> suffix_p;
  double running = 0.0;  // unbounded past: aggregate of [0, hi]
};

template <bool kMax>
void push_monotone(Ring<long>& deque, const Ring<double>& values, long j) {
  const double x = values[j];
  while (!deque.empty()) {
    const double back = values[deque.back()];
    if (kMax ? back > x : back < x) break;
    deque.pop_back();
  }
  deque.push_back(j);
}

}  // namespace

struct OnlineMonitor::State {
  std::unique_ptr<const Formula> formula;
  std::size_t columns = 0;
  std::vector<Node> nodes;  // post-order: children before parents; root last
  Ring<double> times;
  long seen = 0;
  double last_time = 0.0;  // of the latest sample (times may already be released)
  long answered = 0;
  bool finished = false;
  double horizon = 0.0;
  std::vector<OnlineAnswer> answers;

  int build(const Formula& f) {
    Node node;
    node.formula = &f;
    for (const auto& child : f.children) node.kids.push_back(build(child));
    node.running = (f.op == FormulaOp::kHistorically) ? kPlusInf : kMinusInf;
    nodes.push_back(std::move(node));
    return static_cast<int>(nodes.size()) - 1;
  }

  // True once every child sample in [.., t_i + b] is final. Windows as in the offline
  // monitor (internal::WindowCursor): on time differences, with window_tolerance(t_i).
  bool future_ready(long i, long kids_done, double upper, bool at_end) const {
    if (at_end && kids_done == seen) return true;
    if (kids_done == 0) return false;
    const long probe = std::min(kids_done, seen - 1);
    return times[probe] - times[i] > upper + window_tolerance(times[i]);
  }

  void advance_future_window(Node& n, long i) {
    const TimeInterval& w = n.formula->interval;
    const double ti = times[i];
    const double e = window_tolerance(ti);
    n.lo = std::max(n.lo, i);
    while (n.lo < seen && times[n.lo] - ti < w.lower - e) ++n.lo;
    n.hi = std::max(n.hi, i);
    while (n.hi + 1 < seen && times[n.hi + 1] - ti <= w.upper + e) ++n.hi;
  }

  void advance_past_window(Node& n, long i) {
    const TimeInterval& w = n.formula->interval;
    const double ti = times[i];
    const double e = window_tolerance(ti);
    while (n.lo < i && ti - times[n.lo] > w.upper + e) ++n.lo;
    while (n.hi + 1 <= i && ti - times[n.hi + 1] >= w.lower - e) ++n.hi;
  }

  double atom(const Formula& f, std::span<const double> sample) const {
    switch (f.op) {
      case FormulaOp::kTrue:
        return kPlusInf;
      case FormulaOp::kFalse:
        return kMinusInf;
      case FormulaOp::kValue:
        return internal::value_robustness(evaluate(f.operands[0], sample));
      default:
        return internal::comparison_robustness(f.comparison, evaluate(f.operands[0], sample),
                                               evaluate(f.operands[1], sample));
    }
  }

  void advance_boolean(Node& n) {
    long done = seen;
    for (int k : n.kids) done = std::min(done, nodes[k].out.end());
    for (long i = n.out.end(); i < done; ++i) {
      const Formula& f = *n.formula;
      double v = nodes[n.kids[0]].out[i];
      if (f.op == FormulaOp::kNot) v = -v;
      if (f.op == FormulaOp::kImplies) v = std::max(-v, nodes[n.kids[1]].out[i]);
      for (std::size_t k = 1; k < n.kids.size() && f.op != FormulaOp::kImplies; ++k) {
        const double x = nodes[n.kids[k]].out[i];
        v = f.op == FormulaOp::kAnd ? std::min(v, x) : std::max(v, x);
      }
      n.out.push_back(v);
    }
    for (int k : n.kids) nodes[k].out.release_before(done);
  }

  template <bool kMax>
  void advance_extreme(Node& n, bool at_end) {
    Node& c = nodes[n.kids[0]];
    const TimeInterval& w = n.formula->interval;
    const bool past = is_past(n.formula->op);
    const double empty = kMax ? kMinusInf : kPlusInf;
    while (n.out.end() < seen) {
      const long i = n.out.end();
      if (past) {
        advance_past_window(n, i);
        if (c.out.end() <= n.hi) break;
      } else {
        if (!future_ready(i, c.out.end(), w.upper, at_end)) break;
        advance_future_window(n, i);
      }
      if (past && !w.bounded()) {  // [0, hi]: a running aggregate, no deque
        for (; n.next <= n.hi; ++n.next) {
          n.running =
              kMax ? std::max(n.running, c.out[n.next]) : std::min(n.running, c.out[n.next]);
        }
        n.out.push_back(n.hi >= 0 ? n.running : empty);
        c.out.release_before(n.next);
        continue;
      }
      n.next = std::max(n.next, n.lo);
      for (; n.next <= n.hi; ++n.next) push_monotone<kMax>(n.deque, c.out, n.next);
      while (!n.deque.empty() && n.deque.front() < n.lo) n.deque.pop_front();
      n.out.push_back(n.deque.empty() ? empty : c.out[n.deque.front()]);
      c.out.release_before(n.lo);
    }
  }

  template <class Monoid>
  double two_stack(Node& n, const Ring<double>& psi, const Ring<double>& phi) {
    if (n.lo > n.next) {
      n.f0 = n.f1 = n.next = n.lo;
      n.back_v = kMinusInf;
      n.back_p = kPlusInf;
    }
    for (; n.next <= n.hi; ++n.next) {
      Monoid::combine(n.back_v, n.back_p, psi[n.next], phi[n.next], n.back_v, n.back_p);
    }
    while (n.f0 < n.lo) {
      if (n.f0 == n.f1) {
        n.suffix_v.assign_range(n.f1, n.next);
        n.suffix_p.assign_range(n.f1, n.next);
        double v = kMinusInf;
        double p = kPlusInf;
        for (long j = n.next - 1; j >= n.f1; --j) {
          Monoid::combine(psi[j], phi[j], v, p, v, p);
          n.suffix_v[j] = v;
          n.suffix_p[j] = p;
        }
        n.f1 = n.next;
        n.back_v = kMinusInf;
        n.back_p = kPlusInf;
      }
      ++n.f0;
    }
    double v = n.back_v;
    double p = n.back_p;
    if (n.f0 < n.f1) Monoid::combine(n.suffix_v[n.f0], n.suffix_p[n.f0], n.back_v, n.back_p, v, p);
    return v;
  }

  void advance_until(Node& n, bool at_end) {
    Node& phi = nodes[n.kids[0]];
    Node& psi = nodes[n.kids[1]];
    const TimeInterval& w = n.formula->interval;
    while (n.out.end() < seen) {
      const long i = n.out.end();
      if (!future_ready(i, std::min(phi.out.end(), psi.out.end()), w.upper, at_end)) break;
      advance_future_window(n, i);
      double value = kMinusInf;
      if (n.lo <= n.hi) {
        const double v = two_stack<internal::UntilMonoid>(n, psi.out, phi.out);
        // min of phi over [i, lo - 1]
        n.next2 = std::max(n.next2, i);
        for (; n.next2 <= n.lo - 1; ++n.next2) push_monotone<false>(n.deque2, phi.out, n.next2);
        while (!n.deque2.empty() && n.deque2.front() < i) n.deque2.pop_front();
        const double lead = n.deque2.empty() ? kPlusInf : phi.out[n.deque2.front()];
        value = std::min(lead, v);
      }
      n.out.push_back(value);
      phi.out.release_before(std::min(i + 1, n.f0));
      psi.out.release_before(n.f0);
    }
  }

  void advance_since(Node& n) {
    Node& phi = nodes[n.kids[0]];
    Node& psi = nodes[n.kids[1]];
    while (n.out.end() < seen) {
      const long i = n.out.end();
      advance_past_window(n, i);
      if (phi.out.end() <= i || psi.out.end() <= n.hi) break;
      double value = kMinusInf;
      if (n.lo <= n.hi) {
        const double v = two_stack<internal::SinceMonoid>(n, psi.out, phi.out);
        // min of phi over [hi + 1, i]
        n.next2 = std::max(n.next2, n.hi + 1);
        for (; n.next2 <= i; ++n.next2) push_monotone<false>(n.deque2, phi.out, n.next2);
        while (!n.deque2.empty() && n.deque2.front() < n.hi + 1) n.deque2.pop_front();
        const double trail = n.deque2.empty() ? kPlusInf : phi.out[n.deque2.front()];
        value = std::min(trail, v);
      }
      n.out.push_back(value);
      if (n.formula->interval.bounded()) {
        phi.out.release_before(std::min(n.f0, n.hi + 1));
        psi.out.release_before(n.f0);
      } else {
        // The window starts at sample 0 for ever, so the front never pops: everything
        // already folded into the back aggregate can go.
        phi.out.release_before(std::min(n.next, n.hi + 1));
        psi.out.release_before(n.next);
      }
    }
  }

  void advance(bool at_end) {
    for (Node& n : nodes) {
      switch (n.formula->op) {
        case FormulaOp::kTrue:
        case FormulaOp::kFalse:
        case FormulaOp::kValue:
        case FormulaOp::kCompare:
          break;  // computed when the sample arrives
        case FormulaOp::kNot:
        case FormulaOp::kAnd:
        case FormulaOp::kOr:
        case FormulaOp::kImplies:
          advance_boolean(n);
          break;
        case FormulaOp::kAlways:
        case FormulaOp::kHistorically:
          advance_extreme<false>(n, at_end);
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kOnce:
          advance_extreme<true>(n, at_end);
          break;
        case FormulaOp::kUntil:
          advance_until(n, at_end);
          break;
        case FormulaOp::kSince:
          advance_since(n);
          break;
      }
    }
  }

  // Emits the root's new answers and forgets the times nobody needs any more.
  void collect(double now) {
    answers.clear();
    Node& root = nodes.back();
    for (; answered < root.out.end(); ++answered) {
      answers.push_back({static_cast<std::size_t>(answered), times[answered], root.out[answered],
                         now - times[answered]});
    }
    root.out.release_before(answered);
    long needed = answered;
    for (const Node& n : nodes) {
      if (!is_temporal(n.formula->op)) continue;
      long need = n.out.end();
      if (is_past(n.formula->op))
        need = std::min(need, n.formula->interval.bounded() ? n.lo : n.hi + 1);
      needed = std::min(needed, need);
    }
    times.release_before(needed);
  }
};

OnlineMonitor::OnlineMonitor(const Formula& formula, const std::vector<std::string>& columns,
                             const Specification* spec)
    : state_(std::make_unique<State>()) {
  state_->formula = std::make_unique<const Formula>(bind(formula, columns, spec));
  state_->columns = columns.size();
  state_->build(*state_->formula);
  state_->horizon = future_horizon(*state_->formula);
  state_->answers.reserve(64);
}

OnlineMonitor::~OnlineMonitor() = default;
OnlineMonitor::OnlineMonitor(OnlineMonitor&&) noexcept = default;
OnlineMonitor& OnlineMonitor::operator=(OnlineMonitor&&) noexcept = default;

PushResult OnlineMonitor::push(double time, std::span<const double> sample) noexcept {
  State& s = *state_;
  if (s.finished) return {PushStatus::kFinished, {}};
  if (sample.size() != s.columns) return {PushStatus::kWrongSampleSize, {}};
  if (!std::isfinite(time) || (s.seen > 0 && !(time > s.last_time))) {
    return {PushStatus::kTimeNotIncreasing, {}};
  }
  s.times.push_back(time);
  s.last_time = time;
  for (Node& n : s.nodes) {
    if (n.kids.empty()) n.out.push_back(s.atom(*n.formula, sample));
  }
  ++s.seen;
  s.advance(false);
  s.collect(time);
  return {PushStatus::kOk, s.answers};
}

std::span<const OnlineAnswer> OnlineMonitor::finish() noexcept {
  State& s = *state_;
  if (s.finished) {
    s.answers.clear();
    return s.answers;
  }
  s.finished = true;
  s.advance(true);
  s.collect(s.last_time);
  return s.answers;
}

double OnlineMonitor::horizon() const noexcept { return state_->horizon; }

std::size_t OnlineMonitor::samples_seen() const noexcept {
  return static_cast<std::size_t>(state_->seen);
}

}  // namespace cbfstl::stl
