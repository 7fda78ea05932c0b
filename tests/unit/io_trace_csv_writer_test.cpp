// trace.csv: the exact text of a hand-made two-record trace, the optional step-time column,
// reading it back with the monitor's CSV reader (bit-exact, and the same robustness as the
// in-memory trace), byte-identical output for equal traces, and the error messages.

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/trace_csv_reader.hpp"
#include "cbfstl/io/outputs/trace_csv_writer.hpp"
#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/parser.hpp"

namespace cbfstl::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string> kTasks = {"reach", "stay"};

model::Input input3(double a, double b, double c) {
  model::Input u(3);
  u << a, b, c;
  return u;
}

// Record 0: before detection, no task entries, step time measured. Record 1: detected,
// relaxed, both tasks with entries in reverse name order, no step time.
sim::Trace two_records() {
  sim::Trace trace(2);
  sim::TraceRecord& a = trace[0];
  a.time = 0.0;
  a.robot = model::State(1.0, 2.0, 0.5);
  a.input = input3(0.25, -0.5, 1.0);
  a.twist = model::Twist(0.125, 0.25, -0.375);
  a.planar_speed = 0.25;
  a.user_position = {3.0, 4.0};
  a.user_velocity = {0.5, 0.0};
  a.user_heading = 0.0;
  a.user_distance = 2.5;
  a.detected = false;
  a.spec_clock = kNaN;
  a.min_barrier = {1.5, kInf, kInf, kInf, kInf};
  a.term_rows = {1, 0, 0, 0, 0};
  a.fov_h1 = 0.75;
  a.fov_h2 = -0.125;
  a.user_view = sim::UserView::kOutsideSector;
  a.status = control::StepStatus::kSolved;
  a.num_active = 2;
  a.iterations = 7;
  a.people_observed = 1;
  a.step_time_us = 12.5;

  sim::TraceRecord& b = trace[1];
  b.time = 0.02;
  b.robot = model::State(1.005, 2.0, 0.49);
  b.input = input3(0.0, 0.0, 0.0);
  b.user_position = {2.9, 4.1};
  b.user_velocity = {-0.25, 0.125};
  b.user_heading = 3.0;
  b.user_distance = 2.25;
  b.detected = true;
  b.spec_clock = 0.0;
  b.min_barrier = {1.25, 0.5, 0.75, 0.0625, -0.5};
  b.term_rows = {1, 2, 3, 2, 1};
  b.fov_h1 = 1.0;
  b.fov_h2 = 2.0;
  b.user_view = sim::UserView::kInView;
  b.stl_slack = 0.5;
  b.anticipation_slack = 0.25;
  b.people_slack = 0.125;
  b.status = control::StepStatus::kRelaxed;
  b.fallback = control::Fallback::kPeopleRelaxed;
  b.escaping = true;
  b.num_active = 3;
  b.iterations = 12;
  b.people_observed = 2;
  b.people_dropped = 1;
  b.step_time_us = kNaN;
  b.num_tasks = 2;
  b.tasks[0] = {1, true, 0.25, 0.375, false};
  b.tasks[1] = {0, true, -1.0, -0.75, true};
  return trace;
}

const char* const kHeader =
    "time,robot.x,robot.y,robot.theta,robot.speed,robot.vx,robot.vy,robot.omega,u0,u1,u2,"
    "user.x,user.y,user.vx,user.vy,user.heading,user.distance,user.detected,user.in_view,"
    "barrier.obstacles,barrier.people,barrier.anticipation,barrier.fov,barrier.stl,"
    "barrier.safety_tasks,"
    "rows.obstacles,rows.people,rows.anticipation,rows.fov,rows.stl,rows.safety_tasks,"
    "fov.h1,fov.h2,slack.stl,slack.fov,slack.anticipation,slack.people,status,fallback,escaping,"
    "active,qp.iterations,people.observed,people.dropped,step_time_us,spec_clock,"
    "task.reach.active,task.reach.gamma,task.reach.robustness,task.reach.done,"
    "task.stay.active,task.stay.gamma,task.stay.robustness,task.stay.done\n";

std::string csv(const sim::Trace& trace, std::span<const std::string> tasks = kTasks,
                const TraceColumnsOptions& options = {}) {
  std::ostringstream out;
  write_trace_csv(out, trace, tasks, options);
  return out.str();
}

std::string error_of(const sim::Trace& trace, std::span<const std::string> tasks = kTasks) {
  try {
    (void)csv(trace, tasks);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(IoTraceCsvWriter, WritesEveryFieldOfTwoRecordsExactly) {
  const std::string expected =
      std::string(kHeader) +
      "0,1,2,0.5,0.25,0.125,0.25,-0.375,0.25,-0.5,1,3,4,0.5,0,0,2.5,0,0,1.5,"
      "inf,inf,inf,inf,0,1,0,0,0,0,0,"
      "0.75,-0.125,0,0,0,0,0,0,0,2,7,1,0,12.5,-inf,0,-inf,-inf,0,0,-inf,-inf,0\n"
      "0.02,1.005,2,0.49,0,0,0,0,0,0,0,2.9,4.1,-0.25,0.125,3,2.25,1,1,1.25,"
      "0.5,0.75,0.0625,-0.5,0,1,2,3,2,1,0,"
      "1,2,0.5,0,0.25,0.125,1,1,1,3,12,2,1,-inf,0,1,-1,-0.75,1,1,0.25,0.375,0\n";
  EXPECT_EQ(csv(two_records()), expected);
}

TEST(IoTraceCsvWriter, TheStepTimeColumnIsOptional) {
  const std::string text = csv(two_records(), kTasks, TraceColumnsOptions{.step_time = false});
  EXPECT_EQ(text.find("step_time_us"), std::string::npos);
  EXPECT_NE(text.find(",people.dropped,spec_clock,"), std::string::npos);
  EXPECT_NE(text.find("\n0,1,2,0.5,"), std::string::npos);
  EXPECT_NE(text.find(",7,1,0,-inf,0,-inf,-inf,0,0,-inf,-inf,0\n"), std::string::npos) << text;
  EXPECT_EQ(trace_columns(3, kTasks).size(), 53u);
  EXPECT_EQ(trace_columns(3, kTasks, {.step_time = false}).size(), 52u);
}

TEST(IoTraceCsvWriter, StatusIsWrittenAsItsCode) {
  sim::Trace trace = two_records();
  trace.resize(1);
  const std::vector<std::pair<control::StepStatus, double>> codes = {
      {control::StepStatus::kSolved, 0.0},
      {control::StepStatus::kRelaxed, 1.0},
      {control::StepStatus::kInfeasible, 2.0},
      {control::StepStatus::kSolverFailure, 3.0},
      {control::StepStatus::kInvalidInput, 4.0}};
  for (const auto& [status, code] : codes) {
    trace[0].status = status;
    const stl::Trace t = io::parse_trace_csv(csv(trace), "t");
    EXPECT_EQ(t.column(*t.find("status"))[0], code) << control::to_string(status);
  }
}

TEST(IoTraceCsvWriter, TheMonitorsReaderReadsItBackBitForBit) {
  const sim::Trace trace = two_records();
  const stl::Trace memory = to_stl_trace(trace, kTasks);
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("cbfstl_io_trace_" + std::to_string(::getpid()) + ".csv");
  write_trace_csv_file(path, trace, kTasks);
  const stl::Trace file = io::read_trace_csv(path.string());
  std::filesystem::remove(path);

  EXPECT_EQ(file.names(), trace_columns(3, kTasks));
  EXPECT_EQ(memory.names(), file.names());
  ASSERT_EQ(file.size(), 2u);
  EXPECT_EQ(file.times()[1], 0.02);
  EXPECT_EQ(memory.times()[1], 0.02);
  for (std::size_t c = 0; c < file.names().size(); ++c) {
    for (std::size_t i = 0; i < file.size(); ++i) {
      EXPECT_EQ(file.column(c)[i], memory.column(c)[i]) << file.names()[c] << " row " << i;
    }
  }
  // A few by hand, NaN included.
  EXPECT_EQ(file.column(*file.find("robot.x"))[1], 1.005);
  EXPECT_EQ(file.column(*file.find("spec_clock"))[0], -kInf);
  EXPECT_EQ(file.column(*file.find("step_time_us"))[1], -kInf);
  EXPECT_EQ(file.column(*file.find("task.stay.robustness"))[1], 0.375);
}

// Any stl::Trace: every number is the text std::to_chars' shortest form gives (integers
// included, which the writer formats by a quicker path), and reads back bit for bit.
TEST(IoTraceCsvWriter, AnyTraceIsWrittenInShortestRoundTripText) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  std::uniform_int_distribution<int> integer(-200000, 200000);
  std::vector<double> values = {0.0,   -0.0,   1.0,     -1.0,    99999.0, -99999.0, 100000.0,
                                1e5,   -1e5,   12000.0, 10000.0, 0.5,     kInf,     -kInf,
                                1e300, 1e-300, 0.1,     1e15,    1.5e16,  -123456.0};
  for (int i = 0; i < 6000; ++i) {
    values.push_back(i % 2 == 0 ? mantissa(rng) * std::pow(10.0, exponent(rng))
                                : static_cast<double>(integer(rng)));
  }
  const std::size_t rows = values.size() / 2;
  std::vector<double> times(rows);
  for (std::size_t k = 0; k < rows; ++k) times[k] = 0.02 * static_cast<double>(k);
  const std::vector<double> a(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rows));
  const std::vector<double> b(values.begin() + static_cast<std::ptrdiff_t>(rows),
                              values.begin() + static_cast<std::ptrdiff_t>(2 * rows));
  const stl::Trace trace({"a", "b"}, times, {a, b});
  std::ostringstream out;
  write_trace_csv(out, trace);
  const std::string text = out.str();

  std::string expected = "time,a,b\n";
  const auto shortest = [](double x) {
    char buffer[64];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
  };
  for (std::size_t k = 0; k < rows; ++k) {
    // Built by appending: GCC 12 reports a false -Wrestrict on chained string `+`.
    expected.append(shortest(times[k])).append(",").append(shortest(a[k]));
    expected.append(",").append(shortest(b[k])).append("\n");
  }
  EXPECT_EQ(text, expected);

  const stl::Trace back = io::parse_trace_csv(text, "any.csv");
  ASSERT_EQ(back.size(), rows);
  for (std::size_t k = 0; k < rows; ++k) {
    ASSERT_EQ(back.times()[k], times[k]);
    for (std::size_t c = 0; c < 2; ++c) {
      const double sent = trace.column(c)[k];
      ASSERT_EQ(back.column(c)[k], sent) << k;
      ASSERT_EQ(std::signbit(back.column(c)[k]), std::signbit(sent)) << k;
    }
  }
}

TEST(IoTraceCsvWriter, LongTracesCrossTheWritersChunksIntact) {
  // 60 columns x 4000 rows is several chunks of the writer; the text must not change at them.
  const std::size_t rows = 4000;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  for (int c = 0; c < 60; ++c) {
    names.emplace_back("c").append(std::to_string(c));
    columns.emplace_back(rows);
    for (std::size_t k = 0; k < rows; ++k) {
      columns.back()[k] = std::sin(0.001 * static_cast<double>(k * 61 + c)) * 1e3;
    }
  }
  std::vector<double> times(rows);
  for (std::size_t k = 0; k < rows; ++k) times[k] = 0.02 * static_cast<double>(k);
  const stl::Trace trace(names, times, columns);
  std::ostringstream out;
  write_trace_csv(out, trace);
  const stl::Trace back = io::parse_trace_csv(out.str(), "long.csv");
  ASSERT_EQ(back.size(), rows);
  for (std::size_t c = 0; c < names.size(); ++c) {
    for (std::size_t k = 0; k < rows; ++k) ASSERT_EQ(back.column(c)[k], columns[c][k]);
  }
}

TEST(IoTraceCsvWriter, ASpecificationOverTheNavigationNamesEvaluatesOnTheFile) {
  const sim::Trace trace = two_records();
  const stl::Trace file = io::parse_trace_csv(csv(trace), "trace.csv");
  const stl::Trace memory = to_stl_trace(trace, kTasks);
  // G speed <= 0.5: min(0.5 - 0.25, 0.5 - 0); F user.x < 2.95: max(2.95 - 3, 2.95 - 2.9);
  // F reach done: max(0 - 0.5, 1 - 0.5); the positions and heading are columns too.
  const stl::Formula f = stl::parse_formula(
      "always robot.speed <= 0.5 and eventually user.x < 2.95 and "
      "eventually task.reach.done > 0.5 and robot.x + robot.y + robot.theta + user.y > 0");
  const double expected = std::min({0.25, 2.95 - 2.9, 0.5, 1.0 + 2.0 + 0.5 + 4.0});
  EXPECT_EQ(stl::robustness(f, file), expected);
  EXPECT_EQ(stl::robustness(f, memory), expected);
}

// A trace of n records with values across many magnitudes and signs, from a seed.
sim::Trace random_trace(std::uint32_t seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  const auto value = [&] { return std::ldexp(mantissa(rng), exponent(rng)); };
  sim::Trace trace(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    sim::TraceRecord& r = trace[static_cast<std::size_t>(k)];
    r.time = 0.02 * k;
    r.robot = model::State(value(), value(), value());
    r.input = input3(value(), value(), value());
    r.twist = model::Twist(value(), value(), value());
    r.planar_speed = std::abs(value());
    r.user_position = {value(), value()};
    r.user_velocity = {value(), value()};
    r.user_heading = value();
    r.user_distance = std::abs(value());
    r.spec_clock = value();
    r.min_barrier = {value(), value(), value(), value(), value()};
    r.fov_h1 = value();
    r.fov_h2 = value();
    r.stl_slack = value();
    r.fov_slack = value();
    r.step_time_us = std::abs(value());
    r.num_tasks = 1;
    r.tasks[0] = {0, true, value(), value(), false};
  }
  return trace;
}

TEST(IoTraceCsvWriter, EqualTracesGiveIdenticalBytesAndTheNumbersRoundTrip) {
  const std::vector<std::string> tasks = {"t"};
  const sim::Trace a = random_trace(20240611, 200);
  const sim::Trace b = random_trace(20240611, 200);
  const std::string text = csv(a, tasks);
  EXPECT_EQ(text, csv(b, tasks));

  // Shortest round-trip text: reading back gives exactly the doubles written.
  const stl::Trace back = io::parse_trace_csv(text, "t");
  const stl::Trace memory = to_stl_trace(a, tasks);
  for (std::size_t c = 0; c < back.names().size(); ++c) {
    for (std::size_t i = 0; i < back.size(); ++i) {
      ASSERT_EQ(back.column(c)[i], memory.column(c)[i]) << back.names()[c] << " row " << i;
    }
  }
  EXPECT_EQ(back.column(*back.find("robot.x"))[17], a[17].robot.x());

  sim::Trace c = b;
  c[100].robot.x() = std::nextafter(c[100].robot.x(), kInf);  // one ulp
  EXPECT_NE(csv(c, tasks), text);
}

TEST(IoTraceCsvWriter, AnEmptyTraceIsTheHeaderWithoutCommandColumns) {
  EXPECT_EQ(csv({}, {}).rfind("time,robot.x,", 0), 0u);
  EXPECT_EQ(csv({}, {}).find("u0"), std::string::npos);
  EXPECT_TRUE(to_stl_trace({}, {}).empty());
}

TEST(IoTraceCsvWriter, TaskNamesThatWouldBreakTheFileAreRejected) {
  const sim::Trace trace;
  const auto names = [](std::vector<std::string> v) { return v; };
  EXPECT_EQ(error_of(trace, names({"a,b"})),
            "task name 'a,b': must not contain ',' or '\"' (it is a CSV column name)");
  EXPECT_EQ(error_of(trace, names({""})), "task name '': must not be empty");
  EXPECT_EQ(error_of(trace, names({" a"})), "task name ' a': must not begin or end with a blank");
  EXPECT_EQ(error_of(trace, names({"a\nb"})),
            "task name 'a\nb': must not contain control characters");
  EXPECT_EQ(error_of(trace, names({"a", "a"})), "task name 'a': repeated");
}

TEST(IoTraceCsvWriter, BadRecordsAreNamedByIndexAndTime) {
  sim::Trace trace = two_records();
  trace[1].tasks[1].name_index = 2;
  EXPECT_EQ(error_of(trace),
            "trace[1] (t = 0.02): tasks[1].name_index = 2: must be in [0, 2) (the mission's "
            "task names)");
  EXPECT_THROW((void)to_stl_trace(trace, kTasks), Error);

  trace = two_records();
  trace[1].input = model::Input::Zero(2);
  EXPECT_EQ(error_of(trace),
            "trace[1] (t = 0.02): the command has 2 entries, the first "
            "record's has 3");

  trace = two_records();
  trace[1].time = 0.0;
  EXPECT_THROW((void)to_stl_trace(trace, kTasks), Error);  // times not increasing
}

}  // namespace
}  // namespace cbfstl::io
