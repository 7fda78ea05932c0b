#pragma once
/// \file
/// A run's outputs as typed data: what `cbfstl run` writes into its directory
/// (docs/outputs.md), held in memory. run_scenario() returns it for the run it made and writes
/// the files from it; read_run_data() reads the files back into the same fields, with the same
/// values (the CSV numbers are shortest round-trip text; a number a JSON file writes as null
/// reads back as none, +inf for an open task window, NaN for an event detail), so the report
/// and the video built from either are the same. The one reader of run directories: the
/// report and the video use it.

#include <filesystem>
#include <vector>

#include "cbfstl/io/analysis/events.hpp"
#include "cbfstl/io/analysis/summary.hpp"
#include "cbfstl/io/outputs/scene.hpp"
#include "cbfstl/stl/trace.hpp"

namespace cbfstl::io {

struct RunData {
  Scene scene;  ///< scene.json
  /// summary.json (default when not read, see RunDataParts). Read back, it holds what the file
  /// holds (summary_from_json says which few fields it does not).
  RunSummary summary;
  std::vector<Event> events;  ///< events.json (empty when not read)
  /// trace.csv. Always has the user.in_view column: a run directory written before the column
  /// existed gets it computed once from fov.h1, fov.h2 and user.distance with the scene's
  /// distance band (sim::user_in_view, sim::view_band), as the run computes it.
  stl::Trace trace;
  stl::Trace people;  ///< people.csv (same times as trace.csv)
};

/// Which files read_run_data() reads. A viewer of the motion (the video) needs only the scene
/// and the two traces; the report needs all five.
enum class RunDataParts {
  kAll,             ///< scene.json, summary.json, events.json, trace.csv, people.csv
  kSceneAndTraces,  ///< scene.json, trace.csv, people.csv
};

/// Reads and checks the run directory `dir`: every field of scene.json, summary.json and
/// events.json (cbfstl/io/outputs/scene_json.hpp, summary_json.hpp, events_json.hpp), a trace with
/// rows and the columns every run has (robot.x, robot.y, robot.theta, user.x, user.y,
/// user.distance, user.in_view or the FOV rows to compute it from, robot.speed, status), people.csv
/// with the columns of the scene's pedestrians at trace.csv's times. Throws cbfstl::Error naming
/// the file (and the line or the field for a malformed one), e.g. `out/scene.json: cannot open: No
/// such file or directory`, `out/summary.json:3: not valid JSON: ...`, `out/scene.json:
/// robot.radius: missing`, `out/trace.csv: no column 'robot.x'`, `out/people.csv:7: time 0.1
/// differs from trace.csv's 0.12 at the same row`.
[[nodiscard]] RunData read_run_data(const std::filesystem::path& dir,
                                    RunDataParts parts = RunDataParts::kAll);

/// The checks read_run_data() makes on the traces, on data already in memory (the typed fields
/// hold only what their readers accept); `dir` names the files in messages. Throws
/// cbfstl::Error as read_run_data() does.
void check_run_data(const RunData& data, const std::filesystem::path& dir);

}  // namespace cbfstl::io
