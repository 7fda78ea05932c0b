#pragma once
/// \file
/// A run's verdict (cbfstl/io/analysis/summary.hpp) as summary.json (keys in docs/outputs.md) and
/// as the short text the CLI prints.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cbfstl/io/analysis/summary.hpp"

namespace cbfstl::io {

/// summary.json: keys in a fixed order, numbers finite or null (null: infinite or undefined),
/// two-space indented, ending with a newline.
[[nodiscard]] std::string summary_json(const RunSummary& summary);

/// The same as a JSON document (summary_json() is its text), for callers that keep the values:
/// the batch's episode records, the run's data for the report.
[[nodiscard]] nlohmann::ordered_json summary_document(const RunSummary& summary);

/// summary_json into `path`, atomically (write_file_atomically).
void write_summary_json(const std::filesystem::path& path, const RunSummary& summary);

/// The summary of a parsed summary.json: every value the file holds (the derived `passed` and
/// `expect.met` are derived again by summary_document). A null number reads as the field's
/// "none": +inf for the clearances, the nearest person, the speed cap and the guiding phase's
/// end, NaN otherwise. What the file does not hold stays at its default: the path's
/// reach_done, a contact's start_step and onset_clearance, the guided user's phase_steps and
/// in_view_steps (the file has their ratio, metrics.in_view_ratio). Throws cbfstl::Error naming
/// the file (`name`), the field and the value, e.g.
/// `run/summary.json: safety.collisions = -1: must be >= 0`.
[[nodiscard]] RunSummary summary_from_json(const nlohmann::ordered_json& document,
                                           const std::string& name);

/// A few lines for the terminal: verdict, robustness per conjunct and task, safety, speed,
/// view ratio, controller statistics. Ends with a newline.
[[nodiscard]] std::string summary_text(const RunSummary& summary);

}  // namespace cbfstl::io
