#pragma once
// `cbfstl report RUN_DIR [--out FILE]`: rebuilds report.html from a run directory's files
// (trace.csv, people.csv, events.json, summary.json, scene.json).

#include <CLI/CLI.hpp>

namespace cbfstl::app {

/// Registers the subcommand on `app`. When it runs, its exit code (0 = written, 2 = error) is
/// stored in `exit_code`.
void add_report_command(CLI::App& app, int& exit_code);

}  // namespace cbfstl::app
