// Offline monitor: every operator on hand-computed cases (method.md section 2), including
// trace ends, empty windows, ties, +-inf and non-uniform sample times.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/parser.hpp"

namespace cbfstl::stl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// t = 0..4, x = [1, -2, 3, 0, 5], y = [-1, -3, 2, -4, 0].
Trace uniform_trace() {
  return Trace({"x", "y"}, {0, 1, 2, 3, 4}, {{1, -2, 3, 0, 5}, {-1, -3, 2, -4, 0}});
}

std::vector<double> rho(const std::string& spec, const Trace& trace = uniform_trace()) {
  return robustness_signal(parse_formula(spec), trace);
}

using V = std::vector<double>;

TEST(StlMonitor, Predicates) {
  EXPECT_EQ(rho("x > 0"), V({1, -2, 3, 0, 5}));
  EXPECT_EQ(rho("x >= 0"), V({1, -2, 3, 0, 5}));
  EXPECT_EQ(rho("x < 1"), V({0, 3, -2, 1, -4}));
  EXPECT_EQ(rho("x <= 1"), V({0, 3, -2, 1, -4}));
  EXPECT_EQ(rho("x == 3"), V({-2, -5, 0, -3, -2}));
  EXPECT_EQ(rho("x !== 3"), V({2, 5, 0, 3, 2}));
  EXPECT_EQ(rho("x + y > 2 * y"), V({2, 1, 1, 4, 5}));  // x - y
}

TEST(StlMonitor, BareSignalIsItsOwnRobustness) {
  EXPECT_EQ(rho("x"), V({1, -2, 3, 0, 5}));
  EXPECT_EQ(rho("x and y"), V({-1, -3, 2, -4, 0}));
  EXPECT_EQ(rho("-x or y"), V({-1, 2, 2, 0, 0}));
}

TEST(StlMonitor, BooleanOperators) {
  EXPECT_EQ(rho("not x > 0"), V({-1, 2, -3, 0, -5}));
  EXPECT_EQ(rho("x > 0 and y > 0"), V({-1, -3, 2, -4, 0}));
  EXPECT_EQ(rho("x > 0 or y > 0"), V({1, -2, 3, 0, 5}));
  // max(-x, y)
  EXPECT_EQ(rho("x > 0 implies y > 0"), V({-1, 2, 2, 0, 0}));
  EXPECT_EQ(rho("true"), V(5, kInf));
  EXPECT_EQ(rho("false"), V(5, -kInf));
  EXPECT_EQ(rho("not true"), V(5, -kInf));
  EXPECT_EQ(rho("x and true"), V({1, -2, 3, 0, 5}));
}

TEST(StlMonitor, BoundedFutureWindowsAreCutAtTheTraceEnd) {
  EXPECT_EQ(rho("eventually[0,1] x"), V({1, 3, 3, 5, 5}));
  EXPECT_EQ(rho("always[0,1] x"), V({-2, -2, 0, 0, 5}));
  // [t+1, t+2]: the last sample's window is empty: -inf for F, +inf for G.
  EXPECT_EQ(rho("eventually[1,2] x"), V({3, 3, 5, 5, -kInf}));
  EXPECT_EQ(rho("always[1,2] x"), V({-2, 0, 0, 5, kInf}));
  EXPECT_EQ(rho("always[0,0] x"), V({1, -2, 3, 0, 5}));
}

TEST(StlMonitor, UnboundedFuture) {
  EXPECT_EQ(rho("eventually x"), V({5, 5, 5, 5, 5}));
  EXPECT_EQ(rho("always x"), V({-2, -2, 0, 0, 5}));
  EXPECT_EQ(rho("always[2, inf] x"), V({0, 0, 5, kInf, kInf}));
}

TEST(StlMonitor, PastOperatorsAreCutAtTheTraceStart) {
  EXPECT_EQ(rho("historically[0,1] x"), V({1, -2, -2, 0, 0}));
  EXPECT_EQ(rho("once[0,1] x"), V({1, 1, 3, 3, 5}));
  EXPECT_EQ(rho("once[1,2] x"), V({-kInf, 1, 1, 3, 3}));
  EXPECT_EQ(rho("historically[1,2] x"), V({kInf, 1, -2, -2, 0}));
  EXPECT_EQ(rho("once x"), V({1, 1, 3, 3, 5}));
  EXPECT_EQ(rho("historically x"), V({1, -2, -2, -2, -2}));
}

TEST(StlMonitor, Until) {
  // max over j in [i, i+2] of min(y_j, min_{i <= k < j} x_k)
  EXPECT_EQ(rho("x until[0,2] y"), V({-1, -2, 2, 0, 0}));
  EXPECT_EQ(rho("x until[1,2] y"), V({-2, -2, 0, 0, -kInf}));
  // Unbounded: i0: j=2 gives min(2, min(1,-2)) = -2, j=4: min(0, -2) = -2, j=0: -1.
  EXPECT_EQ(rho("x until y"), V({-1, -2, 2, 0, 0}));
  // With t' = t the inner min is empty: rho = psi(t) whatever phi is.
  EXPECT_EQ(rho("false until[0,0] y"), V({-1, -3, 2, -4, 0}));
  EXPECT_EQ(rho("false until[0,3] y"), V({-1, -3, 2, -4, 0}));
  EXPECT_EQ(rho("true until[0,1] y"), V({-1, 2, 2, 0, 0}));
}

TEST(StlMonitor, Since) {
  // max over j in [i-2, i] of min(y_j, min_{j < k <= i} x_k)
  EXPECT_EQ(rho("x since[0,2] y"), V({-1, -2, 2, 0, 0}));
  EXPECT_EQ(rho("x since[1,2] y"), V({-kInf, -2, -2, 0, 0}));
  EXPECT_EQ(rho("true since y"), V({-1, -1, 2, 2, 2}));
  EXPECT_EQ(rho("false since y"), V({-1, -3, 2, -4, 0}));
}

TEST(StlMonitor, NonUniformSampleTimes) {
  const Trace trace({"x"}, {0, 0.5, 2, 2.1, 5}, {{1, -2, 3, 0, 5}});
  EXPECT_EQ(rho("eventually[0,1] x", trace), V({1, -2, 3, 0, 5}));
  EXPECT_EQ(rho("always[0,2] x", trace), V({-2, -2, 0, 0, 5}));
  EXPECT_EQ(rho("always[1,2] x", trace), V({3, 0, kInf, kInf, kInf}));
  EXPECT_EQ(rho("once[1.5,2] x", trace), V({-kInf, -kInf, 1, -2, -kInf}));
  // psi = x - 2 = [-1, -4, 1, -2, 3]
  EXPECT_EQ(rho("x until[1,3] x > 2", trace), V({-2, -2, 0, 0, -kInf}));
}

TEST(StlMonitor, WindowEdgesToleratePrintedSampleTimes) {
  // 0.1 + 0.2 = 0.30000000000000004 must still be inside [0, 0.3].
  const Trace trace({"x"}, {0.0, 0.1, 0.1 + 0.1, 0.1 + 0.2, 0.5}, {{5, 4, 3, -1, -7}});
  EXPECT_EQ(rho("always[0,0.3] x", trace)[0], -1);
  EXPECT_EQ(rho("eventually[0.3,0.3] -x", trace)[0], 1);
  EXPECT_EQ(rho("once[0.3,0.3] x", trace)[3], 5);
}

// Times as a CSV holds them: the double nearest to the decimal text.
double decimal(const std::string& text) { return std::stod(text); }

TEST(StlMonitor, EpochTimestampsGiveTheVerdictsOfTimesFromZero) {
  // Issue 15 item 13a: at 1.7e9 s a double's spacing is 2.4e-7 s, so t_i + 0.3 no longer
  // lands on the sample 0.3 s later. The window [0.2, 0.3] of t_0 holds x = 3 and x = 1.
  const Trace epoch({"x"},
                    {decimal("1700000000.1"), decimal("1700000000.2"), decimal("1700000000.3"),
                     decimal("1700000000.4")},
                    {{3, 3, 3, 1}});
  EXPECT_EQ(rho("always[0.2,0.3](x > 2)", epoch)[0], -1);
  EXPECT_EQ(rho("eventually[0.3,0.3](x < 2)", epoch)[0], 1);
  EXPECT_EQ(rho("once[0.3,0.3](x > 2)", epoch)[3], 1);
  EXPECT_EQ(rho("historically[0.1,0.3](x > 2)", epoch)[3], 1);
}

TEST(StlMonitor, ShiftingTheTimesToAnEpochChangesNothing) {
  // The same 0.1 s grid from 0 and from 1.7e9 s: every window must hold the same samples.
  constexpr int kSamples = 60;
  std::vector<double> from_zero;
  std::vector<double> from_epoch;
  std::vector<double> x;
  std::vector<double> y;
  for (int k = 0; k < kSamples; ++k) {
    const std::string tenths = std::to_string(k / 10) + "." + std::to_string(k % 10);
    from_zero.push_back(decimal(tenths));
    from_epoch.push_back(decimal("170000000" + tenths));  // 1700000000.0, ..., 1700000005.9
    x.push_back(std::sin(0.7 * k));
    y.push_back(std::cos(0.3 * k));
  }
  const Trace zero({"x", "y"}, from_zero, {x, y});
  const Trace epoch({"x", "y"}, from_epoch, {x, y});
  for (const char* spec :
       {"always[0.2,0.3](x > 0)", "eventually[0.1,0.5] x", "historically[0.3,0.7] y",
        "once[0.2,0.2] x", "x until[0.3,0.6] y", "x since[0.1,0.4] y", "x until y",
        "always[0,1](x > 0 -> eventually[0.2,0.4] y > 0)"}) {
    EXPECT_EQ(rho(spec, epoch), rho(spec, zero)) << spec;
  }
}

TEST(StlMonitor, OneVerdictRuleWithTheRoundingTolerance) {
  // always robot.speed <= 1.0 over a speed the controller held on its cap: 1 + 2.2e-15.
  const Trace trace({"robot.speed"}, {0, 0.02, 0.04}, {{0.5, 1.0000000000000022, 1.0}});
  const double rho = robustness(parse_formula("always robot.speed <= 1.0"), trace);
  EXPECT_LT(rho, 0.0);
  EXPECT_GT(rho, -1e-14);
  EXPECT_TRUE(satisfied(rho));
  EXPECT_TRUE(on_boundary(rho));
  EXPECT_TRUE(satisfied(0.0));
  EXPECT_TRUE(satisfied(0.5));
  EXPECT_FALSE(on_boundary(0.5));
  EXPECT_FALSE(satisfied(-2e-9));
  EXPECT_FALSE(satisfied(-kInf));
  EXPECT_FALSE(satisfied(std::numeric_limits<double>::quiet_NaN()));
}

TEST(StlMonitor, TiesAndInfinities) {
  const Trace ties({"x"}, {0, 1, 2, 3}, {{2, 2, 2, 2}});
  EXPECT_EQ(rho("eventually[0,1] x", ties), V(4, 2));
  EXPECT_EQ(rho("always[0,2] x", ties), V(4, 2));
  EXPECT_EQ(rho("x until[0,3] x", ties), V(4, 2));
  const Trace inf({"x"}, {0, 1, 2}, {{kInf, 1, -kInf}});
  EXPECT_EQ(rho("always x", inf), V({-kInf, -kInf, -kInf}));
  EXPECT_EQ(rho("eventually x", inf), V({kInf, 1, -kInf}));
  EXPECT_EQ(rho("always[0,1] x", inf), V({1, -kInf, -kInf}));
  EXPECT_EQ(rho("x > 0", inf), V({kInf, 1, -kInf}));
  // inf - inf is undefined: an undefined value never satisfies (-inf).
  EXPECT_EQ(rho("x == x", inf), V({-kInf, 0, -kInf}));
}

TEST(StlMonitor, UndefinedArithmeticIsViolation) {
  const Trace trace({"x"}, {0, 1}, {{-4, 4}});
  EXPECT_EQ(rho("sqrt(x) > 1", trace), V({-kInf, 1}));
  EXPECT_EQ(rho("x / 0 > 1", trace), V({-kInf, kInf}));
  EXPECT_EQ(rho("0 / (x - x) > 1", trace), V({-kInf, -kInf}));
}

TEST(StlMonitor, SingleSampleAndEmptyTrace) {
  const Trace one({"x"}, {3.0}, {{2.0}});
  EXPECT_EQ(rho("eventually[1,2] x", one), V({-kInf}));
  EXPECT_EQ(rho("always[0,2] x", one), V({2}));
  EXPECT_EQ(rho("x until[0,1] -x", one), V({-2}));
  const Trace empty({"x"}, {}, {{}});
  EXPECT_TRUE(rho("always x", empty).empty());
  try {
    (void)robustness(parse_formula("always x"), empty);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "trace has no samples: robustness at t_0 is undefined");
  }
}

TEST(StlMonitor, NavigationFunctions) {
  Vocabulary v;
  v.add_place("Home", Place{Eigen::Vector2d(3.0, 4.0), std::nullopt});
  v.add_region("Square", Region{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
  const Trace trace({"robot.x", "robot.y", "user.x", "user.y"}, {0, 1},
                    {{0, 1}, {0, 0.5}, {0, 4}, {1, 4.5}});
  const auto r = [&](const std::string& s) {
    return robustness_signal(parse_formula(s, v), trace);
  };
  EXPECT_EQ(r("dist(robot, Home)"), V({5, std::sqrt(4.0 + 12.25)}));
  EXPECT_EQ(r("6 > dist(robot, Home)")[0], 1);
  EXPECT_EQ(r("dist(robot, user)"), V({1, std::sqrt(9.0 + 16.0)}));
  EXPECT_EQ(r("in(robot, Square)"), V({0, 0.5}));
  EXPECT_EQ(r("in(user, Square)"), V({0, -std::sqrt(4.0 + 6.25)}));
  EXPECT_EQ(r("norm(robot.x, robot.y)")[1], std::sqrt(1.25));
}

TEST(StlMonitor, UnknownSignalNamesTheNearestColumn) {
  const Trace trace({"robot.x", "robot.y"}, {0}, {{0}, {0}});
  const Specification spec = parse_specification("always robto.x > 0");
  try {
    (void)bind(spec.formula, trace.names(), &spec);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "spec:1:8: unknown signal 'robto.x': the trace has no such column (did you mean "
              "'robot.x'?)\n  always robto.x > 0\n         ^~~~~~~");
  }
}

TEST(StlMonitor, OfflineMonitorReusesItsWorkspaceAcrossTraces) {
  OfflineMonitor monitor(parse_formula("always[0,1] x and (x until[0,2] y) and once y"),
                         {"x", "y"});
  const Trace longer = uniform_trace();
  const Trace shorter({"x", "y"}, {0, 1, 2}, {{4, 5, 6}, {1, 2, 3}});
  // By hand for the short trace: G[0,1] x = [4, 5, 6]; x U[0,2] y = [3, 3, 3] (x stays
  // above y, so the best t' is the last one, y = 3); once y = [1, 2, 3]; min = [1, 2, 3].
  const auto a = monitor.evaluate(longer);
  const std::vector<double> first(a.begin(), a.end());
  const auto b = monitor.evaluate(shorter);
  EXPECT_EQ(std::vector<double>(b.begin(), b.end()), V({1, 2, 3}));
  const auto c = monitor.evaluate(longer);
  EXPECT_EQ(std::vector<double>(c.begin(), c.end()), first);
  EXPECT_EQ(monitor.evaluate_and_take(longer), first);
  EXPECT_EQ(monitor.evaluate_and_take(shorter), V({1, 2, 3}));
}

TEST(StlMonitor, TopLevelConjuncts) {
  const Formula f = parse_formula("x > 0 and always y > 0 and (a or b)");
  const auto parts = top_level_conjuncts(f);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[1]->op, FormulaOp::kAlways);
  EXPECT_EQ(top_level_conjuncts(parts[1]->children[0]).size(), 1u);
}

TEST(StlMonitor, FutureHorizon) {
  EXPECT_EQ(future_horizon(parse_formula("always[0,10](eventually[0,2](x > 0))")), 12.0);
  EXPECT_EQ(future_horizon(parse_formula("x until[1,3] eventually[0,1] y")), 4.0);
  EXPECT_EQ(future_horizon(parse_formula("historically[0,5] x")), 0.0);
  EXPECT_EQ(future_horizon(parse_formula("once[1,5] eventually[0,3] x")), 2.0);
  EXPECT_EQ(future_horizon(parse_formula("always x")), kInf);
}

}  // namespace
}  // namespace cbfstl::stl
