#pragma once
/// \file
/// STL formulas (method.md section 2): predicates from comparisons, bare numeric values as
/// formulas, boolean connectives and bounded or unbounded future and past temporal
/// operators. Value-semantic tree; every node keeps its source range.

#include <limits>
#include <string>
#include <vector>

#include "cbfstl/stl/expression.hpp"
#include "cbfstl/stl/source_range.hpp"

namespace cbfstl::stl {

enum class FormulaOp {
  kTrue,          ///< robustness +inf
  kFalse,         ///< robustness -inf
  kValue,         ///< operands[0] used as a formula: robustness = its value (RTAMT's rule)
  kCompare,       ///< operands[0] `comparison` operands[1]
  kNot,           ///< children[0]
  kAnd,           ///< children (>= 2), min
  kOr,            ///< children (>= 2), max
  kImplies,       ///< children[0] -> children[1]
  kAlways,        ///< G interval children[0]
  kEventually,    ///< F interval children[0]
  kUntil,         ///< children[0] U interval children[1]
  kHistorically,  ///< H interval children[0]
  kOnce,          ///< O interval children[0]
  kSince,         ///< children[0] S interval children[1]
};

enum class Comparison { kLess, kLessEqual, kGreater, kGreaterEqual, kEqual, kNotEqual };

/// A closed time window [lower, upper] relative to the current time [s]; upper = +inf for
/// the unbounded operators.
struct TimeInterval {
  double lower = 0.0;                                      ///< a [s], >= 0, finite
  double upper = std::numeric_limits<double>::infinity();  ///< b [s], >= a
  [[nodiscard]] bool bounded() const noexcept {
    return upper != std::numeric_limits<double>::infinity();
  }
};

struct Formula {
  FormulaOp op = FormulaOp::kTrue;
  Comparison comparison = Comparison::kGreater;  ///< kCompare
  std::vector<Expression> operands;              ///< kValue: 1, kCompare: 2
  std::vector<Formula> children;                 ///< see FormulaOp
  TimeInterval interval;                         ///< temporal operators
  SourceRange where;
};

/// True for G, F, U, H, O, S.
[[nodiscard]] bool is_temporal(FormulaOp op) noexcept;
/// True for H, O, S.
[[nodiscard]] bool is_past(FormulaOp op) noexcept;

/// How far into the future [s] the robustness at t depends on the trace: an online monitor
/// can answer for time t once it has seen a sample later than t + horizon. +inf when an
/// unbounded future operator is involved.
[[nodiscard]] double future_horizon(const Formula& f) noexcept;

/// Fully parenthesised text that parses back to a structurally equal formula.
[[nodiscard]] std::string to_string(const Formula& f);

/// Structural equality (ignores source ranges and bound columns).
[[nodiscard]] bool same_structure(const Formula& a, const Formula& b) noexcept;

/// The top-level conjuncts of f (f itself unless it is an `and`).
[[nodiscard]] std::vector<const Formula*> top_level_conjuncts(const Formula& f);

}  // namespace cbfstl::stl
