#include "batch_runner.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "batch_output.hpp"
#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/atomic_file.hpp"
#include "cbfstl/io/outputs/batch_results.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "cbfstl/io/run/run.hpp"
#include "cbfstl/report/report.hpp"
#include "stop_signals.hpp"

namespace cbfstl::app {
namespace {

/// How long a committed record's name may wait for its directory's fsync.
constexpr std::chrono::seconds kSyncInterval{1};

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02}", s / 60, s % 60);
}

// Runs one episode and commits its record.
io::EpisodeResult run_one(const io::Episode& episode, const BatchRunSettings& settings) {
  io::EpisodeResult result;
  try {
    const io::Scenario scenario = io::load_episode(episode);
    io::RunOptions options;
    options.write_files = settings.keep_runs;
    if (settings.keep_runs) {
      options.out_dir = settings.out / "runs" / episode.id;
      options.extra_output = [&](const io::RunData& data) {
        report::write_report(data, options.out_dir / "report.html");
      };
    }
    const io::RunOutcome outcome = io::run_scenario(scenario, options);
    result.id = episode.id;
    result.group = episode.group;
    result.parameters = episode.parameters;
    result.summary = io::summary_document(outcome.summary);  // the values, not their text
    result.preflight = outcome.preflight;
  } catch (const std::exception& e) {
    result = io::failed_episode(episode, e.what());
  }
  // The record is complete on disk before its name appears; the name is made durable by the
  // directory syncs of run_episodes (a directory fsync per record cost about as much CPU time
  // as the record's own fsync, and about a second of wall time per 320 records).
  io::write_file_atomically_unsynced_name(episode_path(settings.out, episode.id),
                                          io::episode_result_json(result));
  return result;
}

}  // namespace

BatchRunCounts run_episodes(const std::vector<const io::Episode*>& pending, std::size_t done_before,
                            std::size_t total, const BatchRunSettings& settings) {
  const StopSignals signals;
  std::mutex mutex;
  std::condition_variable changed;
  BatchRunCounts counts;
  std::exception_ptr fatal;
  std::atomic<std::size_t> next{0};
  const int jobs = std::max(1, std::min(settings.jobs, static_cast<int>(pending.size())));
  int workers = pending.empty() ? 0 : jobs;

  const auto worker = [&] {
    while (StopSignals::received() == 0) {
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) break;
      try {
        const io::EpisodeResult result = run_one(*pending[i], settings);
        const std::lock_guard lock(mutex);
        ++counts.ran;
        const bool error = !result.error.empty();
        counts.errors += error ? 1 : 0;
        counts.failed += error || !result.summary.value("passed", false) ? 1 : 0;
      } catch (...) {
        // A record that cannot be written: stop everyone, report it once.
        const std::lock_guard lock(mutex);
        if (!fatal) fatal = std::current_exception();
        next = pending.size();
      }
      changed.notify_all();
    }
    const std::lock_guard lock(mutex);
    --workers;
    changed.notify_all();
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < workers; ++j) threads.emplace_back(worker);

  // Progress: rewritten in place on a terminal, a plain line now and then otherwise.
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto interval = tty ? std::chrono::milliseconds(250) : std::chrono::seconds(10);
  const auto start = std::chrono::steady_clock::now();
  const auto line = [&] {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string eta = counts.ran == 0
                                ? std::string("?")
                                : clock_text(elapsed / static_cast<double>(counts.ran) *
                                             static_cast<double>(pending.size() - counts.ran));
    return fmt::format("batch: {}/{} done, {} failed, elapsed {}, ETA {}", done_before + counts.ran,
                       total, counts.failed, clock_text(elapsed), eta);
  };
  // The records' names are made durable (against a power loss; a killed process loses no
  // renamed record) at most once per kSyncInterval while the episodes run, and at the end.
  const std::filesystem::path records = records_dir(settings.out);
  {
    std::unique_lock lock(mutex);
    auto printed = start;
    auto synced = start;
    std::size_t synced_ran = 0;
    while (workers > 0) {
      if (tty) fmt::print(stderr, "\r{}\x1b[K", line());
      changed.wait_for(lock, interval);
      const auto now = std::chrono::steady_clock::now();
      if (!tty && workers > 0 && now - printed >= interval) {
        fmt::print(stderr, "{}\n", line());
        printed = now;
      }
      if (counts.ran != synced_ran && now - synced >= kSyncInterval) {
        synced_ran = counts.ran;
        synced = now;
        lock.unlock();
        io::sync_directory(records);
        lock.lock();
      }
    }
  }
  for (std::thread& thread : threads) thread.join();
  io::sync_directory(records);
  if (tty) {
    fmt::print(stderr, "\r{}\x1b[K\n", line());
  } else {
    fmt::print(stderr, "{}\n", line());
  }
  if (fatal) std::rethrow_exception(fatal);
  counts.signal = StopSignals::received();
  return counts;
}

}  // namespace cbfstl::app
