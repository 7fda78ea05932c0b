// The run in memory (io::RunOutcome::data) is, field by field, what read_run_data() reads back
// from the files the same run wrote, so the report `cbfstl run` builds from memory is byte for
// byte the one `cbfstl report DIR` rebuilds from the files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cbfstl/io/outputs/run_data.hpp"
#include "cbfstl/io/run/run.hpp"
#include "cbfstl/io/scenario/scenario.hpp"
#include "cbfstl/report/report.hpp"
#include "cbfstl/video/run_files.hpp"
#include "support/report_sample_run.hpp"
#include "support/run_data_equality.hpp"

namespace cbfstl::report {
namespace {

class ReportFromRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cbfstl::testing::fresh_directory("report_from_run");
    // The reference scenario, shortened: pedestrians, tasks and the user detected within it.
    const io::Scenario scenario = io::load_scenario(
        (std::filesystem::path(CBFSTL_SOURCE_DIR) / "scenarios" / "reference.yaml").string());
    io::RunOptions options;
    options.out_dir = dir_;
    options.duration = 20.0;
    outcome_ = io::run_scenario(scenario, options);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  io::RunOutcome outcome_;
};

TEST_F(ReportFromRun, TheRunInMemoryIsWhatItsFilesReadBack) {
  const io::RunData files = io::read_run_data(dir_);
  const io::RunData& memory = outcome_.data;
  EXPECT_NO_THROW(io::check_run_data(memory, dir_));
  EXPECT_FALSE(memory.people.names().empty());
  EXPECT_FALSE(memory.events.empty());
  EXPECT_FALSE(memory.scene.tasks.empty());
  cbfstl::testing::expect_same_run_data(memory, files);
}

TEST_F(ReportFromRun, TheReportFromMemoryIsTheReportFromTheFiles) {
  const std::string from_memory = report_html(outcome_.data);
  EXPECT_EQ(from_memory, report_html(io::read_run_data(dir_)));
  // And as written to the file by either path.
  write_report(outcome_.data, dir_ / "memory.html");
  write_report(dir_, dir_ / "files.html");
  const auto read = [](const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read(dir_ / "memory.html"), from_memory);
  EXPECT_EQ(read(dir_ / "files.html"), from_memory);
}

TEST_F(ReportFromRun, TheVideoBindsTheRunInMemory) {
  const video::RunFiles run(std::move(outcome_.data), dir_);
  const video::RunFiles files = video::load_run_files(dir_);
  EXPECT_EQ(run.signals().time.size(), files.signals().time.size());
  EXPECT_EQ(run.scene().pedestrians.size(), files.scene().pedestrians.size());
  EXPECT_EQ(run.signals().robot_x.back(), files.signals().robot_x.back());
}

}  // namespace
}  // namespace cbfstl::report
