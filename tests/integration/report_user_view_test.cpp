// "User in view" has one definition (sim::user_view with the FOV constraint's distance band),
// computed once per step by the runner and written as trace.csv's user.in_view: the column is
// that function of the run's own FOV columns at every row, the report's per-frame flag and the
// video's wedge colour are the column, and over the guiding phase it gives the summary's
// fov.in_view_ratio. With and without the FOV constraint (the run measures the view either
// way; without it the user leaves the view), and with a band that puts the user out of view by
// distance alone, so that a band read differently would show.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cbfstl/io/outputs/run_data.hpp"
#include "cbfstl/io/run/run.hpp"
#include "cbfstl/io/scenario/scenario.hpp"
#include "cbfstl/report/report_data.hpp"
#include "cbfstl/sim/user_view.hpp"
#include "cbfstl/video/run_files.hpp"
#include "support/report_sample_run.hpp"

namespace cbfstl::report {
namespace {

struct Counts {
  int phase_rows = 0;
  int in_view_rows = 0;
  int in_sector_rows = 0;  ///< of the rows out of view, those inside the sector (the band's)
};

std::span<const double> column(const stl::Trace& trace, const std::string& name) {
  const auto index = trace.find(name);
  EXPECT_TRUE(index.has_value()) << name;
  return index ? trace.column(*index) : std::span<const double>();
}

// Runs the scenario (with the view's band ending at `max_distance` [m] when given) and checks
// every row.
Counts check_run(const std::string& scenario_file, std::optional<double> max_distance = {}) {
  SCOPED_TRACE(scenario_file);
  const std::filesystem::path dir = cbfstl::testing::fresh_directory("report_user_view");
  io::RunOptions options;
  options.out_dir = dir;
  options.step_time_column = false;
  io::Scenario scenario =
      io::load_scenario(std::filesystem::path(CBFSTL_SOURCE_DIR) / "scenarios" / scenario_file);
  if (max_distance) scenario.controller.fov.max_distance = *max_distance;
  (void)io::run_scenario(scenario, options);

  const io::RunData data = io::read_run_data(dir);
  const std::size_t rows = data.trace.size();
  ReportLimits every_row;
  every_row.max_frames = rows;
  const nlohmann::json report = nlohmann::json::parse(report_data_json(data, every_row));
  const nlohmann::json& flags = report["frames"]["user"]["in_view"];
  EXPECT_EQ(report["frames"]["stride"], 1);
  EXPECT_EQ(flags.size(), rows);
  const video::RunFiles video = video::load_run_files(dir);

  const auto in_view = column(data.trace, "user.in_view");
  const auto h1 = column(data.trace, "fov.h1");
  const auto h2 = column(data.trace, "fov.h2");
  const auto distance = column(data.trace, "user.distance");
  const io::SceneFov& fov = data.scene.fov;
  const sim::ViewBand band = sim::view_band(fov.distance_band, fov.min_distance, fov.max_distance);
  const double from = data.summary.guiding_from_s, to = data.summary.guiding_to_s;
  Counts counts;
  for (std::size_t r = 0; r < rows && r < flags.size() && r < in_view.size(); ++r) {
    const bool recorded = in_view[r] == 1.0;
    EXPECT_TRUE(in_view[r] == 0.0 || in_view[r] == 1.0) << "row " << r;
    EXPECT_EQ(recorded, sim::user_in_view(h1[r], h2[r], distance[r], band)) << "row " << r;
    EXPECT_EQ(flags[r].get<int>() == 1, recorded) << "row " << r;
    EXPECT_EQ(video.user_in_view(r), recorded) << "row " << r;
    if (!recorded && sim::user_in_view(h1[r], h2[r], distance[r])) ++counts.in_sector_rows;
    const double t = data.trace.times()[r];
    if (t >= from && t <= to) {
      ++counts.phase_rows;
      counts.in_view_rows += recorded ? 1 : 0;
    }
  }
  EXPECT_GT(counts.phase_rows, 0);
  EXPECT_DOUBLE_EQ(static_cast<double>(counts.in_view_rows) / counts.phase_rows,
                   data.summary.metrics.in_view_ratio);
  std::filesystem::remove_all(dir);
  return counts;
}

TEST(ReportUserView, TheColumnTheReportAndTheVideoShowTheViewTheRunMeasured) {
  const Counts guided = check_run("reference.yaml");
  EXPECT_EQ(guided.in_view_rows, guided.phase_rows);  // the constraint keeps the user in view
  const Counts unguarded = check_run("reference-no-fov.yaml");
  EXPECT_GT(unguarded.in_view_rows, 0);
  EXPECT_LT(unguarded.in_view_rows, unguarded.phase_rows);
  // Without the constraint the band only measures: ending it at 1.8 m (the user keeps 0.9 to
  // 2.3 m) puts some rows out of view by distance alone, inside the sector.
  const Counts banded = check_run("reference-no-fov.yaml", 1.8);
  EXPECT_GT(banded.in_sector_rows, 0);
  EXPECT_LT(banded.in_view_rows, unguarded.in_view_rows);
}

}  // namespace
}  // namespace cbfstl::report
