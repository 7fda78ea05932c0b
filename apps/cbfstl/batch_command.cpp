#include "batch_command.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "batch_merge.hpp"
#include "batch_output.hpp"
#include "batch_runner.hpp"
#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/atomic_file.hpp"
#include "cbfstl/io/scenario/suite.hpp"
#include "option_checks.hpp"

namespace cbfstl::app {
namespace {

struct BatchArguments {
  std::string suite;
  std::string out;
  int jobs = 0;
  bool keep_runs = false;
  std::string shard;
  std::string emit;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

int run_batch(const BatchArguments& args) {
  if (args.suite.empty())
    throw Error("batch: give a suite file (or `batch merge DIR... --out DIR`)");
  if (args.out.empty() && args.emit.empty()) throw Error("batch: give --out DIR and/or --emit DIR");
  const Shard shard = args.shard.empty() ? Shard{} : parse_shard(args.shard);
  // Everything is checked before anything is written.
  const io::Suite suite = io::load_suite(args.suite);
  std::vector<const io::Episode*> selected;
  for (std::size_t i = 0; i < suite.episodes.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) == shard.index - 1) {
      selected.push_back(&suite.episodes[i]);
    }
  }
  const SuiteStamp stamp{.suite = suite.name,
                         .fingerprint = suite.fingerprint,
                         .episodes = suite.episodes.size(),
                         .shard = shard.text()};
  const std::filesystem::path out = args.out;
  if (!out.empty()) check_out_dir(out, stamp);

  if (!args.emit.empty()) {
    const std::filesystem::path emit = args.emit;
    std::filesystem::create_directories(emit);
    for (const io::Episode* episode : selected) {
      io::write_file_atomically(emit / (episode->id + ".yaml"), episode->yaml);
    }
    fmt::print("wrote {} scenario files into {}\n", selected.size(), emit.string());
  }
  if (out.empty()) return 0;

  std::filesystem::create_directories(records_dir(out));
  io::write_file_atomically(out / "suite.json", suite_stamp_json(stamp));
  // Resume: an episode with a record is done, whatever its outcome.
  std::vector<const io::Episode*> pending;
  for (const io::Episode* episode : selected) {
    std::error_code ec;
    if (!std::filesystem::exists(episode_path(out, episode->id), ec)) pending.push_back(episode);
  }
  const std::size_t done_before = selected.size() - pending.size();
  if (done_before > 0) {
    fmt::print(stderr, "batch: {} of {} episodes already done in {}, {} to run\n", done_before,
               selected.size(), out.string(), pending.size());
  }
  BatchRunSettings settings;
  settings.out = out;
  settings.jobs = args.jobs > 0
                      ? args.jobs
                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  settings.keep_runs = args.keep_runs;
  const BatchRunCounts counts = run_episodes(pending, done_before, selected.size(), settings);
  if (counts.signal != 0) {
    fmt::print(stderr,
               "cbfstl batch: interrupted: {} of {} episodes done; the same command resumes\n",
               done_before + counts.ran, selected.size());
    return 128 + counts.signal;
  }
  const std::vector<io::EpisodeResult> results = read_episode_results(out);
  write_aggregates(out, stamp, results);
  std::size_t passed = 0;
  std::size_t errors = 0;
  for (const io::EpisodeResult& result : results) {
    errors += result.error.empty() ? 0 : 1;
    passed += result.summary.is_object() && result.summary.value("passed", false) ? 1 : 0;
  }
  fmt::print("suite {} ({}): {} episodes, {} passed, {} could not run; ran {} now\n", suite.name,
             shard.all() ? std::string("all") : "shard " + shard.text(), results.size(), passed,
             errors, counts.ran);
  for (const char* name : {"results.csv", "summary.json", "report.html"}) {
    fmt::print("wrote {}\n", (out / name).string());
  }
  return errors > 0 ? 1 : 0;
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BatchArguments>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run every episode of a suite (docs/suite.md) on worker threads and write results.csv, "
      "summary.json and report.html; a second invocation resumes.\n"
      "Exit code: 0 = every episode ran, 1 = some could not run, 2 = error, 128 + signal = "
      "interrupted.");
  cmd->add_option("suite", args->suite, "Suite file (YAML); see docs/suite.md");
  cmd->add_option("--out", args->out, "Output directory (created; resumed if it holds this suite)");
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads (default: all cores)")
      ->check(positive_count());
  cmd->add_flag("--keep-runs", args->keep_runs,
                "Also keep each run's files and report in DIR/runs/ID/");
  cmd->add_option("--shard", args->shard,
                  "Run only shard K of N: the episodes whose index (in id order) % N == K - 1");
  cmd->add_option("--emit", args->emit,
                  "Write each episode as a scenario file DIR/ID.yaml (cbfstl run reproduces it)");
  CLI::App* merge = cmd->add_subcommand(
      "merge", "Join the output directories of a suite's shards into one (same bytes as one run)");
  merge->add_option("dirs", args->merge_dirs, "Shard output directories")->required();
  merge->add_option("--out", args->merge_out, "Output directory")->required();
  cmd->callback([args, merge, &exit_code] {
    try {
      if (merge->parsed()) {
        std::vector<std::filesystem::path> dirs(args->merge_dirs.begin(), args->merge_dirs.end());
        exit_code = merge_batches(dirs, args->merge_out);
      } else {
        exit_code = run_batch(*args);
      }
    } catch (const std::exception& e) {
      fmt::print(stderr, "cbfstl batch: error: {}\n", e.what());
      exit_code = 2;
    }
  });
}

}  // namespace cbfstl::app
