// The embedded run data: columns of equal length over their time axes, the thinning rules for
// long runs (a min/max envelope that keeps every extreme, frames within their budget), absent
// pedestrians as null, and text that cannot close the <script> element it is placed in.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cbfstl/report/report.hpp"
#include "report/report_template.hpp"
#include "support/report_sample_run.hpp"

namespace cbfstl::report {
namespace {

class ReportData : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cbfstl::testing::fresh_directory("report_data");
    cbfstl::testing::write_sample_run(cbfstl::testing::sample_run(), dir_);
    files_ = io::read_run_data(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  nlohmann::json data(const ReportLimits& limits = {}) {
    return nlohmann::json::parse(report_data_json(files_, limits));
  }
  std::filesystem::path dir_;
  io::RunData files_;
};

double min_of(const nlohmann::json& column) {
  double m = 1e300;
  for (const auto& v : column) {
    if (v.is_number()) m = std::min(m, v.get<double>());
  }
  return m;
}

nlohmann::json parse_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST_F(ReportData, EmbedsTheJsonFilesValues) {
  const auto d = data();
  EXPECT_EQ(d["format"], "cbfstl-report-data/1");
  EXPECT_EQ(d["scene"], parse_file(dir_ / "scene.json"));
  EXPECT_EQ(d["summary"], parse_file(dir_ / "summary.json"));
  EXPECT_EQ(d["events"], parse_file(dir_ / "events.json"));
}

TEST_F(ReportData, ShortRunsKeepEverySample) {
  const auto d = data();
  const auto& series = d["series"];
  EXPECT_EQ(series["envelope"], false);
  ASSERT_EQ(series["time"].size(), 50u);
  EXPECT_EQ(series["time"][1], 0.02);
  for (const char* column : {"barrier.stl", "fov.h1", "robot.speed", "u0", "u2", "status",
                             "task.reach.gamma", "task.reach.robustness", "step_time_us"}) {
    ASSERT_TRUE(series["columns"].contains(column)) << column;
    EXPECT_EQ(series["columns"][column].size(), 50u) << column;
  }
  EXPECT_FALSE(series["columns"].contains("robot.x"));  // in the frames
  EXPECT_EQ(series["columns"]["barrier.stl"][37], -0.5);
  EXPECT_EQ(series["columns"]["status"][37], 1);
  // -inf (gamma before the task is active) is null.
  EXPECT_TRUE(series["columns"]["task.reach.gamma"][0].is_null());
  EXPECT_FALSE(series["columns"].contains("spec_clock"));  // the page has scene.spec_start
  // Four significant digits.
  EXPECT_EQ(series["columns"]["u0"][7], 1.07);

  EXPECT_EQ(d["crowd"]["stride"], 1);
  EXPECT_EQ(d["crowd"]["time"], d["series"]["time"]);
  const auto& frames = d["frames"];
  EXPECT_EQ(frames["stride"], 1);
  EXPECT_EQ(frames["time"].size(), 50u);
  EXPECT_EQ(frames["robot"]["x"].size(), 50u);
  EXPECT_EQ(frames["robot"]["x"][10], 0.1);
  EXPECT_EQ(frames["user"]["detected"][4], 0);
  EXPECT_EQ(frames["user"]["detected"][5], 1);
  // In view: trace.csv's user.in_view, the view the run recorded (all but steps 20..29).
  EXPECT_EQ(frames["user"]["in_view"][19], 1);
  EXPECT_EQ(frames["user"]["in_view"][20], 0);
  EXPECT_EQ(frames["user"]["in_view"][30], 1);
}

TEST_F(ReportData, AbsentPedestriansAreNull) {
  const auto d = data();
  const auto& walker = d["crowd"]["people"][0];  // starts at t = 0.1 s (step 5)
  EXPECT_TRUE(walker["x"][4].is_null());
  EXPECT_EQ(walker["x"][5], 3.0);
  EXPECT_EQ(walker["vy"][6], -1.0);             // velocities to 0.1 m/s
  EXPECT_EQ(walker["y"][6], 2.48);              // positions to 1 cm
  const auto& track = d["crowd"]["people"][1];  // ends at t = 0.5 s (step 25)
  EXPECT_EQ(track["y"][25], -1.5);
  EXPECT_TRUE(track["y"][26].is_null());
}

TEST_F(ReportData, LongRunsGetAnEnvelopeThatKeepsTheExtremes) {
  ReportLimits limits;
  limits.max_chart_points = 10;  // buckets of 10 rows, two points each
  const auto d = data(limits);
  const auto& series = d["series"];
  EXPECT_EQ(series["envelope"], true);
  EXPECT_EQ(series["bucket"], 10);
  EXPECT_LE(series["time"].size(), 10u);
  EXPECT_EQ(series["columns"]["barrier.stl"].size(), series["time"].size());
  // The one-step dip at step 37 survives.
  EXPECT_EQ(min_of(series["columns"]["barrier.stl"]), -0.5);
  EXPECT_TRUE(std::is_sorted(series["time"].begin(), series["time"].end()));
}

TEST_F(ReportData, FramesStayWithinTheirBudgetAndKeepTheLastRow) {
  ReportLimits limits;
  limits.max_frames = 10;
  limits.max_pedestrian_samples = 10;  // two pedestrians: 5 frames
  const auto d = data(limits);
  const auto& frames = d["frames"];
  EXPECT_EQ(frames["stride"], 6);  // rows 0, 6, ..., 48 and the last, 49
  EXPECT_EQ(frames["time"].size(), 10u);
  EXPECT_EQ(frames["time"].back(), 0.98);
  EXPECT_EQ(frames["robot"]["theta"].size(), 10u);
  EXPECT_EQ(frames["user"]["in_view"].size(), 10u);
  const auto& crowd = d["crowd"];
  EXPECT_EQ(crowd["stride"], 13);  // rows 0, 13, 26, 39 and 49
  EXPECT_EQ(crowd["time"].size(), 5u);
  EXPECT_EQ(crowd["time"].back(), 0.98);
  EXPECT_EQ(crowd["people"][1]["x"].size(), 5u);
}

TEST_F(ReportData, TextCannotCloseTheScriptElement) {
  files_.summary.specification = "always (x < 1) </script><b>";
  const std::string text = report_data_json(files_);
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text)["summary"]["stl"]["specification"],
            "always (x < 1) </script><b>");
}

TEST_F(ReportData, ThePageHoldsTheDataOnceAndEverythingInline) {
  const std::string html = report_html(files_);
  EXPECT_EQ(html.find(internal::kRunDataMarker), std::string::npos);
  const std::string data = report_data_json(files_);
  EXPECT_NE(html.find(data), std::string::npos);
  EXPECT_NE(html.find("uPlot"), std::string::npos);  // the charting library is inlined
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  // Our scripts: exactly three <script> elements (data, library, ours).
  std::size_t scripts = 0;
  for (std::size_t at = html.find("<script"); at != std::string::npos;
       at = html.find("<script", at + 1)) {
    ++scripts;
  }
  EXPECT_EQ(scripts, 3u);
}

TEST_F(ReportData, WriteReportWritesAtomically) {
  write_report(dir_, dir_ / "report.html");
  EXPECT_GT(std::filesystem::file_size(dir_ / "report.html"), 50000u);
  std::filesystem::remove(dir_ / "trace.csv");
  EXPECT_THROW(write_report(dir_, dir_ / "again.html"), Error);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "again.html"));
}

}  // namespace
}  // namespace cbfstl::report
