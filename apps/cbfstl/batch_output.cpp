#include "batch_output.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/atomic_file.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"

namespace cbfstl::app {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kStampFormat = "cbfstl-batch/1";

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string Shard::text() const {
  return all() ? std::string("all") : std::to_string(index) + "/" + std::to_string(count);
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    shard.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing text");
    shard.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw Error("--shard = " + text + ": expected K/N, e.g. 2/4");
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw Error("--shard = " + text + ": needs 1 <= K <= N");
  }
  return shard;
}

std::string suite_stamp_json(const SuiteStamp& stamp) {
  Json json;
  json["format"] = kStampFormat;
  json["suite"] = stamp.suite;
  json["fingerprint"] = stamp.fingerprint;
  json["episodes"] = stamp.episodes;
  json["shard"] = stamp.shard;
  return json.dump(2) + "\n";
}

SuiteStamp read_suite_stamp(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "suite.json";
  SuiteStamp stamp;
  try {
    const Json json = Json::parse(read_text(path));
    if (!json.is_object() || !json.contains("format") || json["format"] != kStampFormat)
      throw Error("not a " + std::string(kStampFormat) + " file");
    stamp.suite = json.at("suite").get<std::string>();
    stamp.fingerprint = json.at("fingerprint").get<std::string>();
    stamp.episodes = json.at("episodes").get<std::size_t>();
    stamp.shard = json.at("shard").get<std::string>();
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(path.string() + ": not a batch's suite.json: " + e.what());
  }
  return stamp;
}

void check_out_dir(const std::filesystem::path& dir, const SuiteStamp& stamp) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(dir.string() + ": not a directory");
  if (!std::filesystem::exists(dir / "suite.json", ec)) {
    if (std::filesystem::is_empty(dir, ec)) return;
    throw Error(dir.string() +
                ": not empty and holds no suite.json (not a batch output): use another --out");
  }
  const SuiteStamp found = read_suite_stamp(dir);
  if (found.fingerprint != stamp.fingerprint) {
    throw Error((dir / "suite.json").string() + ": holds the results of another suite ('" +
                found.suite + "', fingerprint " + found.fingerprint + "; this suite '" +
                stamp.suite + "' is " + stamp.fingerprint + "): use another --out");
  }
  if (found.shard != stamp.shard) {
    throw Error((dir / "suite.json").string() + ": holds shard " + found.shard +
                " of this suite, not " + stamp.shard + ": use another --out");
  }
}

std::filesystem::path records_dir(const std::filesystem::path& dir) { return dir / "episodes"; }

std::filesystem::path episode_path(const std::filesystem::path& dir, const std::string& id) {
  return records_dir(dir) / (id + ".json");
}

std::vector<io::EpisodeResult> read_episode_results(const std::filesystem::path& dir) {
  std::vector<io::EpisodeResult> results;
  const std::filesystem::path episodes = records_dir(dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(episodes, ec)) return results;
  for (const auto& entry : std::filesystem::directory_iterator(episodes)) {
    const std::filesystem::path& path = entry.path();
    // Only complete records: a temporary file of an interrupted write is not one.
    if (path.extension() != ".json" ||
        path.filename().string().find(".tmp.") != std::string::npos) {
      continue;
    }
    results.push_back(io::parse_episode_result(read_text(path), path.string()));
  }
  std::sort(results.begin(), results.end(),
            [](const io::EpisodeResult& a, const io::EpisodeResult& b) { return a.id < b.id; });
  return results;
}

void write_aggregates(const std::filesystem::path& dir, const SuiteStamp& stamp,
                      const std::vector<io::EpisodeResult>& results) {
  std::set<std::string> linked;
  std::error_code ec;
  for (const io::EpisodeResult& result : results) {
    if (std::filesystem::exists(dir / "runs" / result.id / "report.html", ec)) {
      linked.insert(result.id);
    }
  }
  io::write_file_atomically(dir / "results.csv", io::results_csv(results));
  io::write_file_atomically(dir / "summary.json",
                            io::batch_summary_json(stamp.suite, stamp.fingerprint, results));
  io::write_file_atomically(dir / "report.html",
                            io::batch_report_html(stamp.suite, stamp.fingerprint, results, linked));
}

}  // namespace cbfstl::app
