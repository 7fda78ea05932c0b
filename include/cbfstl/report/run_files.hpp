#pragma once
/// \file
/// A run directory read back: the five files `cbfstl run` writes (trace.csv, people.csv,
/// events.json, summary.json, scene.json; docs/outputs.md), checked enough that the report can
/// rely on them. Everything the report shows comes from these files, so `cbfstl report DIR`
/// rebuilds exactly the report `cbfstl run` wrote.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cbfstl/stl/trace.hpp"

namespace cbfstl::report {

struct RunFiles {
  nlohmann::json scene;    ///< scene.json (format cbfstl-scene/1)
  nlohmann::json summary;  ///< summary.json
  nlohmann::json events;   ///< events.json (an array)
  stl::Trace trace;        ///< trace.csv
  stl::Trace people;       ///< people.csv (same times as trace.csv)
};

/// Reads and checks the run directory `dir`. Throws cbfstl::Error naming the file (and the line
/// for a malformed one), e.g. `out/scene.json: cannot open: No such file or directory`,
/// `out/summary.json:3: not valid JSON: ...`, `out/trace.csv: no column 'robot.x'`,
/// `out/people.csv:7: time 0.1 differs from trace.csv's 0.12 at the same row`.
[[nodiscard]] RunFiles read_run_files(const std::filesystem::path& dir);

}  // namespace cbfstl::report
