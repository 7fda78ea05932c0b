#include "stl/barrier_tape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cbfstl/stl/vocabulary.hpp"

namespace cbfstl::stl::internal {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kVariableNames[kNumVariables] = {"robot.x", "robot.y", "robot.theta",
                                                       "user.x", "user.y"};

int variable_of(const std::string& name) {
  for (int v = 0; v < kNumVariables; ++v) {
    if (name == kVariableNames[v]) return v;
  }
  return -1;
}

void scale_into(Gradient& out, const Gradient& g, double s) noexcept {
  for (int v = 0; v < kNumVariables; ++v) out[v] = s * g[v];
}

double fold(ExprOp op, const std::vector<double>& a) {
  switch (op) {
    case ExprOp::kNegate:
      return -a[0];
    case ExprOp::kAdd:
      return a[0] + a[1];
    case ExprOp::kSubtract:
      return a[0] - a[1];
    case ExprOp::kMultiply:
      return a[0] * a[1];
    case ExprOp::kDivide:
      return a[0] / a[1];
    case ExprOp::kAbs:
      return std::abs(a[0]);
    case ExprOp::kSqrt:
      return std::sqrt(a[0]);
    case ExprOp::kMin:
    case ExprOp::kMax: {
      double r = a[0];
      for (double v : a) {
        if (std::isnan(v) || std::isnan(r)) return kNaN;
        r = op == ExprOp::kMin ? std::min(r, v) : std::max(r, v);
      }
      return r;
    }
    case ExprOp::kNorm: {
      double s = 0.0;
      for (double v : a) s += v * v;
      return std::sqrt(s);
    }
    default:
      return kNaN;
  }
}

}  // namespace

const char* variable_name(int v) noexcept {
  return v >= 0 && v < kNumVariables ? kVariableNames[v] : "?";
}

int Tape::push(const TapeNode& n, unsigned mask) {
  nodes_.push_back(n);
  values_.push_back(0.0);
  gradients_.push_back(Gradient{});
  masks_.push_back(mask);
  return static_cast<int>(nodes_.size()) - 1;
}

int Tape::materialize(const Ref& r) {
  if (!r.constant) return r.node;
  TapeNode n;
  n.op = TapeOp::kConstant;
  n.offset = r.value;
  return push(n, 0u);
}

Tape::Ref Tape::affine(const Ref& r, double scale, double offset) {
  if (r.constant) return {true, scale * r.value + offset, -1};
  const TapeNode& inner = nodes_[r.node];
  if (inner.op == TapeOp::kAffine && r.node == size() - 1) {
    // Merge into the node just emitted: s2 (s1 a + o1) + o2.
    TapeNode& last = nodes_.back();
    last.scale *= scale;
    last.offset = scale * last.offset + offset;
    return r;
  }
  TapeNode n;
  n.op = TapeOp::kAffine;
  n.a = r.node;
  n.scale = scale;
  n.offset = offset;
  return {false, 0.0, push(n, masks_[r.node])};
}

int Tape::append(const Expression& e) { return materialize(build(e)); }

Tape::Ref Tape::build(const Expression& e) {
  switch (e.op) {
    case ExprOp::kConstant:
      return {true, e.value, -1};
    case ExprOp::kSignal: {
      const int v = variable_of(e.name);
      if (v < 0) {
        throw TapeError(e.where,
                        "signal '" + e.name +
                            "' is not part of the state the barrier can differentiate (robot.x, "
                            "robot.y, robot.theta, user.x, user.y)");
      }
      TapeNode n;
      n.op = TapeOp::kVariable;
      n.a = v;
      return {false, 0.0, push(n, 1u << v)};
    }
    default:
      break;
  }
  std::vector<Ref> refs;
  refs.reserve(e.args.size());
  bool all_constant = true;
  for (const Expression& arg : e.args) {
    refs.push_back(build(arg));
    all_constant = all_constant && refs.back().constant;
  }
  if (all_constant && e.op != ExprOp::kRegion) {
    std::vector<double> values;
    for (const Ref& r : refs) values.push_back(r.value);
    return {true, fold(e.op, values), -1};
  }
  const auto binary = [&](TapeOp op) {
    TapeNode n;
    n.op = op;
    n.a = materialize(refs[0]);
    n.b = materialize(refs[1]);
    return Ref{false, 0.0, push(n, masks_[n.a] | masks_[n.b])};
  };
  switch (e.op) {
    case ExprOp::kNegate:
      return affine(refs[0], -1.0, 0.0);
    case ExprOp::kAdd:
      if (refs[0].constant) return affine(refs[1], 1.0, refs[0].value);
      if (refs[1].constant) return affine(refs[0], 1.0, refs[1].value);
      return binary(TapeOp::kAdd);
    case ExprOp::kSubtract:
      if (refs[0].constant) return affine(refs[1], -1.0, refs[0].value);
      if (refs[1].constant) return affine(refs[0], 1.0, -refs[1].value);
      return binary(TapeOp::kSubtract);
    case ExprOp::kMultiply:
      if (refs[0].constant) return affine(refs[1], refs[0].value, 0.0);
      if (refs[1].constant) return affine(refs[0], refs[1].value, 0.0);
      return binary(TapeOp::kMultiply);
    case ExprOp::kDivide:
      if (refs[1].constant) return affine(refs[0], 1.0 / refs[1].value, 0.0);
      return binary(TapeOp::kDivide);
    case ExprOp::kAbs:
    case ExprOp::kSqrt: {
      TapeNode n;
      n.op = e.op == ExprOp::kAbs ? TapeOp::kAbs : TapeOp::kSqrt;
      n.a = refs[0].node;
      return {false, 0.0, push(n, masks_[n.a])};
    }
    case ExprOp::kMin:
    case ExprOp::kMax:
    case ExprOp::kNorm: {
      TapeNode n;
      n.op = e.op == ExprOp::kMin   ? TapeOp::kMin
             : e.op == ExprOp::kMax ? TapeOp::kMax
                                    : TapeOp::kNorm;
      unsigned mask = 0u;
      std::vector<int> operands;
      for (const Ref& r : refs) {
        operands.push_back(materialize(r));
        mask |= masks_[operands.back()];
      }
      n.first = static_cast<int>(args_.size());
      n.count = static_cast<int>(operands.size());
      args_.insert(args_.end(), operands.begin(), operands.end());
      return {false, 0.0, push(n, mask)};
    }
    case ExprOp::kRegion: {
      if (refs[0].constant && refs[1].constant) {
        return {true, signed_distance(*e.region, Eigen::Vector2d(refs[0].value, refs[1].value)),
                -1};
      }
      TapeNode n;
      n.op = TapeOp::kRegion;
      n.a = materialize(refs[0]);
      n.b = materialize(refs[1]);
      n.region = static_cast<int>(regions_.size());
      regions_.push_back(
          {static_cast<int>(vertices_.size()), static_cast<int>(e.region->vertices.size())});
      vertices_.insert(vertices_.end(), e.region->vertices.begin(), e.region->vertices.end());
      return {false, 0.0, push(n, masks_[n.a] | masks_[n.b])};
    }
    default:
      break;
  }
  throw TapeError(e.where, "unsupported expression");
}

void Tape::evaluate_region(const TapeNode& n, double& value, Gradient& gradient) const noexcept {
  const Eigen::Vector2d p(values_[n.a], values_[n.b]);
  const auto [first, count] = regions_[n.region];
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d closest = p;
  bool inside = false;
  for (int i = 0, j = count - 1; i < count; j = i++) {
    const Eigen::Vector2d& a = vertices_[first + j];
    const Eigen::Vector2d& b = vertices_[first + i];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d c = a + s * ab;
    const double d = (p - c).norm();
    if (d < best) {
      best = d;
      closest = c;
    }
    if ((b.y() > p.y()) != (a.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  const double sign = inside ? 1.0 : -1.0;
  value = sign * best;
  // d/dp |p - c| = (p - c)^T / |p - c| (c moves along the edge, orthogonally to p - c). On
  // the boundary itself the distance has no gradient; 0 is used there.
  Eigen::Vector2d dp = Eigen::Vector2d::Zero();
  if (best > 0.0) dp = sign * (p - closest) / best;
  const Gradient& ga = gradients_[n.a];
  const Gradient& gb = gradients_[n.b];
  for (int v = 0; v < kNumVariables; ++v) gradient[v] = dp.x() * ga[v] + dp.y() * gb[v];
}

void Tape::evaluate(const double* vars, int begin, int end) noexcept {
  for (int k = begin; k < end; ++k) {
    const TapeNode& n = nodes_[k];
    double& value = values_[k];
    Gradient& g = gradients_[k];
    switch (n.op) {
      case TapeOp::kVariable:
        value = vars[n.a];
        g.fill(0.0);
        g[n.a] = 1.0;
        break;
      case TapeOp::kConstant:
        value = n.offset;
        g.fill(0.0);
        break;
      case TapeOp::kAffine:
        value = n.scale * values_[n.a] + n.offset;
        scale_into(g, gradients_[n.a], n.scale);
        break;
      case TapeOp::kAdd:
      case TapeOp::kSubtract: {
        const double s = n.op == TapeOp::kAdd ? 1.0 : -1.0;
        value = values_[n.a] + s * values_[n.b];
        for (int v = 0; v < kNumVariables; ++v) g[v] = gradients_[n.a][v] + s * gradients_[n.b][v];
        break;
      }
      case TapeOp::kMultiply: {
        const double a = values_[n.a];
        const double b = values_[n.b];
        value = a * b;
        for (int v = 0; v < kNumVariables; ++v)
          g[v] = b * gradients_[n.a][v] + a * gradients_[n.b][v];
        break;
      }
      case TapeOp::kDivide: {
        const double b = values_[n.b];
        value = values_[n.a] / b;
        for (int v = 0; v < kNumVariables; ++v) {
          g[v] = (gradients_[n.a][v] - value * gradients_[n.b][v]) / b;
        }
        break;
      }
      case TapeOp::kAbs: {
        const double a = values_[n.a];
        value = std::abs(a);
        // Subgradient 0 at a = 0.
        scale_into(g, gradients_[n.a], a > 0.0 ? 1.0 : a < 0.0 ? -1.0 : 0.0);
        break;
      }
      case TapeOp::kSqrt:
        value = std::sqrt(values_[n.a]);
        // The slope is unbounded at 0; 0 is used there (like the norm's subgradient).
        scale_into(g, gradients_[n.a], value > 0.0 ? 0.5 / value : 0.0);
        break;
      case TapeOp::kMin:
      case TapeOp::kMax: {
        int pick = args_[n.first];
        bool nan = false;
        for (int i = 0; i < n.count; ++i) {
          const int arg = args_[n.first + i];
          const double v = values_[arg];
          nan = nan || std::isnan(v);
          if (n.op == TapeOp::kMin ? v < values_[pick] : v > values_[pick]) pick = arg;
        }
        value = nan ? kNaN : values_[pick];
        g = gradients_[pick];
        break;
      }
      case TapeOp::kNorm: {
        double sum = 0.0;
        for (int i = 0; i < n.count; ++i) {
          const double v = values_[args_[n.first + i]];
          sum += v * v;
        }
        value = std::sqrt(sum);
        g.fill(0.0);
        // Subgradient 0 at the origin, where the norm has no gradient.
        if (value > 0.0) {
          for (int i = 0; i < n.count; ++i) {
            const int arg = args_[n.first + i];
            const double s = values_[arg] / value;
            for (int v = 0; v < kNumVariables; ++v) g[v] += s * gradients_[arg][v];
          }
        }
        break;
      }
      case TapeOp::kRegion:
        evaluate_region(n, value, g);
        break;
    }
  }
}

}  // namespace cbfstl::stl::internal
