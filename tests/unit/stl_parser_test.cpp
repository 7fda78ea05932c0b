// Parser: precedence, RTAMT syntax, vocabulary, let, and error messages (matched by text).

#include <gtest/gtest.h>

#include <string>

#include "cbfstl/stl/parser.hpp"

namespace cbfstl::stl {
namespace {

std::string canonical(const std::string& text, const Vocabulary& v = Vocabulary()) {
  return to_string(parse_formula(text, v));
}

std::string error_of(const std::string& text, const Vocabulary& v = Vocabulary()) {
  try {
    (void)parse_formula(text, v);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "(no error)";
}

// First line of an error message (the position and the message, without the excerpt).
std::string headline(const std::string& text, const Vocabulary& v = Vocabulary()) {
  const std::string e = error_of(text, v);
  return e.substr(0, e.find('\n'));
}

Vocabulary navigation() {
  Vocabulary v;
  v.add_place("Home", Place{Eigen::Vector2d(3.0, 4.0), 1.5});
  v.add_place("Platform2", Place{Eigen::Vector2d(10.0, 2.0), std::nullopt});
  v.add_region("Corridor", Region{{{0, 0}, {4, 0}, {4, 2}, {0, 2}}});
  return v;
}

TEST(StlParser, PrecedenceOfBooleanOperators) {
  EXPECT_EQ(canonical("not a and b"), "((not a) and b)");
  EXPECT_EQ(canonical("a or b and c"), "(a or (b and c))");
  EXPECT_EQ(canonical("a and b or c and d"), "((a and b) or (c and d))");
  // Left-associative, as in RTAMT.
  EXPECT_EQ(canonical("a -> b -> c"), "((a implies b) implies c)");
  EXPECT_EQ(canonical("a implies b -> c implies d"), "(((a implies b) implies c) implies d)");
  EXPECT_EQ(canonical("a -> (b -> c)"), "(a implies (b implies c))");
  EXPECT_EQ(canonical("a or b -> c"), "((a or b) implies c)");
  EXPECT_EQ(canonical("a and b and c"), "(a and b and c)");
  EXPECT_EQ(canonical("(a and b) and c"), "((a and b) and c)");
}

TEST(StlParser, PrecedenceOfTemporalOperators) {
  EXPECT_EQ(canonical("always x > 0 and y"), "((always (x > 0)) and y)");
  EXPECT_EQ(canonical("a U b and c"), "((a until b) and c)");
  EXPECT_EQ(canonical("not a U b"), "((not a) until b)");
  // Left-associative, as in RTAMT.
  EXPECT_EQ(canonical("a U b U c"), "((a until b) until c)");
  EXPECT_EQ(canonical("a until[0,1] b until[2,3] c"), "((a until[0, 1] b) until[2, 3] c)");
  EXPECT_EQ(canonical("a S b S c"), "((a since b) since c)");
  EXPECT_EQ(canonical("a since b until c"), "((a since b) until c)");
  EXPECT_EQ(canonical("a U (b U c)"), "(a until (b until c))");
  EXPECT_EQ(canonical("G[0,10] F[0,2] x > 0"), "(always[0, 10] (eventually[0, 2] (x > 0)))");
  EXPECT_EQ(canonical("x S[1,2] y or z"), "((x since[1, 2] y) or z)");
  EXPECT_EQ(canonical("historically[0,3] x <= 1 -> once y == 2"),
            "((historically[0, 3] (x <= 1)) implies (once (y == 2)))");
}

TEST(StlParser, Arithmetic) {
  EXPECT_EQ(canonical("x + 2 * y > -3"), "((x + (2 * y)) > (-3))");
  EXPECT_EQ(canonical("x - y - z >= 0"), "(((x - y) - z) >= 0)");
  EXPECT_EQ(canonical("-x * 2 < abs(y / 4)"), "(((-x) * 2) < abs((y / 4)))");
  EXPECT_EQ(canonical("1.5E+2 !== .5e-1"), "(150 !== 0.05)");
  EXPECT_EQ(canonical("x != 1"), "(x !== 1)");
  EXPECT_EQ(canonical("min(x, y, 2) + max(z) + sqrt(norm(x, y)) == 0"),
            "(((min(x, y, 2) + max(z)) + sqrt(norm(x, y))) == 0)");
  EXPECT_EQ(canonical("-(2)"), "(-(2))");
}

TEST(StlParser, RtamtSyntax) {
  EXPECT_EQ(canonical("always[0:10](eventually[0,2](x>0))"),
            "(always[0, 10] (eventually[0, 2] (x > 0)))");
  EXPECT_EQ(canonical("!(a) && b || c"), "(((not a) and b) or c)");
  EXPECT_EQ(canonical("a & b | c"), "((a and b) or c)");
  EXPECT_EQ(canonical("req -> eventually[0:500ms] gnt"), "(req implies (eventually[0, 0.5] gnt))");
  EXPECT_EQ(canonical("always[2s:3s] x"), "(always[2, 3] x)");
  EXPECT_EQ(canonical("eventually[1, inf] x"), "(eventually[1, inf] x)");
  EXPECT_EQ(canonical("always(x >= 0)"), "(always (x >= 0))");
  EXPECT_EQ(canonical("true and not false"), "(true and (not false))");
}

TEST(StlParser, TimeBoundsAreSeconds) {
  const Formula f = parse_formula("a until[0.5, 2.25] b");
  EXPECT_EQ(f.op, FormulaOp::kUntil);
  EXPECT_DOUBLE_EQ(f.interval.lower, 0.5);
  EXPECT_DOUBLE_EQ(f.interval.upper, 2.25);
  const Formula g = parse_formula("always x");
  EXPECT_EQ(g.interval.lower, 0.0);
  EXPECT_FALSE(g.interval.bounded());
}

TEST(StlParser, NavigationVocabulary) {
  const Vocabulary v = navigation();
  EXPECT_EQ(canonical("dist(robot, Home) < 0.3", v), "(norm((robot.x - 3), (robot.y - 4)) < 0.3)");
  EXPECT_EQ(canonical("dist(robot, user) >= 0.5", v),
            "(norm((robot.x - user.x), (robot.y - user.y)) >= 0.5)");
  EXPECT_EQ(canonical("in(robot, Corridor)", v), "in(robot.x, robot.y, Corridor)");
  EXPECT_EQ(canonical("in(robot.x + 1, 0, Corridor) > 0", v),
            "(in((robot.x + 1), 0, Corridor) > 0)");
  EXPECT_EQ(canonical("robot.speed <= 1 and Home.x + Home.heading > 0", v),
            "((robot.speed <= 1) and ((3 + 1.5) > 0))");
}

TEST(StlParser, LetDefinitionsAndComments) {
  const std::string spec =
      "# guide the user home\n"
      "let near_home = dist(robot, Home) < 0.3;  # 30 cm\n"
      "let slow = robot.speed <= 1;\n"
      "eventually[0, 15] near_home and always slow;\n";
  EXPECT_EQ(canonical(spec, navigation()),
            "((eventually[0, 15] (norm((robot.x - 3), (robot.y - 4)) < 0.3)) and "
            "(always (robot.speed <= 1)))");
  EXPECT_EQ(canonical("let d = x - y; d * d > 1"), "(((x - y) * (x - y)) > 1)");
}

TEST(StlParser, SourceRangesPointAtTheText) {
  const Specification spec = parse_specification("a and\n  always[0,1] (x > 2)");
  const Formula& g = spec.formula.children[1];
  EXPECT_EQ(g.where.line, 2);
  EXPECT_EQ(g.where.column, 3);
  EXPECT_EQ(spec.text_of(g.where), "always[0,1] (x > 2)");
  EXPECT_EQ(spec.text_of(g.children[0].where), "x > 2");
}

TEST(StlParser, RoundTripThroughText) {
  for (const char* text :
       {"always[0,10](eventually[0,2](x > 0))", "a U[1,2] b S c", "-(2) * -x + 3 > y / 0.1",
        "not (x == 1 -> once[0.5, 1] y)", "min(x, -1) !== -inf", "x and (y or z) and w"}) {
    const Formula f = parse_formula(text);
    const Formula g = parse_formula(to_string(f));
    EXPECT_TRUE(same_structure(f, g)) << text << " -> " << to_string(f);
  }
}

TEST(StlParserErrors, ShowPositionUnderlineAndExpectation) {
  EXPECT_EQ(error_of("always[0, 10 x > 0"),
            "spec:1:14: expected ']' after the time bound, found 'x'\n"
            "  always[0, 10 x > 0\n"
            "               ^");
  EXPECT_EQ(error_of("x > 0 and\n   (y < 1 or zz)) "),
            "spec:2:17: expected end of specification after the formula, found ')' "
            "(unbalanced parentheses)\n"
            "     (y < 1 or zz)) \n"
            "                  ^");
}

TEST(StlParserErrors, UnknownNamesSuggestTheNearest) {
  Vocabulary v = navigation();
  v.set_signals({"robot.x", "robot.y", "user.x", "user.y", "robot.speed"});
  EXPECT_EQ(headline("robto.x > 0", v),
            "spec:1:1: unknown signal 'robto.x' (did you mean 'robot.x'?)");
  EXPECT_EQ(headline("dist(robot, Hom) < 1", v),
            "spec:1:13: 'Hom' is not a place or an entity (argument 2 of dist()) (did you mean "
            "'Home'?)");
  EXPECT_EQ(headline("in(robot, Coridor)", v),
            "spec:1:11: unknown region 'Coridor' (did you mean 'Corridor'?)");
  EXPECT_EQ(headline("alway[0,1] x"),
            "spec:1:1: unknown temporal operator 'alway' (did you mean "
            "'always'?)");
  EXPECT_EQ(headline("x > 0 and alwys robot.x <= 2"),
            "spec:1:11: unknown operator 'alwys' (did you mean 'always'?)");
  EXPECT_EQ(headline("(evntually x)"),
            "spec:1:2: unknown operator 'evntually' (did you mean 'eventually'?)");
  EXPECT_EQ(headline("mn(x, y) > 0"),
            "spec:1:1: unknown function 'mn' (did you mean 'min'?) (functions: abs, sqrt, min, "
            "max, norm, dist, in)");
  EXPECT_EQ(headline("Home > 1", v),
            "spec:1:1: 'Home' is a place (a point); use Home.x, Home.y or dist(robot, Home)");
  EXPECT_EQ(headline("robot > 1", v),
            "spec:1:1: 'robot' is an entity (a point); use robot.x, robot.y or dist(robot, ...)");
  EXPECT_EQ(headline("Platform2.heading > 1", v),
            "spec:1:1: place 'Platform2' has no field 'heading'; its fields are x, y");
}

TEST(StlParserErrors, TypeAndStructureErrors) {
  EXPECT_EQ(headline("(x > 0) + 1"),
            "spec:1:2: the left operand of '+' must be a numeric expression, but this is a "
            "formula");
  EXPECT_EQ(headline("x > always y"),
            "spec:1:5: expected an expression or formula, found 'always'");
  EXPECT_EQ(headline("F[3,1] x"),
            "spec:1:2: time interval of 'F' is empty: lower bound 3 > upper bound 1");
  EXPECT_EQ(headline("F[-1,1] x"),
            "spec:1:3: expected a time bound (seconds, a number >= 0) after '[' in the interval "
            "of 'F', found '-'; time bounds must be >= 0");
  EXPECT_EQ(headline("(x > 0"),
            "spec:1:7: expected ')' to close the '(' at 1:1, found end of input");
  EXPECT_EQ(headline("0 < x < 1"),
            "spec:1:7: comparisons cannot be chained; combine them with 'and'");
  EXPECT_EQ(headline("x and"), "spec:1:6: expected an operand after 'and', found end of input");
  EXPECT_EQ(headline(""), "spec:1:1: specification is empty: expected a formula");
  EXPECT_EQ(headline("# only a comment\n"), "spec:2:1: specification is empty: expected a formula");
  EXPECT_EQ(headline("x > 0 y > 1"),
            "spec:1:7: expected end of specification after the formula, found 'y' (missing an "
            "operator such as 'and' before it?)");
  EXPECT_EQ(headline("let a = x; let a = y; a"), "spec:1:16: 'a' is already defined at 1:5");
  EXPECT_EQ(headline("let a = x a"),
            "spec:1:11: expected ';' to end the definition of 'a' "
            "(started at 1:1), found 'a'");
  EXPECT_EQ(headline("next x"),
            "spec:1:1: the RTAMT operator 'next' is not supported (see "
            "docs/specification.md)");
  EXPECT_EQ(headline("a xor b"),
            "spec:1:3: the RTAMT operator 'a xor b' is not supported; write (a and not b) or "
            "(not a and b) instead");
  EXPECT_EQ(headline("always (x > 0 iff y > 0)"),
            "spec:1:15: the RTAMT operator 'a iff b' is not supported; write (a -> b) and (b -> "
            "a) instead");
  EXPECT_EQ(headline("a and b unless[0,2] c"),
            "spec:1:9: the RTAMT operator 'a unless b' is not supported; write (a until b) or "
            "always a instead");
  EXPECT_EQ(headline("abs(x, y) > 0"), "spec:1:1: abs() takes exactly one argument, got 2");
}

TEST(StlParserErrors, ATextInsideAFileIsPositionedInTheFile) {
  // Line k of the text is line 40 + k - 1 of the file, starting at its column 7.
  const SourceOrigin origin{"scenario.yaml", 40, 7};
  const auto error_at = [&](const std::string& text) -> std::string {
    try {
      (void)parse_specification(text, Vocabulary(), origin);
    } catch (const SpecError& e) {
      EXPECT_EQ(e.line(), std::stoi(std::string(e.what()).substr(14)));
      return std::string(e.what()).substr(0, std::string(e.what()).find('\n'));
    }
    return "(no error)";
  };
  EXPECT_EQ(error_at("always x > 0\nand always[0, 1 y > 0"),
            "scenario.yaml:41:23: expected ']' after the time bound, found 'y'");
  EXPECT_EQ(error_at("let a = x;\nlet a = y; a"),
            "scenario.yaml:41:11: 'a' is already defined at 40:11");
  EXPECT_EQ(error_at("(x > 0\n"),
            "scenario.yaml:41:7: expected ')' to close the '(' at 40:7, "
            "found end of input");
}

TEST(StlParserErrors, LexicalErrors) {
  EXPECT_EQ(headline("x $ y"), "spec:1:3: unexpected character '$'");
  EXPECT_EQ(headline("x > 1e999"), "spec:1:5: number '1e999' is out of range");
  EXPECT_EQ(headline("x > 1e+"),
            "spec:1:5: malformed number '1e+': expected digits after the "
            "exponent");
  EXPECT_EQ(headline("x > 12abc"), "spec:1:5: malformed number '12abc'");
  EXPECT_EQ(headline("x > \xff"), "spec:1:5: unexpected character byte 0xff");
}

TEST(StlParserErrors, HostileInputIsRejectedNotCrashed) {
  EXPECT_NE(error_of(std::string(5000, '(') + "x").find("nested too deeply"), std::string::npos);
  EXPECT_NE(error_of(std::string(5000, '!') + "x").find("nested too deeply"), std::string::npos);
  std::string sum = "x";
  for (int i = 0; i < 3000; ++i) sum += " + x";
  EXPECT_NE(error_of(sum).find("nested too deeply"), std::string::npos);
  // Each definition doubles the size: 2^30 nodes if expanded.
  std::string blowup = "let a0 = x;";
  for (int i = 1; i <= 30; ++i) {
    blowup += " let a" + std::to_string(i) + " = a" + std::to_string(i - 1) + " + a" +
              std::to_string(i - 1) + ";";
  }
  EXPECT_NE(error_of(blowup + " a30 > 0").find("specification too large"), std::string::npos);
}

TEST(StlParserErrors, UnderlineSpansTheOffendingText) {
  EXPECT_EQ(error_of("x > 0 and robto.speed"),
            "(no error)");  // signals are open by default: checked when bound to a trace
  Vocabulary v;
  v.set_signals({"robot.speed"});
  EXPECT_EQ(error_of("x1", v), "spec:1:1: unknown signal 'x1'\n  x1\n  ^~");
}

}  // namespace
}  // namespace cbfstl::stl
