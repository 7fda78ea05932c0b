// `cbfstl run` of the reference scenario without the process start: load the YAML, simulate
// (50 Hz), monitor the executed trace, write trace.csv, events.json and summary.json.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "cbfstl/io/run.hpp"
#include "cbfstl/io/scenario.hpp"

namespace {

void BM_RunReferenceScenario(benchmark::State& state) {
  const std::filesystem::path source = std::filesystem::path(CBFSTL_SOURCE_DIR) / "scenarios";
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "cbfstl-bench-run";
  cbfstl::io::RunOptions options;
  options.out_dir = out;
  int steps = 0;
  for (auto _ : state) {
    const cbfstl::io::Scenario scenario = cbfstl::io::load_scenario(source / "reference.yaml");
    const cbfstl::io::RunOutcome outcome = cbfstl::io::run_scenario(scenario, options);
    steps = outcome.summary.metrics.steps;
    benchmark::DoNotOptimize(steps);
  }
  state.counters["steps"] = steps;
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_RunReferenceScenario)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
