#include "support/stl_random.hpp"

#include <limits>

namespace cbfstl::stl::testing {
namespace {

int pick(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

Expression random_expression(std::mt19937& rng, int depth) {
  const int kind = pick(rng, 0, depth > 0 ? 9 : 2);
  const char* names[] = {"x", "y", "z"};
  switch (kind) {
    case 0:
    case 1:
      return Expression::signal(names[pick(rng, 0, 2)]);
    case 2:
      return Expression::constant(0.5 * pick(rng, -6, 6));
    case 3:
      return Expression::binary(ExprOp::kAdd, random_expression(rng, depth - 1),
                                random_expression(rng, depth - 1));
    case 4:
      return Expression::binary(ExprOp::kSubtract, random_expression(rng, depth - 1),
                                random_expression(rng, depth - 1));
    case 5:
      return Expression::binary(ExprOp::kMultiply, random_expression(rng, depth - 1),
                                random_expression(rng, depth - 1));
    case 6:
      return Expression::unary(ExprOp::kAbs, random_expression(rng, depth - 1));
    case 7:
      return Expression::unary(ExprOp::kNegate, random_expression(rng, depth - 1));
    case 8: {
      Expression e;
      e.op = pick(rng, 0, 1) ? ExprOp::kMin : ExprOp::kMax;
      e.args.push_back(random_expression(rng, depth - 1));
      e.args.push_back(random_expression(rng, depth - 1));
      return e;
    }
    default:
      return Expression::binary(ExprOp::kDivide, random_expression(rng, depth - 1),
                                random_expression(rng, depth - 1));
  }
}

TimeInterval random_interval(std::mt19937& rng) {
  TimeInterval i;
  i.lower = 0.25 * pick(rng, 0, 8);
  if (pick(rng, 0, 5) == 0) {
    i.lower = pick(rng, 0, 2) == 0 ? 0.0 : i.lower;
    i.upper = std::numeric_limits<double>::infinity();
  } else {
    i.upper = i.lower + 0.25 * pick(rng, 0, 8);
  }
  return i;
}

}  // namespace

Formula random_formula(std::mt19937& rng, int depth) {
  Formula f;
  const int kind = pick(rng, 0, depth > 0 ? 15 : 3);
  switch (kind) {
    case 0:
    case 1: {
      f.op = FormulaOp::kCompare;
      f.comparison = static_cast<Comparison>(pick(rng, 0, 5));
      f.operands.push_back(random_expression(rng, 1));
      f.operands.push_back(random_expression(rng, 1));
      return f;
    }
    case 2:
      f.op = FormulaOp::kValue;
      f.operands.push_back(random_expression(rng, 1));
      return f;
    case 3:
      f.op = pick(rng, 0, 3) == 0 ? FormulaOp::kFalse : FormulaOp::kTrue;
      if (pick(rng, 0, 2) != 0) {  // keep constants rare
        f.op = FormulaOp::kCompare;
        f.operands.push_back(Expression::signal("x"));
        f.operands.push_back(Expression::constant(0.5 * pick(rng, -4, 4)));
      }
      return f;
    case 4:
      f.op = FormulaOp::kNot;
      break;
    case 5:
      f.op = FormulaOp::kAnd;
      break;
    case 6:
      f.op = FormulaOp::kOr;
      break;
    case 7:
      f.op = FormulaOp::kImplies;
      break;
    case 8:
      f.op = FormulaOp::kAlways;
      break;
    case 9:
      f.op = FormulaOp::kEventually;
      break;
    case 10:
    case 11:
      f.op = FormulaOp::kUntil;
      break;
    case 12:
      f.op = FormulaOp::kHistorically;
      break;
    case 13:
      f.op = FormulaOp::kOnce;
      break;
    default:
      f.op = FormulaOp::kSince;
      break;
  }
  int arity = 1;
  if (f.op == FormulaOp::kAnd || f.op == FormulaOp::kOr) arity = pick(rng, 2, 3);
  if (f.op == FormulaOp::kImplies || f.op == FormulaOp::kUntil || f.op == FormulaOp::kSince) {
    arity = 2;
  }
  for (int k = 0; k < arity; ++k) f.children.push_back(random_formula(rng, depth - 1));
  if (is_temporal(f.op)) f.interval = random_interval(rng);
  return f;
}

Trace random_trace(std::mt19937& rng, int max_samples) {
  const int n = pick(rng, 1, max_samples);
  const bool grid = pick(rng, 0, 1) == 0;
  std::vector<double> times;
  double t = grid ? 0.25 * pick(rng, 0, 4) : std::uniform_real_distribution<double>(0, 1)(rng);
  for (int i = 0; i < n; ++i) {
    times.push_back(t);
    t += grid ? 0.25 * pick(rng, 1, 3) : std::uniform_real_distribution<double>(0.05, 0.8)(rng);
  }
  std::vector<std::vector<double>> columns(3);
  for (auto& column : columns) {
    for (int i = 0; i < n; ++i) {
      const int style = pick(rng, 0, 30);
      double v = 0.5 * pick(rng, -6, 6);  // frequent ties
      if (style == 0) v = std::numeric_limits<double>::infinity();
      if (style == 1) v = -std::numeric_limits<double>::infinity();
      if (style > 20) v = std::uniform_real_distribution<double>(-3, 3)(rng);
      column.push_back(v);
    }
  }
  return Trace({"x", "y", "z"}, std::move(times), std::move(columns));
}

}  // namespace cbfstl::stl::testing
