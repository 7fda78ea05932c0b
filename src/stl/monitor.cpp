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
        message = spec->message_at(e.where, message);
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

}  // namespace

struct OfflineMonitor::Workspace {
  Formula formula;
  std::size_t n = 0;
  std::vector<internal::SampleBuffer> buffers;
  std::vector<int> free_buffers;
  Ring<long> deque;
  internal::UntilSinceScratch until_since_scratch;
  const Trace* trace = nullptr;
  int result = -1;  // buffer of the last evaluate()

  int acquire() {
    if (free_buffers.empty()) {
      buffers.emplace_back();
      free_buffers.reserve(buffers.size());  // evaluate() refills it without allocating
      free_buffers.push_back(static_cast<int>(buffers.size()) - 1);
    }
    const int b = free_buffers.back();
    free_buffers.pop_back();
    buffers[static_cast<std::size_t>(b)].reserve(n);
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
        // Future windows overwrite their operand in place (one trace-length buffer fewer to
        // fault in); past windows need a buffer of their own.
        const bool future = f.op == FormulaOp::kAlways || f.op == FormulaOp::kEventually;
        const int a = formula_signal(f.children[0]);
        const int r = future ? a : acquire();
        double* v = data(a);
        double* out = data(r);
        switch (f.op) {
          case FormulaOp::kAlways:
            internal::sliding_extreme<false, false>(times, v, f.interval, out, deque);
            break;
          case FormulaOp::kEventually:
            internal::sliding_extreme<true, false>(times, v, f.interval, out, deque);
            break;
          case FormulaOp::kHistorically:
            internal::sliding_extreme<false, true>(times, v, f.interval, out, deque);
            break;
          default:
            internal::sliding_extreme<true, true>(times, v, f.interval, out, deque);
            break;
        }
        if (!future) release(a);
        return r;
      }
      case FormulaOp::kUntil:
      case FormulaOp::kSince:
        return until_since(f);
    }
    return acquire();
  }

  int until_since(const Formula& f) {
    const int phi = formula_signal(f.children[0]);
    const int psi = formula_signal(f.children[1]);
    const int r = acquire();
    if (f.op == FormulaOp::kUntil) {
      internal::until_since<false>(trace->times(), data(psi), data(phi), f.interval, data(r),
                                   until_since_scratch);
    } else {
      internal::until_since<true>(trace->times(), data(psi), data(phi), f.interval, data(r),
                                  until_since_scratch);
    }
    release(phi);
    release(psi);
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
  const std::span<const double> rho = evaluate(trace);
  return std::vector<double>(rho.begin(), rho.end());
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
