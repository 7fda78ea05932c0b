#pragma once
/// \file
/// A run as the video draws it: the typed scene (io::Scene), trace.csv (robot, user, FOV rows,
/// the user's view, task columns) and people.csv (pedestrians), with every column the renderer
/// draws looked up once, so that a missing one is reported before any frame is drawn. The run comes
/// as io::RunData: read from a directory by io::read_run_data (load_run_files), or the one `cbfstl
/// run` has just written (io::RunOutcome::data), so the files are not read back.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/io/outputs/run_data.hpp"
#include "cbfstl/io/outputs/scene.hpp"
#include "cbfstl/stl/trace.hpp"

namespace cbfstl::video {

/// The trace.csv columns of one task of io::Scene::tasks.
struct TaskSignals {
  std::span<const double> active, done, robustness;
};

/// The people.csv columns of one pedestrian of io::Scene::pedestrians.
struct PedestrianSignals {
  std::span<const double> x, y, vx, vy, present;
};

/// The columns the renderer draws (docs/outputs.md): spans into the traces of RunFiles.
struct RunSignals {
  std::span<const double> time;  ///< trace.csv sample times [s]
  std::span<const double> robot_x, robot_y, robot_theta;
  std::span<const double> robot_vx, robot_vy;  ///< body frame [m/s]
  std::span<const double> user_x, user_y, user_heading;
  std::span<const double> user_detected;
  std::span<const double> fov_h1, fov_h2;      ///< both >= 0 iff the user is in the sector
  std::span<const double> user_distance;       ///< robot centre to user [m]
  std::span<const double> user_in_view;        ///< 1 when the user is in view (the run's)
  std::span<const double> spec_clock;          ///< -inf before detection
  std::span<const double> status;              ///< control::StepStatus code
  std::vector<TaskSignals> tasks;              ///< in io::Scene::tasks order
  std::span<const double> people_time;         ///< people.csv sample times [s]
  std::vector<PedestrianSignals> pedestrians;  ///< in io::Scene::pedestrians order
};

/// The loaded files. Not copyable: `signals` points into `trace` and `people`.
class RunFiles {
 public:
  /// Binds the columns. Throws cbfstl::Error naming the file and the missing column, e.g.
  /// `run/trace.csv: no column 'fov.h1' (the renderer needs it)`, or an empty trace.
  /// `trace_name` and `people_name` stand for the files in messages.
  RunFiles(io::Scene scene, stl::Trace trace, stl::Trace people, const std::string& trace_name,
           const std::string& people_name);
  /// The same for `run`, the outputs of the run directory `dir` (which names the files in
  /// messages); takes over its traces.
  RunFiles(io::RunData run, const std::filesystem::path& dir);
  RunFiles(const RunFiles&) = delete;
  RunFiles& operator=(const RunFiles&) = delete;
  RunFiles(RunFiles&&) noexcept = default;  // moving the traces keeps their buffers
  RunFiles& operator=(RunFiles&&) noexcept = default;

  [[nodiscard]] const io::Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const RunSignals& signals() const noexcept { return signals_; }
  /// Whether the user is in view at trace row `row`: trace.csv's user.in_view, as the run
  /// recorded it (the metrics' definition, sim::user_view).
  [[nodiscard]] bool user_in_view(std::size_t row) const noexcept {
    return signals_.user_in_view[row] != 0.0;
  }
  /// First and last trace sample times [s].
  [[nodiscard]] double start_time() const noexcept { return signals_.time.front(); }
  [[nodiscard]] double end_time() const noexcept { return signals_.time.back(); }

 private:
  io::Scene scene_;
  stl::Trace trace_;
  stl::Trace people_;
  RunSignals signals_;
};

/// Reads DIR/scene.json, DIR/trace.csv and DIR/people.csv (io::read_run_data; errors name the
/// file).
[[nodiscard]] RunFiles load_run_files(const std::filesystem::path& dir);

}  // namespace cbfstl::video
