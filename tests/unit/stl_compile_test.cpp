// The barrier fragment (method.md section 2): what compiles, and the error for everything
// else, naming the sub-formula and the reason; rejected formulas still work with the monitor.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/monitor.hpp"
#include "support/stl_barrier_fixtures.hpp"

namespace cbfstl::stl {
namespace {

using ::testing::HasSubstr;
using testing::parse_barrier_spec;
using ::testing::StartsWith;

std::string compile_error(const char* text) {
  try {
    SpecificationBarrier b(parse_barrier_spec(text));
    return "compiled";
  } catch (const BarrierCompileError& e) {
    return e.what();
  }
}

TEST(StlCompile, NestedTemporalOperatorsNameTheInnerFormula) {
  const std::string m = compile_error("eventually[0,5] (always[0,2] robot.x > 0)");
  EXPECT_THAT(m, StartsWith("spec:1:18: 'always[0,2] robot.x > 0': nested temporal operators "
                            "(inside 'eventually[0,5] (always[0,2] robot.x > 0)') cannot be "
                            "compiled into a barrier (the monitor still checks it)\n"));
  // The source line with the sub-formula underlined.
  EXPECT_THAT(m, HasSubstr("\n  eventually[0,5] (always[0,2] robot.x > 0)\n"
                           "                   ^~~~~~~~~~~~~~~~~~~~~~~"));
}

TEST(StlCompile, OperatorsOutsideTheFragmentAreRejectedWithTheirReason) {
  EXPECT_THAT(compile_error("eventually[0,5] (robot.x > 0 or robot.y > 0)"),
              StartsWith("spec:1:18: 'robot.x > 0 or robot.y > 0': disjunction cannot be "
                         "compiled into a barrier (the monitor still checks it)"));
  EXPECT_THAT(compile_error("always[0,5] not (robot.x > 0 and robot.y > 0)"),
              StartsWith("spec:1:13: 'not (robot.x > 0 and robot.y > 0)': negation of a "
                         "non-predicate"));
  EXPECT_THAT(compile_error("always[0,1] robot.x > 0 implies always[0,1] robot.y > 0"),
              StartsWith("spec:1:1: 'always[0,1] robot.x > 0 implies always[0,1] robot.y > 0': "
                         "'implies' (a disjunction) cannot be compiled"));
  EXPECT_THAT(compile_error("always[0,1] robot.x > 0 and historically[0,2] robot.x > 0"),
              StartsWith("spec:1:29: 'historically[0,2] robot.x > 0': past operators cannot be "
                         "compiled into a barrier"));
  EXPECT_THAT(compile_error("eventually (robot.x > 0)"),
              HasSubstr("an unbounded eventually has no deadline"));
  EXPECT_THAT(compile_error("robot.x > 0"),
              HasSubstr("'robot.x > 0': a state formula outside any temporal operator"));
  EXPECT_THAT(compile_error("always[0,5] robot.x == 1"),
              StartsWith("spec:1:13: 'robot.x == 1': '==' cannot be compiled into a barrier"));
  EXPECT_THAT(compile_error("always[0,5] robot.x !== 1"), HasSubstr("'!==' cannot be compiled"));
  EXPECT_THAT(compile_error("always[0,5] false"), HasSubstr("'false' can never be satisfied"));
}

TEST(StlCompile, SignalsOutsideTheRobotAndUserStateAreRejected) {
  EXPECT_THAT(compile_error("always[0,5] (robot.x > 0 and req < 2)"),
              StartsWith("spec:1:30: 'req': signal 'req' is not part of the state the barrier "
                         "can differentiate (robot.x, robot.y, robot.theta, user.x, user.y) "
                         "cannot be compiled into a barrier (the monitor still checks it)"));
  EXPECT_THAT(compile_error("always[0,5] robot.speed < 1"), HasSubstr("signal 'robot.speed'"));
}

TEST(StlCompile, UnreachableMarginIsReportedForTheTask) {
  EXPECT_THAT(compile_error("eventually[0,5] (dist(robot, A) < 0.05)"),
              HasSubstr("'eventually[0,5] (dist(robot, A) < 0.05)': its best robustness "
                        "rho_opt = 0.05 is not above the margin r = 0.1"));
}

TEST(StlCompile, RejectedFormulasStillWorkWithTheMonitor) {
  const Specification spec =
      parse_barrier_spec("eventually[0,5] (always[0,2] robot.x > 0 or robot.y > 0)");
  const Trace trace({"robot.x", "robot.y"}, {0.0, 1.0, 2.0}, {{1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}});
  EXPECT_EQ(robustness(spec.formula, trace), 1.0);
}

TEST(StlCompile, FragmentFormsCompile) {
  EXPECT_EQ(compile_error("let near = dist(robot, A) < 0.3; eventually[0,10] near and "
                          "always[0,20] not (robot.x > 5) and always (robot.y > -10)"),
            "compiled");
  EXPECT_EQ(compile_error("true and always[0,3] (robot.x + 1) and eventually[0,4] (true and "
                          "abs(robot.y) < 1)"),
            "compiled");
  EXPECT_EQ(compile_error("(always[0,2] robot.x < 1 and eventually[0,4] robot.y < 1) and "
                          "(robot.x < 3) until[1,5] (in(robot, Corridor) > 0.2)"),
            "compiled");
  SpecificationBarrier b(parse_barrier_spec(
      "let near = dist(robot, A) < 0.3; eventually[0,10] near and always[0,3] true"));
  ASSERT_EQ(b.num_tasks(), 1);  // `always true` constrains nothing
  EXPECT_EQ(b.task(0).text, "eventually[0,10] near");
  EXPECT_EQ(b.task(0).where.column, 34);
}

TEST(StlCompile, UnboundedAlwaysIsAStayTaskAndFreeSignalsUseTheDefaultRhoOpt) {
  BarrierSettings settings;
  settings.unbounded_rho_opt = 2.0;
  SpecificationBarrier b(parse_barrier_spec("always (robot.x > 3)"), settings);
  EXPECT_FALSE(b.task(0).interval.bounded());
  EXPECT_EQ(b.task(0).rho_opt, 2.0);
}

TEST(StlCompile, ErrorsOfATextInsideAFileNameTheFilesLineAndColumn) {
  // A scenario's `specification.text: |` block whose first line is line 70 of the file,
  // indented by 4 (column 5): the compile error names the file's line and column (issue 15 item
  // 12).
  const Specification spec =
      parse_specification("eventually[0,5] robot.x > 1\n  and always[0,60] robot.speed <= 1.0\n",
                          Vocabulary(), SourceOrigin{"walk.yaml", 70, 5});
  try {
    SpecificationBarrier b(spec);
    FAIL() << "compiled";
  } catch (const BarrierCompileError& e) {
    EXPECT_THAT(e.what(), StartsWith("walk.yaml:71:24: 'robot.speed': signal 'robot.speed' is "
                                     "not part of the state"));
    EXPECT_EQ(e.line(), 71);
    EXPECT_EQ(e.column(), 24);
  }
}

}  // namespace
}  // namespace cbfstl::stl
