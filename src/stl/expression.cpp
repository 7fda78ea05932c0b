#include "cbfstl/stl/expression.hpp"

#include <cmath>
#include <limits>

#include "stl/number_format.hpp"
#include "stl/text.hpp"

namespace cbfstl::stl {

Expression Expression::constant(double v, SourceRange where) {
  Expression e;
  e.op = ExprOp::kConstant;
  e.value = v;
  e.where = where;
  return e;
}

Expression Expression::signal(std::string column_name, SourceRange where) {
  Expression e;
  e.op = ExprOp::kSignal;
  e.name = std::move(column_name);
  e.where = where;
  return e;
}

Expression Expression::unary(ExprOp op, Expression a, SourceRange where) {
  Expression e;
  e.op = op;
  e.args.push_back(std::move(a));
  e.where = where;
  return e;
}

Expression Expression::binary(ExprOp op, Expression a, Expression b, SourceRange where) {
  Expression e;
  e.op = op;
  e.args.push_back(std::move(a));
  e.args.push_back(std::move(b));
  e.where = where;
  return e;
}

double evaluate(const Expression& e, std::span<const double> sample) noexcept {
  switch (e.op) {
    case ExprOp::kConstant:
      return e.value;
    case ExprOp::kSignal:
      return e.column >= 0 && static_cast<std::size_t>(e.column) < sample.size()
                 ? sample[static_cast<std::size_t>(e.column)]
                 : std::numeric_limits<double>::quiet_NaN();
    case ExprOp::kNegate:
      return -evaluate(e.args[0], sample);
    case ExprOp::kAdd:
      return evaluate(e.args[0], sample) + evaluate(e.args[1], sample);
    case ExprOp::kSubtract:
      return evaluate(e.args[0], sample) - evaluate(e.args[1], sample);
    case ExprOp::kMultiply:
      return evaluate(e.args[0], sample) * evaluate(e.args[1], sample);
    case ExprOp::kDivide:
      return evaluate(e.args[0], sample) / evaluate(e.args[1], sample);
    case ExprOp::kAbs:
      return std::abs(evaluate(e.args[0], sample));
    case ExprOp::kSqrt:
      return std::sqrt(evaluate(e.args[0], sample));
    case ExprOp::kMin:
    case ExprOp::kMax: {
      double r = evaluate(e.args[0], sample);
      for (std::size_t i = 1; i < e.args.size(); ++i) {
        const double v = evaluate(e.args[i], sample);
        // NaN propagates, so the result does not depend on the argument order.
        if (std::isnan(v) || std::isnan(r)) return std::numeric_limits<double>::quiet_NaN();
        r = e.op == ExprOp::kMin ? std::min(r, v) : std::max(r, v);
      }
      return r;
    }
    case ExprOp::kNorm: {
      double sum = 0.0;
      for (const auto& arg : e.args) {
        const double v = evaluate(arg, sample);
        sum += v * v;
      }
      return std::sqrt(sum);
    }
    case ExprOp::kRegion:
      return signed_distance(
          *e.region, Eigen::Vector2d(evaluate(e.args[0], sample), evaluate(e.args[1], sample)));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

std::string call(const char* name, const std::vector<Expression>& args) {
  std::string s = name;
  s += '(';
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i > 0) s += ", ";
    s += to_string(args[i]);
  }
  s += ')';
  return s;
}

}  // namespace

std::string to_string(const Expression& e) {
  const auto infix = [&](const char* op) {
    return internal::concat({"(", to_string(e.args[0]), " ", op, " ", to_string(e.args[1]), ")"});
  };
  switch (e.op) {
    case ExprOp::kConstant:
      return internal::format_literal(e.value);
    case ExprOp::kSignal:
      return e.name;
    case ExprOp::kNegate:
      // `(-(2))`: a bare `-2` would read back as the constant -2.
      return e.args[0].op == ExprOp::kConstant
                 ? internal::concat({"(-(", to_string(e.args[0]), "))"})
                 : internal::concat({"(-", to_string(e.args[0]), ")"});
    case ExprOp::kAdd:
      return infix("+");
    case ExprOp::kSubtract:
      return infix("-");
    case ExprOp::kMultiply:
      return infix("*");
    case ExprOp::kDivide:
      return infix("/");
    case ExprOp::kAbs:
      return call("abs", e.args);
    case ExprOp::kSqrt:
      return call("sqrt", e.args);
    case ExprOp::kMin:
      return call("min", e.args);
    case ExprOp::kMax:
      return call("max", e.args);
    case ExprOp::kNorm:
      return call("norm", e.args);
    case ExprOp::kRegion:
      return internal::concat(
          {"in(", to_string(e.args[0]), ", ", to_string(e.args[1]), ", ", e.name, ")"});
  }
  return "?";
}

bool same_structure(const Expression& a, const Expression& b) noexcept {
  if (a.op != b.op || a.args.size() != b.args.size()) return false;
  if (a.op == ExprOp::kConstant &&
      !(a.value == b.value || (a.value != a.value && b.value != b.value))) {
    return false;
  }
  if ((a.op == ExprOp::kSignal || a.op == ExprOp::kRegion) && a.name != b.name) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (!same_structure(a.args[i], b.args[i])) return false;
  }
  return true;
}

}  // namespace cbfstl::stl
