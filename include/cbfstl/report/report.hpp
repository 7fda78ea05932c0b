#pragma once
/// \file
/// report.html: one self-contained page (no network: script, styles and data inlined) that shows
/// a run: the verdict and the summary's checks, an animated top-down view of the scene, and the
/// time plots linked to it. The page's code lives in web/ and is compiled into the library at
/// build time; the run's data comes from its directory (run_files.hpp), so a report can always
/// be rebuilt from a run's files.

#include <filesystem>
#include <string>

#include "cbfstl/report/report_data.hpp"
#include "cbfstl/report/run_files.hpp"

namespace cbfstl::report {

/// The page for `files`.
[[nodiscard]] std::string report_html(const RunFiles& files, const ReportLimits& limits = {});

/// Reads the run directory `run_dir` (read_run_files) and writes its report to `out`
/// atomically (io::write_file_atomically). Throws cbfstl::Error naming the file at fault.
void write_report(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                  const ReportLimits& limits = {});

}  // namespace cbfstl::report
