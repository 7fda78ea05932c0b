// Stage 4 of a run (io/run/run_stages.hpp): the files, as independent jobs. Each file is written
// atomically (cbfstl/io/outputs/atomic_file.hpp), so whichever job fails, every file is complete or
// absent.

#include <exception>

#include "cbfstl/io/outputs/atomic_file.hpp"
#include "cbfstl/io/outputs/events_json.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "cbfstl/io/outputs/trace_csv_writer.hpp"
#include "io/run/run_stages.hpp"

namespace cbfstl::io::internal {

void run_jobs_in_order(std::span<const std::function<void()>> jobs) {
  std::exception_ptr first;
  for (const std::function<void()>& job : jobs) {
    try {
      job();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

void write_run(EvaluatedRun& evaluated, const RunOptions& options) {
  std::filesystem::create_directories(options.out_dir);
  const std::filesystem::path trace_path = options.out_dir / "trace.csv";
  const std::filesystem::path events_path = options.out_dir / "events.json";
  const std::filesystem::path summary_path = options.out_dir / "summary.json";
  const std::filesystem::path scene_path = options.out_dir / "scene.json";
  const std::filesystem::path people_path = options.out_dir / "people.csv";
  const RunData& data = evaluated.outcome.data;
  // trace.csv first: it is most of the writing (number text and the wait for the disk).
  std::vector<std::function<void()>> jobs{[&] { write_trace_csv_file(trace_path, data.trace); },
                                          [&] { write_trace_csv_file(people_path, data.people); },
                                          [&] {
                                            write_events_json(events_path, data.events);
                                            write_summary_json(summary_path, data.summary);
                                            write_scene_json(scene_path, data.scene);
                                          }};
  if (options.extra_output) jobs.emplace_back([&] { options.extra_output(data); });
  if (options.run_jobs) {
    options.run_jobs(jobs);
  } else {
    run_jobs_in_order(jobs);
  }
  evaluated.outcome.written = {trace_path, events_path, summary_path, scene_path, people_path};
}

}  // namespace cbfstl::io::internal
