#include "support/video_fixtures.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace cbfstl::test {
namespace {

namespace fs = std::filesystem;
using F = VideoFixture;

int sample_count() { return static_cast<int>(std::lround(F::kDuration / F::kPeriod)) + 1; }
double sample_time(int k) { return k * F::kPeriod; }

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::string video_scene_json() {
  return R"json({
  "format": "cbfstl-scene/1",
  "scenario": "video-fixture",
  "world": {
    "walls": [{"a": [0, 0], "b": [12, 0]}, {"a": [12, 0], "b": [12, 7]},
              {"a": [12, 7], "b": [0, 7]}, {"a": [0, 7], "b": [0, 0]}],
    "discs": [{"center": [6, 3.2], "radius": 0.5}],
    "polygons": [[[2, 4.5], [3, 4.5], [3, 5.5], [2, 5.5]]],
    "places": [{"name": "Home", "x": 10.5, "y": 3, "theta": 1.5707963267948966}],
    "regions": [{"name": "Zone", "vertices": [[9, 4], [11.5, 4], [11.5, 6], [9, 6]]}],
    "bounds": {"min": [0, 0], "max": [12, 7]}
  },
  "robot": {"model": "omni3", "radius": 0.3, "obstacle_margin": 0.1, "person_margin": 0.2,
            "max_speed": 2.5, "wheel_limit": 30, "num_inputs": 3},
  "user": {"radius": 0.25, "detection_range": 3},
  "fov": {"enabled": true, "width": 1.5707963267948966, "bearing": 3.141592653589793,
          "distance_band": true, "min_distance": 0.6, "max_distance": 3},
  "pedestrians": [{"name": "p0", "radius": 0.25}],
  "tasks": [{"name": "reach", "text": "eventually[0,3] (dist(robot, Home) < 0.3)",
             "window": [0, 3]},
            {"name": "stay", "text": "always[1,inf) (robot.x < 2)", "window": [1, null]}],
  "spec_start": 0,
  "sim": {"dt": 0.1, "duration": 4, "seed": 1}
}
)json";
}

std::string video_trace_csv() {
  std::ostringstream out;
  out << "time,robot.x,robot.y,robot.theta,robot.speed,robot.vx,robot.vy,robot.omega,"
         "user.x,user.y,user.vx,user.vy,user.heading,user.distance,user.detected,user.in_view,"
         "fov.h1,fov.h2,status,spec_clock,"
         "task.reach.active,task.reach.gamma,task.reach.robustness,task.reach.done,"
         "task.stay.active,task.stay.gamma,task.stay.robustness,task.stay.done\n";
  for (int k = 0; k < sample_count(); ++k) {
    const double t = sample_time(k);
    const bool in_view = t < F::kFovLeavesAt;
    const bool reach_done = t >= 3.0 - 1e-9;
    const bool stay_done = t >= 3.5 - 1e-9;
    out << t << ',' << F::robot_x(t) << ',' << F::kRobotY << ",0,2,2,0,0,"
        << F::robot_x(t) - F::kUserLag << ',' << F::kRobotY << ",2,0,0," << F::kUserLag << ",1,"
        << (in_view ? 1 : 0) << ',' << (in_view ? 0.8 : -0.5) << ",0.8," << (in_view ? 0 : 1) << ','
        << t << ',' << (t >= 0.5 && !reach_done ? 1 : 0) << ",-1," << (reach_done ? 0.2 : -1.0)
        << ',' << (reach_done ? 1 : 0) << ',' << (t >= 1.0 && !stay_done ? 1 : 0) << ",-inf,"
        << (stay_done ? -0.4 : 0.1) << ',' << (stay_done ? 1 : 0) << '\n';
  }
  return out.str();
}

std::string video_people_csv() {
  std::ostringstream out;
  out << "time,p0.x,p0.y,p0.vx,p0.vy,p0.present\n";
  for (int k = 0; k < sample_count(); ++k) {
    const double t = sample_time(k);
    const bool present = t >= F::kPedestrianAppearsAt - 1e-9;
    // Before it appears, an absent pedestrian sits at its first known position.
    const double x = F::pedestrian_x(present ? t : F::kPedestrianAppearsAt);
    out << t << ',' << x << ',' << F::kPedestrianY << ",-1,0," << (present ? 1 : 0) << '\n';
  }
  return out.str();
}

void write_video_fixture(const fs::path& dir) {
  fs::create_directories(dir);
  write_text(dir / "scene.json", video_scene_json());
  write_text(dir / "trace.csv", video_trace_csv());
  write_text(dir / "people.csv", video_people_csv());
}

ScratchDir::ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name =
      info != nullptr ? std::string(info->test_suite_name()) + "_" + info->name() : "scratch";
  path_ = fs::temp_directory_path() / ("cbfstl_video_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace cbfstl::test

// LeakSanitizer's built-in suppressions for the video tests (read only in sanitizer builds; an
// unused function otherwise). Here, not in a file of its own, because a static library's
// member is linked only when something uses it, and every rendering test uses the fixture.
// Fontconfig, which Cairo's text drawing uses to find the font, keeps pattern caches it never
// frees: fontconfig's, not a leak of ours.
extern "C" const char* __lsan_default_suppressions();  // NOLINT: the sanitizer's hook
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
