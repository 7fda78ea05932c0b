// Trace CSV reading: columns, the time column anywhere, whitespace and CRLF, infinities,
// and every malformed-input message (file:line:column and the bad value).

#include <gtest/gtest.h>

#include <limits>

#include "cbfstl/error.hpp"
#include "cbfstl/stl/trace_csv.hpp"

namespace cbfstl::stl {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_trace_csv(text, "t.csv");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StlTraceCsv, ReadsColumnsInOrder) {
  const Trace t = parse_trace_csv("robot.x, time ,req\r\n1.5,0,-1\r\n\n2.5, 0.25 ,inf\r\n", "t");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.names(), (std::vector<std::string>{"robot.x", "req"}));
  EXPECT_EQ(t.times()[1], 0.25);
  EXPECT_EQ(t.column(0)[1], 2.5);
  EXPECT_EQ(t.column(1)[1], std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.find("req"), 1u);
  EXPECT_FALSE(t.find("time").has_value());
}

TEST(StlTraceCsv, HeaderOnlyIsAnEmptyTrace) {
  EXPECT_TRUE(parse_trace_csv("time,x\n", "t").empty());
}

TEST(StlTraceCsv, MalformedInputNamesPositionAndValue) {
  EXPECT_EQ(error_of(""), "t.csv: empty file: expected a header with a 'time' column");
  EXPECT_EQ(error_of("t,x\n0,1\n"), "t.csv:1:1: the header has no 'time' column (found 't,x')");
  EXPECT_EQ(error_of("time,x,x\n"), "t.csv:1:8: column 'x' repeated");
  EXPECT_EQ(error_of("time,,x\n"), "t.csv:1:6: empty column name");
  EXPECT_EQ(error_of("time,x\n0,1\n1\n"), "t.csv:3:1: expected 2 fields as in the header, found 1");
  EXPECT_EQ(error_of("time,x\n0,1\n1, 2x\n"),
            "t.csv:3:4: value '2x' in column 'x' is not a number");
  EXPECT_EQ(error_of("time,x\n0,nan\n"), "t.csv:2:3: value 'nan' in column 'x' is not a number");
  EXPECT_EQ(error_of("time,x\n0,\n"), "t.csv:2:3: value '' in column 'x' is not a number");
  EXPECT_EQ(error_of("time,x\ninf,1\n"), "t.csv:2:1: time 'inf' must be finite");
  EXPECT_EQ(error_of("time,x\n1,1\n0.5,1\n"),
            "t.csv:3:1: time '0.5' must be greater than the previous sample's time");
}

TEST(StlTraceCsv, MissingFile) {
  try {
    (void)read_trace_csv("/nonexistent/trace.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/trace.csv: cannot open trace file");
  }
}

}  // namespace
}  // namespace cbfstl::stl
