#include "cbfstl/stl/monitor.hpp"

#include <cmath>

#include "cbfstl/error.hpp"
#include "stl/ring.hpp"
#include "stl/robustness_ops.hpp"
#include "stl/suggest.hpp"
#include "stl/window.hpp"

namespace cbfstl::stl {
namespace {

using internal::kMinusInf;
using internal::kPlusInf;
using internal::Ring;

void bind_expression(Expression& e, const std::vector<std::string>& columns,
                     const Specification* spec) {
  if (e.op == ExprOp::kSignal) {
    e.column = -1;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (columns[c] == e.name) e.column = static_cast<int>(c);
    }
    if (e.column < 0) {
      std::string message = "unknown signal '" + e.name + "': the trace has no such column" +
                            internal::did_you_mean(e.name, columns);
      if (spec != nullptr) {
        message = format_source_message(spec->source, spec->source_name, e.where, message);
      }
      throw Error(message);
    }
  }
  for (auto& arg : e.args) bind_expression(arg, columns, spec);
}

void bind_formula(Formula& f, const std::vector<std::string>& columns, const Specification* spec) {
  for (auto& e : f.operands) bind_expression(e, columns, spec);
  for (auto& c : f.children) bind_formula(c, columns, spec);
}

// A numeric signal during evaluation: a constant, a trace column (no copy) or a buffer.
struct Values {
  const double* data = nullptr;
  int buffer = -1;  // workspace buffer holding data, -1 if none
  bool is_constant = false;
  double constant = 0.0;
  [[nodiscard]] double at(std::size_t i) const { return is_constant ? constant : data[i]; }
};

// Sliding min/max with the window bounds found on the fly (no index arrays): lo and hi
// only move forward, each sample enters and leaves the deque once.
template <bool kMax, bool kPast>
void sliding_extreme(std::span<const double> t, const double* v, const TimeInterval& w, double* out,
                     Ring<long>& deque) {
  const long n = static_cast<long>(t.size());
  const double empty = kMax ? kMinusInf : kPlusInf;
  deque.restart(0);
  long lo = 0;
  long hi = -1;
  for (long i = 0; i < n; ++i) {
    const double ti = t[static_cast<std::size_t>(i)];
    const double from = kPast ? ti - w.upper - kTimeTolerance : ti + w.lower - kTimeTolerance;
    const double to = kPast ? ti - w.lower + kTimeTolerance : ti + w.upper + kTimeTolerance;
    const long last = kPast ? i : n - 1;
    while (hi < last && t[static_cast<std::size_t>(hi + 1)] <= to) {
      ++hi;
      const double x = v[hi];
      while (!deque.empty()) {
        const double back = v[deque.back()];
        if (kMax ? back > x : back < x) break;
        deque.pop_back();
      }
      deque.push_back(hi);
    }
    if (!kPast) lo = std::max(lo, i);
    while (lo < (kPast ? i : n) && t[static_cast<std::size_t>(lo)] < from) ++lo;
    while (!deque.empty() && deque.front() < lo) deque.pop_front();
    out[i] = deque.empty() ? empty : v[deque.front()];
  }
}

}  // namespace

struct OfflineMonitor::Workspace {
  Formula formula;
  std::size_t n = 0;
  std::vector<std::vector<double>> buffers;
  std::vector<int> free_buffers;
  Ring<long> deque;
  const Trace* trace = nullptr;
  int result = -1;  // buffer of the last evaluate()

  int acquire() {
    if (free_buffers.empty()) {
      buffers.emplace_back();
      free_buffers.push_back(static_cast<int>(buffers.size()) - 1);
    }
    const int b = free_buffers.back();
    free_buffers.pop_back();
    buffers[static_cast<std::size_t>(b)].resize(n);
    return b;
  }
  void release(int b) {
    if (b >= 0) free_buffers.push_back(b);
  }
  double* data(int b) { return buffers[static_cast<std::size_t>(b)].data(); }

  // out = op(a) or op(a, b) elementwise into a new buffer (constants fold).
  template <class Op>
  Values map(const Values& a, Op op) {
    if (a.is_constant) return Values{nullptr, -1, true, op(a.constant)};
    const int b = a.buffer >= 0 ? a.buffer : acquire();
    double* out = data(b);
    for (std::size_t i = 0; i < n; ++i) out[i] = op(a.data[i]);
    return Values{out, b, false, 0.0};
  }
  template <class Op>
  Values zip(const Values& a, const Values& b, Op op) {
    if (a.is_constant && b.is_constant)
      return Values{nullptr, -1, true, op(a.constant, b.constant)};
    const int r = a.buffer >= 0 ? a.buffer : (b.buffer >= 0 ? b.buffer : acquire());
    double* out = data(r);
    if (a.is_constant) {
      for (std::size_t i = 0; i < n; ++i) out[i] = op(a.constant, b.data[i]);
    } else if (b.is_constant) {
      for (std::size_t i = 0; i < n; ++i) out[i] = op(a.data[i], b.constant);
    } else {
      for (std::size_t i = 0; i < n; ++i) out[i] = op(a.data[i], b.data[i]);
    }
    if (a.buffer >= 0 && a.buffer != r) release(a.buffer);
    if (b.buffer >= 0 && b.buffer != r) release(b.buffer);
    return Values{out, r, false, 0.0};
  }
  // A buffer that may be written (copies a column view).
  int owned(const Values& v) {
    if (v.buffer >= 0) return v.buffer;
    const int b = acquire();
    double* out = data(b);
    for (std::size_t i = 0; i < n; ++i) out[i] = v.at(i);
    return b;
  }

  // Exactly the floating-point operations of evaluate(), so that offline and online agree.
  Values expression(const Expression& e) {
    switch (e.op) {
      case ExprOp::kConstant:
        return Values{nullptr, -1, true, e.value};
      case ExprOp::kSignal:
        return Values{trace->column(static_cast<std::size_t>(e.column)).data(), -1, false, 0.0};
      case ExprOp::kNegate:
        return map(expression(e.args[0]), [](double a) { return -a; });
      case ExprOp::kAdd:
        return zip(expression(e.args[0]), expression(e.args[1]),
                   [](double a, double b) { return a + b; });
      case ExprOp::kSubtract:
        return zip(expression(e.args[0]), expression(e.args[1]),
                   [](double a, double b) { return a - b; });
      case ExprOp::kMultiply:
        return zip(expression(e.args[0]), expression(e.args[1]),
                   [](double a, double b) { return a * b; });
      case ExprOp::kDivide:
        return zip(expression(e.args[0]), expression(e.args[1]),
                   [](double a, double b) { return a / b; });
      case ExprOp::kAbs:
        return map(expression(e.args[0]), [](double a) { return std::abs(a); });
      case ExprOp::kSqrt:
        return map(expression(e.args[0]), [](double a) { return std::sqrt(a); });
      case ExprOp::kMin:
      case ExprOp::kMax: {
        const bool is_min = e.op == ExprOp::kMin;
        Values r = expression(e.args[0]);
        for (std::size_t k = 1; k < e.args.size(); ++k) {
          r = zip(r, expression(e.args[k]), [is_min](double a, double b) {
            return std::isnan(a) || std::isnan(b) ? std::numeric_limits<double>::quiet_NaN()
                                                  : (is_min ? std::min(a, b) : std::max(a, b));
          });
        }
        return r;
      }
      case ExprOp::kNorm: {
        Values sum{nullptr, -1, true, 0.0};
        for (const auto& arg : e.args) {
          sum = zip(sum, expression(arg), [](double s, double a) { return s + a * a; });
        }
        return map(sum, [](double s) { return std::sqrt(s); });
      }
      case ExprOp::kRegion: {
        const Region& region = *e.region;
        return zip(expression(e.args[0]), expression(e.args[1]), [&region](double x, double y) {
          return signed_distance(region, Eigen::Vector2d(x, y));
        });
      }
    }
    return Values{nullptr, -1, true, std::numeric_limits<double>::quiet_NaN()};
  }

  // The robustness signal of f in a workspace buffer (returned; the caller releases it).
  int formula_signal(const Formula& f) {
    const auto times = trace->times();
    switch (f.op) {
      case FormulaOp::kTrue:
      case FormulaOp::kFalse: {
        const int b = acquire();
        std::fill_n(data(b), n, f.op == FormulaOp::kTrue ? kPlusInf : kMinusInf);
        return b;
      }
      case FormulaOp::kValue:
        return owned(map(expression(f.operands[0]), internal::value_robustness));
      case FormulaOp::kCompare: {
        const Comparison c = f.comparison;
        const Values a = expression(f.operands[0]);
        const Values b = expression(f.operands[1]);
        switch (c) {  // one loop per comparison: the branch stays out of the loop
          case Comparison::kGreater:
          case Comparison::kGreaterEqual:
            return owned(zip(a, b, [](double x, double y) {
              return internal::comparison_robustness(Comparison::kGreater, x, y);
            }));
          case Comparison::kLess:
          case Comparison::kLessEqual:
            return owned(zip(a, b, [](double x, double y) {
              return internal::comparison_robustness(Comparison::kLess, x, y);
            }));
          case Comparison::kEqual:
            return owned(zip(a, b, [](double x, double y) {
              return internal::comparison_robustness(Comparison::kEqual, x, y);
            }));
          case Comparison::kNotEqual:
            return owned(zip(a, b, [](double x, double y) {
              return internal::comparison_robustness(Comparison::kNotEqual, x, y);
            }));
        }
        return owned(Values{nullptr, -1, true, kMinusInf});
      }
      case FormulaOp::kNot: {
        const int b = formula_signal(f.children[0]);
        double* v = data(b);
        for (std::size_t i = 0; i < n; ++i) v[i] = -v[i];
        return b;
      }
      case FormulaOp::kAnd:
      case FormulaOp::kOr: {
        const int r = formula_signal(f.children[0]);
        for (std::size_t k = 1; k < f.children.size(); ++k) {
          const int b = formula_signal(f.children[k]);
          double* out = data(r);
          const double* x = data(b);
          if (f.op == FormulaOp::kAnd) {
            for (std::size_t i = 0; i < n; ++i) out[i] = std::min(out[i], x[i]);
          } else {
            for (std::size_t i = 0; i < n; ++i) out[i] = std::max(out[i], x[i]);
          }
          release(b);
        }
        return r;
      }
      case FormulaOp::kImplies: {
        const int a = formula_signal(f.children[0]);
        const int b = formula_signal(f.children[1]);
        double* out = data(a);
        const double* x = data(b);
        for (std::size_t i = 0; i < n; ++i) out[i] = std::max(-out[i], x[i]);
        release(b);
        return a;
      }
      case FormulaOp::kAlways:
      case FormulaOp::kEventually:
      case FormulaOp::kHistorically:
      case FormulaOp::kOnce: {
        const int a = formula_signal(f.children[0]);
        const int r = acquire();
        const double* v = data(a);
        double* out = data(r);
        switch (f.op) {
          case FormulaOp::kAlways:
            sliding_extreme<false, false>(times, v, f.interval, out, deque);
            break;
          case FormulaOp::kEventually:
            sliding_extreme<true, false>(times, v, f.interval, out, deque);
            break;
          case FormulaOp::kHistorically:
            sliding_extreme<false, true>(times, v, f.interval, out, deque);
            break;
          default:
            sliding_extreme<true, true>(times, v, f.interval, out, deque);
            break;
        }
        release(a);
        return r;
      }
      case FormulaOp::kUntil:
      case FormulaOp::kSince:
        return until_since(f);
    }
    return acquire();
  }

  int until_since(const Formula& f) {
    const auto times = trace->times();
    const bool until = f.op == FormulaOp::kUntil;
    const int phi_buffer = formula_signal(f.children[0]);
    const int psi_buffer = formula_signal(f.children[1]);
    const std::span<const double> phi(data(phi_buffer), n);
    const std::span<const double> psi(data(psi_buffer), n);
    const auto w =
        until ? internal::future_windows(times, f.interval.lower, f.interval.upper, kTimeTolerance)
              : internal::past_windows(times, f.interval.lower, f.interval.upper, kTimeTolerance);
    const int r = acquire();
    const std::span<double> out(data(r), n);
    if (until) {
      internal::sliding_monoid<internal::UntilMonoid>(psi, phi, w, out);
    } else {
      internal::sliding_monoid<internal::SinceMonoid>(psi, phi, w, out);
    }
    // Until: also min of phi over [i, lo_i - 1]; since: over [hi_i + 1, i].
    internal::IndexWindows side;
    side.lo.resize(n);
    side.hi.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      side.lo[i] = until ? static_cast<long>(i) : w.hi[i] + 1;
      side.hi[i] = until ? w.lo[i] - 1 : static_cast<long>(i);
    }
    std::vector<double> side_min(n);
    internal::sliding_extreme<false>(phi, side, kPlusInf, side_min);
    for (std::size_t i = 0; i < n; ++i) out[i] = std::min(out[i], side_min[i]);
    release(phi_buffer);
    release(psi_buffer);
    return r;
  }
};

OfflineMonitor::OfflineMonitor(const Formula& f, const std::vector<std::string>& columns,
                               const Specification* spec)
    : workspace_(std::make_unique<Workspace>()) {
  workspace_->formula = bind(f, columns, spec);
}

OfflineMonitor::~OfflineMonitor() = default;
OfflineMonitor::OfflineMonitor(OfflineMonitor&&) noexcept = default;
OfflineMonitor& OfflineMonitor::operator=(OfflineMonitor&&) noexcept = default;

std::span<const double> OfflineMonitor::evaluate(const Trace& trace) {
  Workspace& w = *workspace_;
  w.trace = &trace;
  w.n = trace.size();
  w.free_buffers.clear();
  for (std::size_t b = 0; b < w.buffers.size(); ++b) w.free_buffers.push_back(static_cast<int>(b));
  w.result = w.formula_signal(w.formula);
  w.trace = nullptr;
  return std::span<const double>(w.data(w.result), w.n);
}

std::vector<double> OfflineMonitor::evaluate_and_take(const Trace& trace) {
  (void)evaluate(trace);
  return std::move(workspace_->buffers[static_cast<std::size_t>(workspace_->result)]);
}

Formula bind(const Formula& f, const std::vector<std::string>& columns, const Specification* spec) {
  Formula bound = f;
  bind_formula(bound, columns, spec);
  return bound;
}

std::vector<double> robustness_signal(const Formula& f, const Trace& trace) {
  OfflineMonitor monitor(f, trace.names());
  return monitor.evaluate_and_take(trace);
}

double robustness(const Formula& f, const Trace& trace) {
  if (trace.empty()) throw Error("trace has no samples: robustness at t_0 is undefined");
  return robustness_signal(f, trace).front();
}

}  // namespace cbfstl::stl
