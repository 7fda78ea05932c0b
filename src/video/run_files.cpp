#include "cbfstl/video/run_files.hpp"

#include "cbfstl/error.hpp"

namespace cbfstl::video {
namespace {

// Looks columns up by name in one trace; errors name the file.
class Columns {
 public:
  Columns(const stl::Trace& trace, const std::string& file) : trace_(trace), file_(file) {}

  [[nodiscard]] std::span<const double> operator()(const std::string& name) const {
    const auto index = trace_.find(name);
    if (!index) throw Error(file_ + ": no column '" + name + "' (the video draws it)");
    return trace_.column(*index);
  }

 private:
  const stl::Trace& trace_;
  const std::string& file_;
};

}  // namespace

RunFiles::RunFiles(io::Scene scene, stl::Trace trace, stl::Trace people,
                   const std::string& trace_name, const std::string& people_name)
    : scene_(std::move(scene)), trace_(std::move(trace)), people_(std::move(people)) {
  if (trace_.empty()) throw Error(trace_name + ": no samples: nothing to draw");
  const Columns column(trace_, trace_name);
  RunSignals& s = signals_;
  s.time = trace_.times();
  s.robot_x = column("robot.x");
  s.robot_y = column("robot.y");
  s.robot_theta = column("robot.theta");
  s.robot_vx = column("robot.vx");
  s.robot_vy = column("robot.vy");
  s.user_x = column("user.x");
  s.user_y = column("user.y");
  s.user_heading = column("user.heading");
  s.user_detected = column("user.detected");
  s.fov_h1 = column("fov.h1");
  s.fov_h2 = column("fov.h2");
  s.user_distance = column("user.distance");
  s.user_in_view = column("user.in_view");
  s.spec_clock = column("spec_clock");
  s.status = column("status");
  for (const io::SceneTask& task : scene_.tasks) {
    const std::string prefix = "task." + task.name + ".";
    s.tasks.push_back(
        {column(prefix + "active"), column(prefix + "done"), column(prefix + "robustness")});
  }

  if (!scene_.pedestrians.empty() && people_.empty()) {
    throw Error(people_name + ": no samples, but the scene has " +
                std::to_string(scene_.pedestrians.size()) + " pedestrians");
  }
  const Columns person(people_, people_name);
  s.people_time = people_.times();
  for (const io::ScenePedestrian& p : scene_.pedestrians) {
    const std::string prefix = p.name + ".";
    s.pedestrians.push_back({person(prefix + "x"), person(prefix + "y"), person(prefix + "vx"),
                             person(prefix + "vy"), person(prefix + "present")});
  }
}

RunFiles::RunFiles(io::RunData run, const std::filesystem::path& dir)
    : RunFiles(std::move(run.scene), std::move(run.trace), std::move(run.people),
               (dir / "trace.csv").string(), (dir / "people.csv").string()) {}

RunFiles load_run_files(const std::filesystem::path& dir) {
  return RunFiles(io::read_run_data(dir, io::RunDataParts::kSceneAndTraces), dir);
}

}  // namespace cbfstl::video
