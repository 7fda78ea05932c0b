#include "support/stl_reference.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cbfstl::stl::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTolerance = 1e-9;  // the documented sample-time tolerance

double undefined_is_false(double v) { return std::isnan(v) ? -kInf : v; }

double value(const Expression& e, const Trace& trace, std::size_t i) {
  const auto arg = [&](std::size_t k) { return value(e.args[k], trace, i); };
  switch (e.op) {
    case ExprOp::kConstant:
      return e.value;
    case ExprOp::kSignal: {
      const auto c = trace.find(e.name);
      if (!c) throw std::runtime_error("reference: no column " + e.name);
      return trace.column(*c)[i];
    }
    case ExprOp::kNegate:
      return -arg(0);
    case ExprOp::kAdd:
      return arg(0) + arg(1);
    case ExprOp::kSubtract:
      return arg(0) - arg(1);
    case ExprOp::kMultiply:
      return arg(0) * arg(1);
    case ExprOp::kDivide:
      return arg(0) / arg(1);
    case ExprOp::kAbs:
      return std::fabs(arg(0));
    case ExprOp::kSqrt:
      return std::sqrt(arg(0));
    case ExprOp::kMin:
    case ExprOp::kMax: {
      double r = e.op == ExprOp::kMin ? kInf : -kInf;
      for (std::size_t k = 0; k < e.args.size(); ++k) {
        const double v = arg(k);
        if (std::isnan(v)) return v;
        r = e.op == ExprOp::kMin ? (v < r ? v : r) : (v > r ? v : r);
      }
      return r;
    }
    case ExprOp::kNorm: {
      double s = 0.0;
      for (std::size_t k = 0; k < e.args.size(); ++k) s += arg(k) * arg(k);
      return std::sqrt(s);
    }
    case ExprOp::kRegion:
      return signed_distance(*e.region, Eigen::Vector2d(arg(0), arg(1)));
  }
  return std::nan("");
}

// The documented membership rule, written out: on time differences, with the tolerance of
// the anchor time t_i (kTimeTolerance + |t_i| * 2^-50).
double tolerance_at(double t) { return kTolerance + std::abs(t) * 0x1p-50; }

bool in_future_window(const Trace& trace, std::size_t i, std::size_t j, const TimeInterval& w) {
  const auto t = trace.times();
  const double e = tolerance_at(t[i]);
  return j >= i && t[j] - t[i] >= w.lower - e && t[j] - t[i] <= w.upper + e;
}

bool in_past_window(const Trace& trace, std::size_t i, std::size_t j, const TimeInterval& w) {
  const auto t = trace.times();
  const double e = tolerance_at(t[i]);
  return j <= i && t[i] - t[j] >= w.lower - e && t[i] - t[j] <= w.upper + e;
}

}  // namespace

std::vector<double> reference_robustness(const Formula& f, const Trace& trace) {
  const std::size_t n = trace.size();
  std::vector<double> out(n);
  std::vector<std::vector<double>> c;
  for (const auto& child : f.children) c.push_back(reference_robustness(child, trace));
  for (std::size_t i = 0; i < n; ++i) {
    double r = 0.0;
    switch (f.op) {
      case FormulaOp::kTrue:
        r = kInf;
        break;
      case FormulaOp::kFalse:
        r = -kInf;
        break;
      case FormulaOp::kValue:
        r = undefined_is_false(value(f.operands[0], trace, i));
        break;
      case FormulaOp::kCompare: {
        const double a = value(f.operands[0], trace, i);
        const double b = value(f.operands[1], trace, i);
        switch (f.comparison) {
          case Comparison::kGreater:
          case Comparison::kGreaterEqual:
            r = a - b;
            break;
          case Comparison::kLess:
          case Comparison::kLessEqual:
            r = b - a;
            break;
          case Comparison::kEqual:
            r = -std::fabs(a - b);
            break;
          case Comparison::kNotEqual:
            r = std::fabs(a - b);
            break;
        }
        r = undefined_is_false(r);
        break;
      }
      case FormulaOp::kNot:
        r = -c[0][i];
        break;
      case FormulaOp::kAnd:
        r = kInf;
        for (const auto& v : c) r = v[i] < r ? v[i] : r;
        break;
      case FormulaOp::kOr:
        r = -kInf;
        for (const auto& v : c) r = v[i] > r ? v[i] : r;
        break;
      case FormulaOp::kImplies:
        r = -c[0][i] > c[1][i] ? -c[0][i] : c[1][i];
        break;
      case FormulaOp::kAlways:
      case FormulaOp::kHistorically:
        r = kInf;
        for (std::size_t j = 0; j < n; ++j) {
          const bool in = f.op == FormulaOp::kAlways ? in_future_window(trace, i, j, f.interval)
                                                     : in_past_window(trace, i, j, f.interval);
          if (in && c[0][j] < r) r = c[0][j];
        }
        break;
      case FormulaOp::kEventually:
      case FormulaOp::kOnce:
        r = -kInf;
        for (std::size_t j = 0; j < n; ++j) {
          const bool in = f.op == FormulaOp::kEventually ? in_future_window(trace, i, j, f.interval)
                                                         : in_past_window(trace, i, j, f.interval);
          if (in && c[0][j] > r) r = c[0][j];
        }
        break;
      case FormulaOp::kUntil:
        // max over t' in [t+a, t+b] of min(psi(t'), min over t'' in [t, t') of phi(t''))
        r = -kInf;
        for (std::size_t j = 0; j < n; ++j) {
          if (!in_future_window(trace, i, j, f.interval)) continue;
          double inner = kInf;
          for (std::size_t k = i; k < j; ++k) inner = c[0][k] < inner ? c[0][k] : inner;
          const double term = c[1][j] < inner ? c[1][j] : inner;
          r = term > r ? term : r;
        }
        break;
      case FormulaOp::kSince:
        // max over t' in [t-b, t-a] of min(psi(t'), min over t'' in (t', t] of phi(t''))
        r = -kInf;
        for (std::size_t j = 0; j < n; ++j) {
          if (!in_past_window(trace, i, j, f.interval)) continue;
          double inner = kInf;
          for (std::size_t k = j + 1; k <= i; ++k) inner = c[0][k] < inner ? c[0][k] : inner;
          const double term = c[1][j] < inner ? c[1][j] : inner;
          r = term > r ? term : r;
        }
        break;
    }
    out[i] = r;
  }
  return out;
}

}  // namespace cbfstl::stl::testing
