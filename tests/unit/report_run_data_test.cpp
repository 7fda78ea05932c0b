// Reading a run directory back (io::read_run_data, the reader of the report and the video; here
// with the report tests, whose sample run it reads):
// every file is required, malformed files are named with their line, and people.csv must match
// trace.csv row for row.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/run_data.hpp"
#include "support/report_sample_run.hpp"

namespace cbfstl::io {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::filesystem::path& dir) {
  try {
    (void)read_run_data(dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

void overwrite(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::trunc) << text;
}

class IoRunData : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cbfstl::testing::fresh_directory("io_run_data");
    cbfstl::testing::write_sample_run(cbfstl::testing::sample_run(), dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(IoRunData, ReadsAllFiveFiles) {
  const RunData files = read_run_data(dir_);
  EXPECT_EQ(files.scene.scenario, "sample");
  EXPECT_EQ(files.summary.scenario, "sample");
  EXPECT_EQ(files.summary.metrics.steps, 50);
  ASSERT_FALSE(files.events.empty());  // the user is detected at step 5
  EXPECT_EQ(files.events.front().kind, EventKind::kUserDetected);
  EXPECT_EQ(files.events.front().step, 5);
  EXPECT_EQ(files.trace.size(), 50u);
  EXPECT_EQ(files.people.size(), 50u);
  EXPECT_TRUE(files.people.find("p1.present").has_value());
}

TEST_F(IoRunData, TheSceneAndTracesAloneAreEnoughForAViewer) {
  std::filesystem::remove(dir_ / "summary.json");
  std::filesystem::remove(dir_ / "events.json");
  const RunData files = read_run_data(dir_, RunDataParts::kSceneAndTraces);
  EXPECT_TRUE(files.summary.scenario.empty());  // not read
  EXPECT_TRUE(files.events.empty());
  EXPECT_EQ(files.trace.size(), 50u);
  EXPECT_EQ(files.people.size(), 50u);
  EXPECT_THAT(error_of(dir_), HasSubstr("summary.json: cannot open"));
}

TEST_F(IoRunData, TheChecksApplyToDataInMemory) {
  RunData files = read_run_data(dir_);
  EXPECT_NO_THROW(check_run_data(files, dir_));
  files.people = stl::Trace();
  try {
    check_run_data(files, "run");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("run/people.csv: no column 'p0.x'"));
  }
}

TEST_F(IoRunData, AMissingFileIsNamed) {
  for (const char* name :
       {"scene.json", "summary.json", "events.json", "trace.csv", "people.csv"}) {
    SetUp();
    std::filesystem::remove(dir_ / name);
    EXPECT_THAT(error_of(dir_), HasSubstr((dir_ / name).string() + ": cannot open")) << name;
  }
  EXPECT_THAT(error_of(dir_ / "nowhere"), HasSubstr("not a run directory"));
}

TEST_F(IoRunData, MalformedJsonIsNamedWithItsLine) {
  overwrite(dir_ / "summary.json", "{\n  \"scenario\": \"x\",\n  oops\n}\n");
  EXPECT_THAT(error_of(dir_), HasSubstr((dir_ / "summary.json").string() + ":3: not valid JSON"));
}

TEST_F(IoRunData, TheSceneAndTheEventsAreReadFieldByField) {
  overwrite(dir_ / "scene.json", R"({"format": "something-else"})");
  EXPECT_THAT(error_of(dir_), HasSubstr("scene.json: format = \"something-else\": expected "
                                        "\"cbfstl-scene/1\""));
  SetUp();
  overwrite(dir_ / "events.json", "{}");
  EXPECT_THAT(error_of(dir_), HasSubstr("events.json: document = {}: expected an array"));
  overwrite(dir_ / "events.json",
            R"([{"time": 0.1, "step": 5, "kind": "teleported", "details": {}}])");
  EXPECT_THAT(error_of(dir_), HasSubstr("events.json: [0].kind = \"teleported\": expected an "
                                        "event kind"));
  overwrite(dir_ / "events.json",
            R"([{"time": 0.1, "step": -1, "kind": "user_detected", "details": {}}])");
  EXPECT_THAT(error_of(dir_), HasSubstr("events.json: [0].step = -1: must be >= 0"));
  overwrite(dir_ / "events.json",
            R"([{"time": 0.1, "step": 5, "kind": "user_detected", "details": {"d": true}}])");
  EXPECT_THAT(error_of(dir_), HasSubstr("events.json: [0].details.d = true: expected a number"));
}

TEST_F(IoRunData, TheSummaryIsReadFieldByField) {
  std::ifstream in(dir_ / "summary.json");
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(in);
  summary["safety"]["collisions"] = -1;
  overwrite(dir_ / "summary.json", summary.dump(2));
  EXPECT_THAT(error_of(dir_), HasSubstr("summary.json: safety.collisions = -1: must be >= 0"));
  summary["safety"]["collisions"] = 0;
  summary["contacts"].erase("robot_caused");
  overwrite(dir_ / "summary.json", summary.dump(2));
  EXPECT_THAT(error_of(dir_), HasSubstr("summary.json: contacts.robot_caused: missing"));
  summary["contacts"]["robot_caused"] = 0;
  summary["expect"]["outcome"] = "maybe";
  overwrite(dir_ / "summary.json", summary.dump(2));
  EXPECT_THAT(error_of(dir_),
              HasSubstr("summary.json: expect.outcome = \"maybe\": not a known name"));
}

// A run directory written before trace.csv had user.in_view: the column is computed once from
// the FOV rows and the distance with the scene's band, as the run computes it.
TEST_F(IoRunData, AnOldTraceGetsTheInViewColumnFromTheFovRows) {
  const RunData current = read_run_data(dir_);
  const auto in_view = current.trace.find("user.in_view");
  ASSERT_TRUE(in_view.has_value());
  std::string text = "time";
  for (const auto& name : current.trace.names()) {
    if (name != "user.in_view") text += "," + name;
  }
  text += "\n";
  char number[64];
  for (std::size_t r = 0; r < current.trace.size(); ++r) {
    std::snprintf(number, sizeof number, "%.17g", current.trace.times()[r]);
    text += number;
    for (std::size_t c = 0; c < current.trace.names().size(); ++c) {
      if (c == *in_view) continue;
      std::snprintf(number, sizeof number, "%.17g", current.trace.column(c)[r]);
      text += std::string(",") + number;
    }
    text += "\n";
  }
  overwrite(dir_ / "trace.csv", text);
  const RunData old = read_run_data(dir_);
  const auto computed = old.trace.find("user.in_view");
  ASSERT_TRUE(computed.has_value());
  int out_of_view = 0;
  for (std::size_t r = 0; r < current.trace.size(); ++r) {
    EXPECT_EQ(old.trace.column(*computed)[r], current.trace.column(*in_view)[r]) << "row " << r;
    out_of_view += current.trace.column(*in_view)[r] == 0.0 ? 1 : 0;
  }
  EXPECT_EQ(out_of_view, 10);  // steps 20..29 of the sample run

  overwrite(dir_ / "trace.csv",
            "time,robot.x,robot.y,robot.theta,user.x,user.y,user.distance,"
            "robot.speed,status\n0,0,0,0,0,0,1,0,0\n");
  EXPECT_THAT(error_of(dir_), HasSubstr("trace.csv: no column 'user.in_view' (nor fov.h1 and "
                                        "fov.h2 to compute it from)"));
}

TEST_F(IoRunData, MalformedCsvIsNamedWithItsLine) {
  overwrite(dir_ / "trace.csv", "time,robot.x\n0,1\n0.02,abc\n");
  EXPECT_THAT(error_of(dir_), HasSubstr((dir_ / "trace.csv").string() + ":3:"));
}

TEST_F(IoRunData, TraceColumnsTheReportNeedsAreRequired) {
  overwrite(dir_ / "trace.csv", "time,robot.x\n0,1\n");
  EXPECT_THAT(error_of(dir_), HasSubstr("trace.csv: no column 'robot.y'"));
}

TEST_F(IoRunData, PeopleMustMatchTheTraceAndTheScene) {
  overwrite(dir_ / "people.csv", "time\n0\n");
  EXPECT_THAT(error_of(dir_), HasSubstr("people.csv: no column 'p0.x'"));

  // Same columns, a different time at the third row (line 4 of the file).
  const RunData files = read_run_data((SetUp(), dir_));
  std::string text = "time";
  for (const auto& name : files.people.names()) text += "," + name;
  text += "\n";
  for (std::size_t i = 0; i < files.people.size(); ++i) {
    text += std::to_string(i == 2 ? 0.041 : files.people.times()[i]);
    for (std::size_t c = 0; c < files.people.names().size(); ++c) text += ",0";
    text += "\n";
  }
  overwrite(dir_ / "people.csv", text);
  EXPECT_THAT(error_of(dir_), HasSubstr("people.csv:4: time"));
}

}  // namespace
}  // namespace cbfstl::io
