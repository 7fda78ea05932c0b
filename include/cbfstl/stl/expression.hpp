#pragma once
/// \file
/// Numeric expressions of the specification language: constants, trace signals, arithmetic
/// and functions. A plain tree with value semantics, so that a later pass (the barrier
/// compiler) can walk it and differentiate it: every operator is a named node with its
/// operands in `args`.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/stl/source_range.hpp"
#include "cbfstl/stl/vocabulary.hpp"

namespace cbfstl::stl {

enum class ExprOp {
  kConstant,  ///< `value`
  kSignal,    ///< trace column `name` (`column` once bound, -1 before)
  kNegate,    ///< -args[0]
  kAdd,       ///< args[0] + args[1]
  kSubtract,  ///< args[0] - args[1]
  kMultiply,  ///< args[0] * args[1]
  kDivide,    ///< args[0] / args[1]
  kAbs,       ///< |args[0]|
  kSqrt,      ///< sqrt(args[0])
  kMin,       ///< min over args (>= 1)
  kMax,       ///< max over args (>= 1)
  kNorm,      ///< Euclidean norm sqrt(sum args[i]^2) (>= 1 args)
  kRegion,    ///< signed distance of the point (args[0], args[1]) to `region`, > 0 inside
};

/// One node of a numeric expression.
struct Expression {
  ExprOp op = ExprOp::kConstant;
  double value = 0.0;                    ///< kConstant
  std::string name;                      ///< kSignal: column name; kRegion: region name
  int column = -1;                       ///< kSignal: bound column index, -1 = unbound
  std::shared_ptr<const Region> region;  ///< kRegion
  std::vector<Expression> args;
  SourceRange where;

  [[nodiscard]] static Expression constant(double v, SourceRange where = {});
  [[nodiscard]] static Expression signal(std::string column_name, SourceRange where = {});
  [[nodiscard]] static Expression unary(ExprOp op, Expression a, SourceRange where = {});
  [[nodiscard]] static Expression binary(ExprOp op, Expression a, Expression b,
                                         SourceRange where = {});
};

/// Value of a bound expression at one sample (`sample[c]` = column c). Never throws; an
/// unbound signal reads as NaN.
[[nodiscard]] double evaluate(const Expression& e, std::span<const double> sample) noexcept;

/// Fully parenthesised text that parses back to the same tree.
[[nodiscard]] std::string to_string(const Expression& e);

/// Structural equality (ignores source ranges and bound columns).
[[nodiscard]] bool same_structure(const Expression& a, const Expression& b) noexcept;

}  // namespace cbfstl::stl
