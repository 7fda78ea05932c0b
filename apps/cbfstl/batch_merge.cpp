#include "batch_merge.hpp"

#include <fmt/core.h>

#include <fstream>
#include <map>
#include <sstream>

#include "batch_output.hpp"
#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/atomic_file.hpp"

namespace cbfstl::app {

int merge_batches(const std::vector<std::filesystem::path>& dirs,
                  const std::filesystem::path& out) {
  if (dirs.empty()) throw Error("batch merge: no directory to merge");
  // Everything is read and checked before anything is written.
  SuiteStamp merged = read_suite_stamp(dirs.front());
  merged.shard = Shard{}.text();
  struct Record {
    std::string text;
    std::filesystem::path dir;
  };
  std::map<std::string, Record> records;
  for (const std::filesystem::path& dir : dirs) {
    const SuiteStamp stamp = read_suite_stamp(dir);
    if (stamp.fingerprint != merged.fingerprint) {
      throw Error((dir / "suite.json").string() + ": another suite ('" + stamp.suite +
                  "', fingerprint " + stamp.fingerprint + ") than " +
                  (dirs.front() / "suite.json").string() + " ('" + merged.suite + "', " +
                  merged.fingerprint + ")");
    }
    for (const io::EpisodeResult& result : read_episode_results(dir)) {
      if (records.count(result.id) != 0) continue;  // a shard run twice: the same record
      std::ifstream in(episode_path(dir, result.id), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      records.emplace(result.id, Record{text.str(), dir});
    }
  }
  check_out_dir(out, merged);

  std::filesystem::create_directories(records_dir(out));
  io::write_file_atomically(out / "suite.json", suite_stamp_json(merged));
  for (const auto& [id, record] : records) {
    const std::filesystem::path run = record.dir / "runs" / id;
    std::error_code ec;
    if (std::filesystem::is_directory(run, ec) &&
        !std::filesystem::equivalent(record.dir, out, ec)) {
      std::filesystem::create_directories(out / "runs" / id);
      std::filesystem::copy(run, out / "runs" / id,
                            std::filesystem::copy_options::recursive |
                                std::filesystem::copy_options::overwrite_existing);
    }
    // The record last: it commits the episode, as in a run (and its name is synced with the
    // others', as in a run).
    io::write_file_atomically_unsynced_name(episode_path(out, id), record.text);
  }
  io::sync_directory(records_dir(out));
  const std::vector<io::EpisodeResult> results = read_episode_results(out);
  write_aggregates(out, merged, results);
  fmt::print("merged {} of {} episodes of suite {} into {}\n", results.size(), merged.episodes,
             merged.suite, out.string());
  if (results.size() < merged.episodes) {
    fmt::print(stderr, "cbfstl batch merge: {} episodes missing (a shard not run or not given)\n",
               merged.episodes - results.size());
    return 1;
  }
  return 0;
}

}  // namespace cbfstl::app
