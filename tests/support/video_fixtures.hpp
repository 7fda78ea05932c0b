#pragma once
// A small hand-written run directory (scene.json, trace.csv, people.csv) for the video tests:
// the files' agreed schema (docs/video.md, docs/outputs.md) written out literally, so that the
// video is tested against the contract, not against whatever the writer does today.
//
// The story, 4 s sampled every 0.1 s: the robot drives east along y = 1 from x = 1 at 2 m/s,
// heading 0; the user follows 1.2 m behind it, inside the FOV sector (fov.h1, fov.h2 > 0)
// until t = 2 s and outside it afterwards (fov.h1 < 0). Pedestrian p0 walks west along
// y = 5, present from t = 1 s. Task `reach` is active from t = 0.5 s and done (satisfied) at
// t = 3 s; task `stay` expires unmet at t = 3.5 s.

#include <filesystem>
#include <string>

namespace cbfstl::test {

struct VideoFixture {
  static constexpr double kDuration = 4.0;  // [s]
  static constexpr double kPeriod = 0.1;    // [s]
  static constexpr double kRobotRadius = 0.3;
  static constexpr double kUserLag = 1.2;  // user behind the robot [m]
  static constexpr double kFovLeavesAt = 2.0;
  static constexpr double kPedestrianAppearsAt = 1.0;
  // Positions at time t [s].
  static double robot_x(double t) { return 1.0 + 2.0 * t; }
  static constexpr double kRobotY = 1.0;
  static double pedestrian_x(double t) { return 9.0 - 1.0 * t; }
  static constexpr double kPedestrianY = 5.0;
};

/// scene.json's text for the fixture.
[[nodiscard]] std::string video_scene_json();
/// trace.csv's text for the fixture.
[[nodiscard]] std::string video_trace_csv();
/// people.csv's text for the fixture.
[[nodiscard]] std::string video_people_csv();

/// Writes the three files into `dir` (created if missing).
void write_video_fixture(const std::filesystem::path& dir);

/// A fresh empty directory under the system's temporary directory, named after the running
/// test; removed (with its content) when the object goes.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace cbfstl::test
