#include "stl/barrier_compile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "common/number_format.hpp"
#include "stl/text.hpp"

namespace cbfstl::stl::internal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Longest sub-formula text quoted in a message; longer texts are cut with "...".
constexpr std::size_t kMaxQuotedText = 60;
/// Grid points per side when estimating a region's largest signed distance.
constexpr int kRegionGrid = 41;

const char* kMonitorStillChecks =
    " cannot be compiled into a barrier (the monitor still checks it)";

struct Interval {
  double lo = -kInf;
  double hi = kInf;
};

Interval sanitize(Interval i) {
  if (std::isnan(i.lo)) i.lo = -kInf;
  if (std::isnan(i.hi)) i.hi = kInf;
  return i;
}

Interval product(const Interval& a, const Interval& b) {
  const auto mul = [](double x, double y) {
    // 0 * inf: the bound is reached by a finite factor, so 0.
    return x == 0.0 || y == 0.0 ? 0.0 : x * y;
  };
  const double c[4] = {mul(a.lo, b.lo), mul(a.lo, b.hi), mul(a.hi, b.lo), mul(a.hi, b.hi)};
  return sanitize({*std::min_element(c, c + 4), *std::max_element(c, c + 4)});
}

// The largest signed distance inside a region, estimated on a grid over its bounding box
// (a lower estimate of the inscribed radius, exact for the rectangles of corridors).
double region_depth(const Region& region) {
  Eigen::Vector2d lo = region.vertices.front();
  Eigen::Vector2d hi = lo;
  for (const auto& v : region.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  double best = -kInf;
  for (int i = 0; i < kRegionGrid; ++i) {
    for (int j = 0; j < kRegionGrid; ++j) {
      const Eigen::Vector2d p(lo.x() + (hi.x() - lo.x()) * i / (kRegionGrid - 1),
                              lo.y() + (hi.y() - lo.y()) * j / (kRegionGrid - 1));
      best = std::max(best, signed_distance(region, p));
    }
  }
  return best;
}

// Interval arithmetic over the expression with every signal unbounded.
Interval bounds(const Expression& e) {
  std::vector<Interval> a;
  for (const auto& arg : e.args) a.push_back(bounds(arg));
  switch (e.op) {
    case ExprOp::kConstant:
      return {e.value, e.value};
    case ExprOp::kSignal:
      return {};
    case ExprOp::kNegate:
      return {-a[0].hi, -a[0].lo};
    case ExprOp::kAdd:
      return sanitize({a[0].lo + a[1].lo, a[0].hi + a[1].hi});
    case ExprOp::kSubtract:
      return sanitize({a[0].lo - a[1].hi, a[0].hi - a[1].lo});
    case ExprOp::kMultiply:
      return product(a[0], a[1]);
    case ExprOp::kDivide:
      if (a[1].lo <= 0.0 && a[1].hi >= 0.0) return {};
      return product(a[0], {1.0 / a[1].hi, 1.0 / a[1].lo});
    case ExprOp::kAbs: {
      const double lo = a[0].lo >= 0.0 ? a[0].lo : a[0].hi <= 0.0 ? -a[0].hi : 0.0;
      return {lo, std::max(std::abs(a[0].lo), std::abs(a[0].hi))};
    }
    case ExprOp::kSqrt:
      return {std::sqrt(std::max(a[0].lo, 0.0)), std::sqrt(std::max(a[0].hi, 0.0))};
    case ExprOp::kMin:
    case ExprOp::kMax: {
      Interval r = a[0];
      for (const auto& i : a) {
        r.lo = e.op == ExprOp::kMin ? std::min(r.lo, i.lo) : std::max(r.lo, i.lo);
        r.hi = e.op == ExprOp::kMin ? std::min(r.hi, i.hi) : std::max(r.hi, i.hi);
      }
      return r;
    }
    case ExprOp::kNorm: {
      double hi = 0.0;
      for (const auto& i : a) hi += std::max(i.lo * i.lo, i.hi * i.hi);
      return {0.0, std::sqrt(hi)};
    }
    case ExprOp::kRegion:
      return {-kInf, region_depth(*e.region)};
  }
  return {};
}

class Compiler {
 public:
  Compiler(const Specification& spec, const BarrierSettings& settings)
      : spec_(spec), settings_(settings) {}

  CompiledProgram run() {
    std::vector<const Formula*> conjuncts;
    flatten(spec_.formula, conjuncts);
    for (const Formula* c : conjuncts) compile_conjunct(*c);
    if (program_.tasks.empty()) {
      fail(spec_.formula,
           "has no temporal task to enforce; a barrier needs at least one "
           "always, eventually or until over a predicate");
    }
    link_sequences();
    return std::move(program_);
  }

 private:
  [[noreturn]] void fail_at(const SourceRange& where, const std::string& quoted,
                            const std::string& why) const {
    const std::string message = concat({"'", quoted, "': ", why});
    throw BarrierCompileError(spec_.message_at(where, message), where.line + spec_.first_line - 1,
                              where.column + spec_.first_column - 1);
  }
  [[noreturn]] void fail(const Formula& f, const std::string& why) const {
    fail_at(f.where, quote(f), why);
  }

  std::string quote(const Formula& f) const {
    std::string text(spec_.text_of(f.where));
    if (text.empty()) text = to_string(f);
    if (text.size() > kMaxQuotedText) text = text.substr(0, kMaxQuotedText - 3) + "...";
    return text;
  }

  static void flatten(const Formula& f, std::vector<const Formula*>& out) {
    if (f.op == FormulaOp::kAnd) {
      for (const auto& c : f.children) flatten(c, out);
    } else {
      out.push_back(&f);
    }
  }

  void compile_conjunct(const Formula& f) {
    switch (f.op) {
      case FormulaOp::kTrue:
        return;  // no constraint
      case FormulaOp::kAnd:
        for (const auto& c : f.children) compile_conjunct(c);
        return;
      case FormulaOp::kAlways:
      case FormulaOp::kEventually: {
        if (f.op == FormulaOp::kEventually && !f.interval.bounded()) {
          fail(f,
               "an unbounded eventually has no deadline for its gamma ramp; give it a window "
               "eventually[a,b]");
        }
        const TaskKind kind =
            f.op == FormulaOp::kAlways ? TaskKind::kAlways : TaskKind::kEventually;
        add_task(f, f.children[0], kind, f.interval);
        return;
      }
      case FormulaOp::kUntil: {
        if (!f.interval.bounded()) {
          fail(f,
               "an unbounded until has no deadline for its gamma ramp; give it a window "
               "until[a,b]");
        }
        const int hold = static_cast<int>(program_.tasks.size());
        add_task(f, f.children[0], TaskKind::kUntilHold, {0.0, f.interval.upper});
        add_task(f, f.children[1], TaskKind::kUntilReach, f.interval);
        CompiledTask& h = program_.tasks[hold];
        CompiledTask& r = program_.tasks[hold + 1];
        h.info.partner = hold + 1;
        r.info.partner = hold;
        return;
      }
      case FormulaOp::kHistorically:
      case FormulaOp::kOnce:
      case FormulaOp::kSince:
        fail(f, concat({"past operators", kMonitorStillChecks}));
      case FormulaOp::kOr:
        fail(f, concat({"disjunction", kMonitorStillChecks}));
      case FormulaOp::kImplies:
        fail(f, concat({"'implies' (a disjunction)", kMonitorStillChecks}));
      case FormulaOp::kNot:
        fail(f, concat({"negation of a non-predicate", kMonitorStillChecks}));
      case FormulaOp::kFalse:
        fail(f, "'false' can never be satisfied");
      case FormulaOp::kCompare:
      case FormulaOp::kValue:
        fail(f,
             "a state formula outside any temporal operator only constrains t = 0 and"
             " cannot be compiled into a barrier; wrap it in always[a,b] or eventually[a,b]"
             " (the monitor still checks it)");
    }
  }

  // Collects the literals of psi (true | mu | not mu | psi and psi) into the task.
  void collect(const Formula& top, const Formula& f, std::vector<const Formula*>& out) const {
    switch (f.op) {
      case FormulaOp::kTrue:
        return;
      case FormulaOp::kAnd:
        for (const auto& c : f.children) collect(top, c, out);
        return;
      case FormulaOp::kCompare:
      case FormulaOp::kValue:
        out.push_back(&f);
        return;
      case FormulaOp::kNot: {
        const Formula& c = f.children[0];
        if (c.op == FormulaOp::kCompare || c.op == FormulaOp::kValue) {
          out.push_back(&f);
          return;
        }
        if (is_temporal(c.op)) break;
        fail(f, concat({"negation of a non-predicate (only 'not' of a comparison is in the "
                        "fragment)",
                        kMonitorStillChecks}));
      }
      case FormulaOp::kOr:
        fail(f, concat({"disjunction", kMonitorStillChecks}));
      case FormulaOp::kImplies:
        fail(f, concat({"'implies' (a disjunction)", kMonitorStillChecks}));
      case FormulaOp::kFalse:
        fail(f, "'false' can never be satisfied");
      default:
        break;
    }
    fail(f, concat({"nested temporal operators (inside '", quote(top), "')", kMonitorStillChecks}));
  }

  // Appends the predicate function of a literal to the tape; returns its literal and bounds.
  std::pair<Literal, double> literal(const Formula& f) {
    const bool negated = f.op == FormulaOp::kNot;
    const Formula& p = negated ? f.children[0] : f;
    double sign = negated ? -1.0 : 1.0;
    Expression h;
    if (p.op == FormulaOp::kValue) {
      h = p.operands[0];
    } else {
      switch (p.comparison) {
        case Comparison::kGreater:
        case Comparison::kGreaterEqual:
          h = Expression::binary(ExprOp::kSubtract, p.operands[0], p.operands[1], p.where);
          break;
        case Comparison::kLess:
        case Comparison::kLessEqual:
          h = Expression::binary(ExprOp::kSubtract, p.operands[1], p.operands[0], p.where);
          break;
        case Comparison::kEqual:
          fail(p,
               "'==' cannot be compiled into a barrier: equality holds only on a set without"
               " interior, so no margin r > 0 can be reached; use abs(e1 - e2) < tolerance"
               " (the monitor still checks it)");
        case Comparison::kNotEqual:
          fail(p,
               "'!==' cannot be compiled into a barrier: its robustness |e1 - e2| is not"
               " concave and has no direction at e1 = e2; use e1 > e2 or e1 < e2 (the"
               " monitor still checks it)");
      }
    }
    int node = 0;
    try {
      node = program_.tape.append(h);
    } catch (const TapeError& e) {
      fail_at(e.where(), std::string(spec_.text_of(e.where())),
              concat({e.what(), kMonitorStillChecks}));
    }
    const Interval b = bounds(h);
    return {Literal{node, sign}, sign > 0 ? b.hi : -b.lo};
  }

  void add_task(const Formula& top, const Formula& psi, TaskKind kind, TimeInterval interval) {
    std::vector<const Formula*> literals;
    collect(top, psi, literals);
    if (literals.empty()) return;  // psi = true: nothing to enforce
    CompiledTask task;
    task.info.kind = kind;
    task.info.interval = interval;
    task.info.text = std::string(spec_.text_of(top.where));
    if (task.info.text.empty()) task.info.text = to_string(top);
    task.info.where = top.where;
    task.node_begin = program_.tape.size();
    task.literal_begin = static_cast<int>(program_.literals.size());
    double rho_opt = kInf;
    unsigned mask = 0u;
    for (const Formula* l : literals) {
      const auto [lit, best] = literal(*l);
      program_.literals.push_back(lit);
      rho_opt = std::min(rho_opt, best);
      mask |= program_.tape.dependencies(lit.node);
    }
    task.node_end = program_.tape.size();
    task.literal_end = static_cast<int>(program_.literals.size());
    task.info.uses_user = (mask & ((1u << kUserX) | (1u << kUserY))) != 0u;
    task.info.hard = is_static_safety(kind, interval, mask);
    if (rho_opt == kInf) rho_opt = settings_.unbounded_rho_opt;
    if (!(rho_opt > settings_.margin)) {
      fail(
          top,
          concat({"its best robustness rho_opt = ", cbfstl::internal::format_value(rho_opt),
                  " is not above the margin r = ", cbfstl::internal::format_value(settings_.margin),
                  ", so no gamma ramp can reach r"}));
    }
    task.info.rho_opt = rho_opt;
    program_.tasks.push_back(std::move(task));
  }

  // The hard-safety rule (docs/specification.md "Hard safety tasks"): an always-task from the
  // start over the robot's position alone has a fixed set, like a wall, so a hard row can keep
  // it without ever asking the impossible of a moving reference. A later window (switched on
  // mid-run, possibly with the robot inside), the heading or the user keep it soft.
  [[nodiscard]] bool is_static_safety(TaskKind kind, const TimeInterval& interval,
                                      unsigned mask) const {
    constexpr unsigned kPosition = (1u << kRobotX) | (1u << kRobotY);
    return settings_.hard_safety == HardSafety::kAuto && kind == TaskKind::kAlways &&
           interval.lower == 0.0 && mask != 0u && (mask & ~kPosition) == 0u;
  }

  // Anytime sequences: a task whose window starts at a > 0 is activated when the task with
  // the latest end b_i <= a ends (ties: the later start, then the earlier in the text).
  // Until halves start at t = 0 (psi1 must hold from the start).
  void link_sequences() {
    auto& tasks = program_.tasks;
    const auto key = [&](int i) {
      return std::make_tuple(tasks[i].info.interval.upper, tasks[i].info.interval.lower, -i);
    };
    for (int j = 0; j < static_cast<int>(tasks.size()); ++j) {
      TaskInfo& info = tasks[j].info;
      if (info.kind == TaskKind::kUntilHold || info.kind == TaskKind::kUntilReach) continue;
      int best = -1;
      for (int i = 0; i < static_cast<int>(tasks.size()); ++i) {
        const TaskInfo& other = tasks[i].info;
        if (i == j || other.kind == TaskKind::kUntilHold || !other.interval.bounded()) continue;
        if (other.interval.upper > info.interval.lower) continue;
        if (!(key(i) < key(j))) continue;  // keeps the chain acyclic for equal windows
        if (best < 0 || key(best) < key(i)) best = i;
      }
      info.predecessor = best;
    }
  }

  const Specification& spec_;
  const BarrierSettings& settings_;
  CompiledProgram program_;
};

}  // namespace

CompiledProgram compile_program(const Specification& spec, const BarrierSettings& settings) {
  return Compiler(spec, settings).run();
}

}  // namespace cbfstl::stl::internal
