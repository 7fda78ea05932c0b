#pragma once
// `cbfstl validate FILE`: loads a scenario, compiles its specification and runs the STL
// pre-flight check, without running the simulation.

#include <CLI/CLI.hpp>

namespace cbfstl::app {

/// Registers the subcommand on `app`. When it runs, its exit code (0 valid, 1 valid but the
/// pre-flight check fails, 2 error) is stored in `exit_code`.
void add_validate_command(CLI::App& app, int& exit_code);

}  // namespace cbfstl::app
