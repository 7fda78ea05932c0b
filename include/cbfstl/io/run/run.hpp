#pragma once
/// \file
/// One whole run of a scenario: build the robot, controller, crowd and mission from a loaded
/// scenario, simulate, monitor the executed trace against the specification, and write
/// trace.csv, events.json, summary.json, scene.json and people.csv (each atomically) into the
/// output directory. The outcome also holds those outputs in memory (RunData), so that the
/// report and the video can be made without reading the files back.
/// run_scenario() is four stages, build, simulate, evaluate, write (src/io/run_stages.hpp); it
/// starts no thread of its own (RunOptions::run_jobs). `cbfstl run` is a thin shell over it.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/io/analysis/summary.hpp"
#include "cbfstl/io/outputs/run_data.hpp"
#include "cbfstl/io/scenario/scenario.hpp"
#include "cbfstl/sim/trace.hpp"

namespace cbfstl::io {

struct RunOptions {
  /// Where the outputs go; created if missing.
  std::filesystem::path out_dir = "cbfstl-out";
  std::optional<std::uint32_t> seed;  ///< overrides sim.seed
  std::optional<double> duration;     ///< overrides sim.duration [s]
  /// Also write every step's QP (H, f, rows, cones, answer) as JSON lines (empty = no).
  std::filesystem::path dump_qp;
  /// Profile the controller: measure each step's wall-clock time (sim.record_step_time allowing)
  /// and write it, as trace.csv's step_time_us column and summary.json's
  /// controller.step_time_us percentiles (`cbfstl run --profile`). Off by default, so that
  /// the same scenario and seed give byte-identical outputs; step times are the only
  /// non-deterministic values.
  bool step_time_column = false;
  /// Write the output files (and call extra_output). False: nothing is written; the outcome
  /// holds the summary, data.trace and data.summary only (`cbfstl batch` without --keep-runs).
  bool write_files = true;
  /// Called once with the run's data, all of it final, as one more job of the writing beside
  /// the five files (`cbfstl run` builds report.html here); it must not expect any of them to
  /// exist yet. An exception from it propagates once every file is complete.
  std::function<void(const RunData&)> extra_output;
  /// Runs the writing's independent jobs (one per file, then extra_output): it must run each
  /// to its end or its failure, and return (or rethrow the first failure) only when all have
  /// ended, so that every file is complete or absent. Empty: one after the other, on the
  /// calling thread. `cbfstl run` runs them on threads of its own.
  std::function<void(std::span<const std::function<void()>>)> run_jobs;
  /// Asked once the simulation is done, before anything is written into out_dir: false
  /// cancels the writing (the outcome says `cancelled`, nothing is written). `cbfstl run`
  /// answers it under the lock its signal handling takes, so that a run it abandons cannot
  /// start writing.
  std::function<bool()> may_write;
};

struct RunOutcome {
  RunSummary summary;
  std::vector<std::string> preflight;  ///< the pre-flight report's lines (errors first)
  bool preflight_ok = true;
  std::vector<std::filesystem::path> written;  ///< the files written, in order
  long qp_lines = 0;                           ///< QPs written to dump_qp
  bool cancelled = false;                      ///< RunOptions::may_write said no
  /// What the files hold, as read_run_data(out_dir) would read it back (data.summary is a
  /// copy of `summary`).
  RunData data;
  [[nodiscard]] bool passed() const noexcept { return io::passed(summary); }
};

/// Runs `scenario` with `options`. Throws cbfstl::Error for anything that stops the run
/// (unsupported setting, unwritable output); the outputs are then left as they were.
[[nodiscard]] RunOutcome run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace cbfstl::io
