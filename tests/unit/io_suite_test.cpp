// Episode generation of suites (cbfstl/io/scenario/suite.hpp): guiding legs over a real scene, the
// vary grid, determinism, and the shipped suites.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cbfstl/io/scenario/guiding_legs.hpp"
#include "cbfstl/io/scenario/suite.hpp"
#include "cbfstl/io/scenario/tracks.hpp"
#include "cbfstl/sim/detection.hpp"
#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/preflight.hpp"

namespace cbfstl::io {
namespace {

const std::filesystem::path kSource = CBFSTL_SOURCE_DIR;
const std::filesystem::path kShared = CBFSTL_SHARED_DIR;

// Checks what every guiding episode must satisfy, against the recording it replays.
void expect_valid_guiding_episode(const Episode& episode, const std::filesystem::path& track_file,
                                  double leg_length) {
  SCOPED_TRACE(episode.id);
  const Scenario scenario = load_episode(episode);
  const sim::Place& start = scenario.world.place("LegStart");
  const sim::Place& goal = scenario.world.place("LegGoal");
  EXPECT_NEAR(std::hypot(goal.x - start.x, goal.y - start.y), leg_length, 1e-9);

  const SceneExtent extent = scene_extent(read_tracks(track_file, {}), 2.0);
  for (const sim::Place* place : {&start, &goal}) {
    EXPECT_GE(place->x, extent.low.x() - 1e-9);
    EXPECT_LE(place->x, extent.high.x() + 1e-9);
    EXPECT_GE(place->y, extent.low.y() - 1e-9);
    EXPECT_LE(place->y, extent.high.y() + 1e-9);
  }
  ASSERT_EQ(scenario.track_sources.size(), 1u);
  const TrackFileSettings& tracks = scenario.track_sources[0].settings;
  EXPECT_GE(tracks.window_start, extent.first_time);
  EXPECT_LE(tracks.window_end, extent.last_time + 1e-9);
  EXPECT_NEAR(tracks.window_end - tracks.window_start, scenario.runner.duration, 1e-9);
  EXPECT_EQ(tracks.time_offset, -tracks.window_start);  // the replay starts at t = 0

  // The user is detected at once, and the task passes the pre-flight check.
  EXPECT_TRUE(sim::Detector(scenario.user.detection)
                  .detectable(scenario.robot.initial, scenario.user.initial.position));
  stl::SpecificationBarrier barrier(scenario.specification.parsed, scenario.barrier);
  EXPECT_TRUE(stl::preflight(barrier, scenario.robot.initial.head<2>()).ok());
  EXPECT_FALSE(scenario.runner.record_step_time);
}

TEST(Suite, TinySuiteGivesValidGuidingEpisodes) {
  const Suite suite = load_suite(kSource / "tests/data/suites/tiny.yaml");
  EXPECT_EQ(suite.name, "tiny");
  ASSERT_EQ(suite.episodes.size(), 4u);  // 2 directions x 2 start times
  std::set<std::string> ids;
  for (const Episode& episode : suite.episodes) {
    ids.insert(episode.id);
    EXPECT_EQ(episode.group, "scene=students");
    EXPECT_THAT(episode.id, testing::MatchesRegex("students-d[0-9]{3}-t[0-9]{4}"));
    ASSERT_EQ(episode.parameters.size(), 3u);
    EXPECT_EQ(episode.parameters[0], (std::pair<std::string, std::string>{"scene", "students"}));
    expect_valid_guiding_episode(episode, kShared / "data/pedestrians/students003.txt", 2.0);
  }
  EXPECT_EQ(ids.size(), 4u);
  EXPECT_TRUE(std::is_sorted(suite.episodes.begin(), suite.episodes.end(),
                             [](const Episode& a, const Episode& b) { return a.id < b.id; }));
}

// Every leg of a scene is built from one template (the base with the guiding parts replaced
// once): each episode must still hold only its own leg's world, no pedestrian of the base, its
// keys in the same order as the others', and the vary values over the derived ones.
TEST(Suite, EveryLegIsBuiltAlikeAndVaryValuesWin) {
  const std::string yaml =
      "base: " + (kSource / "scenarios/reference.yaml").string() +
      "\nlegs: {length: 2, directions: 2, start_times: 2}\nscenes:\n  - {file: " +
      (kShared / "data/pedestrians/students003.txt").string() +
      ", name: students}\nvary: {sim.duration: [9, 11]}\n";
  const Suite suite = load_suite_text(yaml, "legs.yaml");
  ASSERT_EQ(suite.episodes.size(), 8u);
  const auto top_keys = [](const std::string& text) {
    std::vector<std::string> keys;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line[0] != ' ') keys.push_back(line.substr(0, line.find(':')));
    }
    return keys;
  };
  const std::vector<std::string> first_keys = top_keys(suite.episodes.front().yaml);
  for (const Episode& episode : suite.episodes) {
    SCOPED_TRACE(episode.id);
    EXPECT_EQ(top_keys(episode.yaml), first_keys);
    const Scenario scenario = load_episode(episode);
    EXPECT_EQ(scenario.world.place_names(), (std::vector<std::string>{"LegGoal", "LegStart"}));
    EXPECT_EQ(scenario.world.region_names(), std::vector<std::string>{"SceneExtent"});
    EXPECT_EQ(scenario.world.num_obstacles(), 0);
    EXPECT_EQ(episode.yaml.find("scripted"), std::string::npos);
    EXPECT_EQ(scenario.track_sources.size(), 1u);
    const double duration = episode.parameters.back().second == "9" ? 9.0 : 11.0;
    EXPECT_EQ(scenario.runner.duration, duration);
  }
  // Legs differ: no two episodes share a robot start and a track window.
  std::set<std::string> starts;
  for (const Episode& episode : suite.episodes) {
    const Scenario scenario = load_episode(episode);
    starts.insert(std::to_string(scenario.robot.initial.x()) + " " +
                  std::to_string(scenario.robot.initial.y()) + " " +
                  std::to_string(scenario.track_sources[0].settings.window_start) + " " +
                  std::to_string(scenario.runner.duration));
  }
  EXPECT_EQ(starts.size(), suite.episodes.size());
}

TEST(Suite, LoadingIsDeterministic) {
  const Suite a = load_suite(kSource / "tests/data/suites/tiny.yaml");
  const Suite b = load_suite(kSource / "tests/data/suites/tiny.yaml");
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  for (std::size_t i = 0; i < a.episodes.size(); ++i)
    EXPECT_EQ(a.episodes[i].yaml, b.episodes[i].yaml);
}

TEST(Suite, VaryIsCrossedAndGrouped) {
  const std::string yaml = "base: " + (kSource / "scenarios/minimal.yaml").string() +
                           "\n"
                           "vary:\n"
                           "  sim.seed: [1, 2, 3]\n"
                           "  controller.max_speed: [0.5, 1]\n";
  const Suite suite = load_suite_text(yaml, "grid.yaml");
  ASSERT_EQ(suite.episodes.size(), 6u);
  std::map<std::string, int> groups;
  for (const Episode& episode : suite.episodes) ++groups[episode.group];
  EXPECT_EQ(groups, (std::map<std::string, int>{{"controller.max_speed=0.5", 3},
                                                {"controller.max_speed=1", 3}}));
  EXPECT_EQ(suite.episodes.front().id, "seed1-max_speed0.5");
  const Scenario scenario = load_episode(suite.episodes.front());
  EXPECT_EQ(scenario.runner.seed, 1u);
  EXPECT_EQ(scenario.controller.max_speed, 0.5);
  EXPECT_EQ(scenario.name, "seed1-max_speed0.5");
  // Another grid, another fingerprint.
  EXPECT_NE(load_suite_text("base: {}\nvary: {sim.seed: [1, 2]}\n", "other.yaml").fingerprint,
            suite.fingerprint);
}

TEST(Suite, ScenarioFilesAreEpisodesWithExtendsResolved) {
  const std::string yaml = "scenarios: [" + (kSource / "scenarios/reference-no-fov.yaml").string() +
                           "]\nvary: {sim.duration: [5]}\n";
  const Suite suite = load_suite_text(yaml, "files.yaml");
  ASSERT_EQ(suite.episodes.size(), 1u);
  const Episode& episode = suite.episodes[0];
  EXPECT_EQ(episode.id, "reference-no-fov-duration5");
  EXPECT_EQ(episode.yaml.find("extends"), std::string::npos);
  const Scenario scenario = load_episode(episode);
  EXPECT_FALSE(scenario.controller.enable_fov);        // the variant's own setting
  EXPECT_EQ(scenario.world.place("Platform2").x, 17);  // inherited from reference.yaml
  EXPECT_EQ(scenario.runner.duration, 5.0);
}

TEST(Suite, RelativeTrackPathsBecomeAbsolute) {
  // A scenario in one directory replays a track file beside it; the suite lives elsewhere.
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) / "cbfstl_suite_paths";
  std::filesystem::create_directories(dir / "scenes");
  std::ofstream(dir / "scenes/walk.txt") << "0 1 0 0\n10 1 0.4 0\n";
  std::ofstream(dir / "scenes/walk.yaml") << "pedestrians: {tracks: [{file: walk.txt}]}\n"
                                             "sim: {duration: 0.1}\n";
  const Suite suite = load_suite_text("scenarios: [scenes/walk.yaml]\n", "paths.yaml", dir);
  ASSERT_EQ(suite.episodes.size(), 1u);
  const std::string absolute =
      std::filesystem::absolute(dir / "scenes/walk.txt").lexically_normal().string();
  EXPECT_NE(suite.episodes[0].yaml.find("file: " + absolute), std::string::npos)
      << suite.episodes[0].yaml;
  const Scenario scenario = load_episode(suite.episodes[0]);
  EXPECT_EQ(scenario.crowd.size(), 1);
}

TEST(Suite, ShippedRealCrowdsSuiteIsValid) {
  const Suite suite = load_suite(kSource / "suites/real-crowds.yaml");
  std::map<std::string, int> per_scene;
  for (const Episode& episode : suite.episodes) ++per_scene[episode.parameters[0].second];
  ASSERT_EQ(per_scene.size(), 4u);
  for (const auto& [scene, count] : per_scene) EXPECT_GE(count, 40) << scene;
  // One episode per scene checked in full (the loader checked the pre-flight of all).
  std::set<std::string> seen;
  const std::map<std::string, std::string> files{{"eth", "biwi_eth.txt"},
                                                 {"hotel", "biwi_hotel.txt"},
                                                 {"zara01", "crowds_zara01.txt"},
                                                 {"students003", "students003.txt"}};
  for (const Episode& episode : suite.episodes) {
    const std::string& scene = episode.parameters[0].second;
    if (!seen.insert(scene).second) continue;
    expect_valid_guiding_episode(episode, kShared / "data/pedestrians" / files.at(scene), 12.0);
  }
}

}  // namespace
}  // namespace cbfstl::io
