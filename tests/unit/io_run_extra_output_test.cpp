// RunOptions::extra_output: run_scenario hands the caller the run's data, final, while other
// threads write the files (`cbfstl run` builds report.html there). It is called once, the
// data equals what the files read back, and a failure in it still leaves every output
// complete, with no temporary file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "cbfstl/io/outputs/run_data.hpp"
#include "cbfstl/io/run/run.hpp"
#include "cbfstl/io/scenario/scenario.hpp"
#include "support/run_data_equality.hpp"

namespace cbfstl::io {
namespace {

class RunExtraOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("cbfstl-extra-output-") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    scenario_ = load_scenario(
        (std::filesystem::path(CBFSTL_SOURCE_DIR) / "scenarios" / "reference.yaml").string());
    options_.out_dir = dir_;
    options_.duration = 10.0;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  [[nodiscard]] bool only_final_files() const {
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      if (entry.path().string().find(".tmp.") != std::string::npos) return false;
    }
    return true;
  }

  std::filesystem::path dir_;
  Scenario scenario_;
  RunOptions options_;
};

TEST_F(RunExtraOutput, IsCalledOnceWithTheRunsFinalData) {
  int calls = 0;
  std::size_t rows = 0;
  std::size_t people_rows = 0;
  RunSummary summary;
  std::vector<Event> events;
  Scene scene;
  options_.extra_output = [&](const RunData& data) {
    ++calls;
    rows = data.trace.size();
    people_rows = data.people.size();
    summary = data.summary;
    events = data.events;
    scene = data.scene;
  };
  const RunOutcome outcome = run_scenario(scenario_, options_);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(rows, outcome.data.trace.size());
  EXPECT_GT(rows, 100u);
  EXPECT_EQ(outcome.written.size(), 5u);
  // What the other threads wrote is complete and reads back as the data the callback saw.
  const RunData files = read_run_data(dir_);
  EXPECT_EQ(files.trace.size(), rows);
  EXPECT_EQ(files.people.size(), people_rows);
  EXPECT_EQ(files.people.size(), rows);
  cbfstl::testing::expect_same_summary(summary, files.summary);
  cbfstl::testing::expect_same_events(events, files.events);
  EXPECT_EQ(files.scene, scene);
  EXPECT_EQ(summary.scenario, scenario_.name);
  EXPECT_TRUE(only_final_files());
}

TEST_F(RunExtraOutput, TheDataEqualsTheFilesEvenForInvalidUtf8) {
  // The outputs are kept typed, not parsed back from their text: their values must still be
  // what the files read back, a name that is not UTF-8 replaced alike.
  scenario_.name = "bad \xff\xfe name \xe2\x82";
  options_.duration = 2.0;
  const RunOutcome outcome = run_scenario(scenario_, options_);
  const RunData files = read_run_data(dir_);
  cbfstl::testing::expect_same_run_data(outcome.data, files);
  EXPECT_NE(outcome.data.scene.scenario.find("\xef\xbf\xbd"), std::string::npos);
  const std::string name = outcome.data.summary.scenario;
  EXPECT_EQ(name.find('\xff'), std::string::npos);
  EXPECT_NE(name.find("\xef\xbf\xbd"), std::string::npos);  // U+FFFD
  EXPECT_EQ(outcome.summary.scenario, scenario_.name);      // the typed summary keeps the bytes
}

TEST_F(RunExtraOutput, TheSummaryNamesThePedestrianModelOfTheScenario) {
  options_.write_files = false;
  options_.duration = 1.0;
  for (const auto& [name, model] : kPedestrianModelNames) {
    scenario_.crowd_motion.model = model;
    const RunOutcome outcome = run_scenario(scenario_, options_);
    EXPECT_EQ(outcome.summary.pedestrian_model, name);
    EXPECT_EQ(outcome.data.summary.pedestrian_model, name);
  }
}

TEST_F(RunExtraOutput, ItsFailurePropagatesOnceTheCsvFilesAreComplete) {
  options_.extra_output = [](const RunData&) { throw std::runtime_error("report failed"); };
  try {
    static_cast<void>(run_scenario(scenario_, options_));
    FAIL() << "expected the callback's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "report failed");
  }
  EXPECT_NO_THROW(static_cast<void>(read_run_data(dir_)));
  EXPECT_TRUE(only_final_files());
}

}  // namespace
}  // namespace cbfstl::io
