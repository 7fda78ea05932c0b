#pragma once
// The output directory of `cbfstl batch` (docs/suite.md, "Outputs"): suite.json (which suite
// and shard the directory holds), episodes/ID.json (one record per finished episode, the
// commit point of that episode), runs/ID/ (with --keep-runs) and the aggregates results.csv,
// summary.json and report.html, built from the records only.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cbfstl/io/outputs/batch_results.hpp"
#include "cbfstl/io/scenario/suite.hpp"

namespace cbfstl::app {

/// Which slice of the episodes a run does: index % count == index_one_based - 1.
struct Shard {
  int index = 1;  ///< K, 1-based
  int count = 1;  ///< N
  [[nodiscard]] bool all() const noexcept { return count == 1; }
  /// `all` or `K/N`.
  [[nodiscard]] std::string text() const;
};

/// Parses `K/N` (1 <= K <= N); throws cbfstl::Error `--shard = TEXT: ...`.
[[nodiscard]] Shard parse_shard(const std::string& text);

/// What DIR/suite.json says.
struct SuiteStamp {
  std::string suite;
  std::string fingerprint;
  std::size_t episodes = 0;  ///< in the whole suite
  std::string shard;         ///< Shard::text()
};

[[nodiscard]] std::string suite_stamp_json(const SuiteStamp& stamp);
/// Reads DIR/suite.json; throws cbfstl::Error naming the file.
[[nodiscard]] SuiteStamp read_suite_stamp(const std::filesystem::path& dir);

/// Checks that `dir` may receive `stamp`'s results: absent, empty, or holding suite.json of the
/// same suite fingerprint and shard (a run to resume). Throws cbfstl::Error otherwise, e.g.
/// `out/suite.json: holds the results of another suite ...`. Writes nothing.
void check_out_dir(const std::filesystem::path& dir, const SuiteStamp& stamp);

/// DIR/episodes/: the episodes' records.
[[nodiscard]] std::filesystem::path records_dir(const std::filesystem::path& dir);

/// DIR/episodes/ID.json.
[[nodiscard]] std::filesystem::path episode_path(const std::filesystem::path& dir,
                                                 const std::string& id);

/// Every record in DIR/episodes/, sorted by id (parse errors name the file).
[[nodiscard]] std::vector<io::EpisodeResult> read_episode_results(const std::filesystem::path& dir);

/// Writes results.csv, summary.json and report.html of `results` (sorted by id) into `dir`,
/// each atomically; the report links the runs kept in dir/runs/.
void write_aggregates(const std::filesystem::path& dir, const SuiteStamp& stamp,
                      const std::vector<io::EpisodeResult>& results);

}  // namespace cbfstl::app
