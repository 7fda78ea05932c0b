#pragma once
// `cbfstl run [SCENARIO]`: simulates a scenario (the embedded reference scenario by default),
// monitors the executed trace and writes trace.csv, events.json and summary.json.

#include <CLI/CLI.hpp>

namespace cbfstl::app {

/// Registers the subcommand on `app`. When it runs, its exit code (0 = specification satisfied
/// and no safety violation, 1 = not, 2 = error) is stored in `exit_code`.
void add_run_command(CLI::App& app, int& exit_code);

}  // namespace cbfstl::app
