#pragma once
// A numeric expression compiled into a flat tape for the barrier: nodes in postorder with
// preallocated value and gradient slots, evaluated by forward-mode differentiation without
// allocation. Variables: robot x, y, theta and user x, y.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "cbfstl/stl/expression.hpp"
#include "cbfstl/stl/source_range.hpp"

namespace cbfstl::stl::internal {

enum Variable : int { kRobotX = 0, kRobotY, kRobotTheta, kUserX, kUserY, kNumVariables };
using Gradient = std::array<double, kNumVariables>;

/// The trace column a variable reads, e.g. "robot.x".
[[nodiscard]] const char* variable_name(int v) noexcept;

/// Thrown by Tape::append for an expression the barrier cannot differentiate.
class TapeError : public std::runtime_error {
 public:
  TapeError(const SourceRange& where, const std::string& message)
      : std::runtime_error(message), where_(where) {}
  [[nodiscard]] const SourceRange& where() const noexcept { return where_; }

 private:
  SourceRange where_;
};

enum class TapeOp : std::uint8_t {
  kVariable,  // vars[a]
  kConstant,  // offset
  kAffine,    // scale * a + offset (negation, operations with a constant operand)
  kAdd,
  kSubtract,
  kMultiply,
  kDivide,
  kAbs,
  kSqrt,
  kMin,     // over args[first .. first + count)
  kMax,     // idem
  kNorm,    // idem
  kRegion,  // signed distance of (a, b) to regions_[region]
};

struct TapeNode {
  TapeOp op = TapeOp::kConstant;
  int a = -1;
  int b = -1;
  int first = 0;  // n-ary operands in args_
  int count = 0;
  int region = -1;
  double scale = 1.0;
  double offset = 0.0;
};

class Tape {
 public:
  /// Appends the nodes of e (constant subtrees folded) and returns the index of its root.
  /// Throws TapeError for a signal outside the robot/user position and heading.
  int append(const Expression& e);

  /// Evaluates nodes [begin, end) in order; vars = [robot x, y, theta, user x, y].
  void evaluate(const double* vars, int begin, int end) noexcept;

  [[nodiscard]] int size() const noexcept { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] double value(int node) const noexcept { return values_[node]; }
  [[nodiscard]] const Gradient& gradient(int node) const noexcept { return gradients_[node]; }
  /// Bit v set iff node depends on variable v.
  [[nodiscard]] unsigned dependencies(int node) const noexcept { return masks_[node]; }

 private:
  struct Ref {
    bool constant = false;
    double value = 0.0;
    int node = -1;
  };

  Ref build(const Expression& e);
  int materialize(const Ref& r);
  int push(const TapeNode& n, unsigned mask);
  Ref affine(const Ref& r, double scale, double offset);
  void evaluate_region(const TapeNode& n, double& value, Gradient& gradient) const noexcept;

  std::vector<TapeNode> nodes_;
  std::vector<int> args_;
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<std::array<int, 2>> regions_;  // [first vertex, count]
  std::vector<double> values_;
  std::vector<Gradient> gradients_;
  std::vector<unsigned> masks_;
};

}  // namespace cbfstl::stl::internal
