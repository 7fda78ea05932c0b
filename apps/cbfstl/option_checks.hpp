#pragma once
// Checks of numeric command-line options with the messages a person expects: CLI11's own
// (CLI::PositiveNumber) say `Value abc not in range 0 to 1.797...e+308` and convert nan. Each
// check runs on the text before CLI11 converts it, and accepts only what converts exactly.

#include <CLI/CLI.hpp>

namespace cbfstl::app {

/// A finite number of seconds > 0 (`--duration 30`); e.g. `--duration: 'abc' is not a number`.
[[nodiscard]] CLI::Validator positive_seconds();
/// A seed: an integer from 0 to 4294967295 (`--seed 7`).
[[nodiscard]] CLI::Validator seed_value();
/// A count >= 1 (`-j 4`).
[[nodiscard]] CLI::Validator positive_count();

}  // namespace cbfstl::app
