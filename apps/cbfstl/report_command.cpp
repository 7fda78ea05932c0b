#include "report_command.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <string>

#include "cbfstl/error.hpp"
#include "cbfstl/report/report.hpp"
#include "video_options.hpp"

namespace cbfstl::app {
namespace {

struct ReportArguments {
  std::string run_dir;
  std::string out;  // empty: RUN_DIR/report.html
  VideoArguments video;
};

int report(const ReportArguments& args) {
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path(args.run_dir) / "report.html"
                                        : std::filesystem::path(args.out);
  check_video_target(args.video);  // before the report, which can take seconds on large runs
  report::write_report(args.run_dir, out);
  fmt::print("wrote {} ({:.1f} MB)\n", out.string(),
             static_cast<double>(std::filesystem::file_size(out)) / 1e6);
  write_video_if_requested(args.run_dir, args.video);
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArguments>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Rebuild report.html from a run directory (what `cbfstl run --out DIR` wrote: trace.csv, "
      "people.csv, events.json, summary.json, scene.json). The report is one self-contained "
      "page: open it in a browser, no network needed.\n"
      "Exit code: 0 = written, 2 = error (a missing or malformed file is named).");
  cmd->add_option("run_dir", args->run_dir, "Run directory")->required();
  cmd->add_option("--out", args->out, "Report file (default: RUN_DIR/report.html)");
  add_video_options(cmd, args->video);
  cmd->callback([args, &exit_code] {
    try {
      exit_code = report(*args);
    } catch (const std::exception& e) {
      fmt::print(stderr, "cbfstl report: error: {}\n", e.what());
      exit_code = 2;
    }
  });
}

}  // namespace cbfstl::app
