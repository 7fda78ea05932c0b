#pragma once
// `cbfstl monitor`: robustness of a specification over a trace CSV.

#include <CLI/CLI.hpp>

namespace cbfstl::app {

/// Registers the subcommand on `app`. When it runs, its exit code (0 satisfied, 1 violated,
/// 2 error) is stored in `exit_code`.
void add_monitor_command(CLI::App& app, int& exit_code);

}  // namespace cbfstl::app
