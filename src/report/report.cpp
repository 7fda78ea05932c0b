#include "cbfstl/report/report.hpp"

#include "cbfstl/error.hpp"
#include "cbfstl/io/atomic_file.hpp"
#include "report/report_template.hpp"

namespace cbfstl::report {

std::string report_html(const RunFiles& files, const ReportLimits& limits) {
  const std::string_view page = internal::report_template();
  const std::size_t at = page.find(internal::kRunDataMarker);
  if (at == std::string_view::npos ||
      page.find(internal::kRunDataMarker, at + 1) != std::string_view::npos) {
    throw Error("report template: the run-data marker must occur exactly once (build error)");
  }
  const std::string data = report_data_json(files, limits);
  std::string html;
  html.reserve(page.size() + data.size());
  html.append(page.substr(0, at));
  html.append(data);
  html.append(page.substr(at + internal::kRunDataMarker.size()));
  return html;
}

void write_report(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                  const ReportLimits& limits) {
  const RunFiles files = read_run_files(run_dir);
  io::write_file_atomically(out, report_html(files, limits));
}

}  // namespace cbfstl::report
