#include "cbfstl/stl/formula.hpp"

#include <algorithm>
#include <cmath>

#include "stl/number_format.hpp"
#include "stl/text.hpp"

namespace cbfstl::stl {

bool is_temporal(FormulaOp op) noexcept {
  switch (op) {
    case FormulaOp::kAlways:
    case FormulaOp::kEventually:
    case FormulaOp::kUntil:
    case FormulaOp::kHistorically:
    case FormulaOp::kOnce:
    case FormulaOp::kSince:
      return true;
    default:
      return false;
  }
}

bool is_past(FormulaOp op) noexcept {
  return op == FormulaOp::kHistorically || op == FormulaOp::kOnce || op == FormulaOp::kSince;
}

double future_horizon(const Formula& f) noexcept {
  double children = 0.0;
  for (const auto& c : f.children) children = std::max(children, future_horizon(c));
  switch (f.op) {
    case FormulaOp::kAlways:
    case FormulaOp::kEventually:
    case FormulaOp::kUntil:
      return f.interval.upper + children;
    case FormulaOp::kHistorically:
    case FormulaOp::kOnce:
      // The window ends at t - a: a child's future reach beyond a is what remains.
      return std::max(0.0, children - f.interval.lower);
    case FormulaOp::kSince:
      return std::max(future_horizon(f.children[0]),
                      std::max(0.0, future_horizon(f.children[1]) - f.interval.lower));
    default:
      return children;
  }
}

namespace {

const char* comparison_text(Comparison c) {
  switch (c) {
    case Comparison::kLess:
      return "<";
    case Comparison::kLessEqual:
      return "<=";
    case Comparison::kGreater:
      return ">";
    case Comparison::kGreaterEqual:
      return ">=";
    case Comparison::kEqual:
      return "==";
    case Comparison::kNotEqual:
      return "!==";
  }
  return "?";
}

std::string interval_text(const TimeInterval& i) {
  if (i.lower == 0.0 && !i.bounded()) return "";
  return internal::concat(
      {"[", internal::format_literal(i.lower), ", ", internal::format_literal(i.upper), "]"});
}

std::string nary(const Formula& f, const char* op) {
  std::string s = "(";
  for (std::size_t i = 0; i < f.children.size(); ++i) {
    if (i > 0) s += internal::concat({" ", op, " "});
    s += to_string(f.children[i]);
  }
  s += ')';
  return s;
}

}  // namespace

std::string to_string(const Formula& f) {
  const auto unary = [&](const char* op) {
    return internal::concat(
        {"(", op, interval_text(f.interval), " ", to_string(f.children[0]), ")"});
  };
  const auto binary = [&](const char* op) {
    return internal::concat({"(", to_string(f.children[0]), " ", op, interval_text(f.interval), " ",
                             to_string(f.children[1]), ")"});
  };
  switch (f.op) {
    case FormulaOp::kTrue:
      return "true";
    case FormulaOp::kFalse:
      return "false";
    case FormulaOp::kValue:
      return to_string(f.operands[0]);
    case FormulaOp::kCompare:
      return internal::concat({"(", to_string(f.operands[0]), " ", comparison_text(f.comparison),
                               " ", to_string(f.operands[1]), ")"});
    case FormulaOp::kNot:
      return internal::concat({"(not ", to_string(f.children[0]), ")"});
    case FormulaOp::kAnd:
      return nary(f, "and");
    case FormulaOp::kOr:
      return nary(f, "or");
    case FormulaOp::kImplies:
      return internal::concat(
          {"(", to_string(f.children[0]), " implies ", to_string(f.children[1]), ")"});
    case FormulaOp::kAlways:
      return unary("always");
    case FormulaOp::kEventually:
      return unary("eventually");
    case FormulaOp::kUntil:
      return binary("until");
    case FormulaOp::kHistorically:
      return unary("historically");
    case FormulaOp::kOnce:
      return unary("once");
    case FormulaOp::kSince:
      return binary("since");
  }
  return "?";
}

bool same_structure(const Formula& a, const Formula& b) noexcept {
  if (a.op != b.op || a.children.size() != b.children.size() ||
      a.operands.size() != b.operands.size()) {
    return false;
  }
  if (a.op == FormulaOp::kCompare && a.comparison != b.comparison) return false;
  if (is_temporal(a.op) &&
      (a.interval.lower != b.interval.lower || a.interval.upper != b.interval.upper)) {
    return false;
  }
  for (std::size_t i = 0; i < a.operands.size(); ++i) {
    if (!same_structure(a.operands[i], b.operands[i])) return false;
  }
  for (std::size_t i = 0; i < a.children.size(); ++i) {
    if (!same_structure(a.children[i], b.children[i])) return false;
  }
  return true;
}

std::vector<const Formula*> top_level_conjuncts(const Formula& f) {
  std::vector<const Formula*> out;
  if (f.op == FormulaOp::kAnd) {
    for (const auto& c : f.children) out.push_back(&c);
  } else {
    out.push_back(&f);
  }
  return out;
}

}  // namespace cbfstl::stl
