// qp::Solver on the QPs the controller solved in the reference scenario, replayed warm in
// their order: the sequence a control loop feeds its solver, with the speed cap (an exact
// cone) free for long stretches and binding for others. The sequence is made here, each run
// the same: scenarios/reference.yaml run in-process (io::run_scenario, nothing written but
// the QP log, as `cbfstl run --dump-qp` writes it) and the log read back.
//
// Every solve is timed on its own; the counters report the median, p99 and max [ns], the
// share of solves with the cone active, the share answered by holding the last active set
// (Solver::held_cone_solves) and the number of solves. Arguments: certificate
// (1: the default SolverSettings; 0: as control::Controller's first QP runs it, without
// the dual certificate and the least-violation search).
// Run: bench_qp_replay --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cbfstl/io/outputs/qp_log.hpp"
#include "cbfstl/io/run/run.hpp"
#include "cbfstl/io/scenario/scenario.hpp"
#include "cbfstl/qp/solver.hpp"
#include "fixed_iterations.hpp"

namespace {

using cbfstl::qp::Capacity;
using cbfstl::qp::Problem;

// The logged problems copied into problems of one capacity (the largest logged), as the
// controller's one Problem holds them: the shape the warm start sees changes only with the
// number of rows.
struct Replay {
  Capacity capacity;
  std::vector<Problem> problems;
};

Replay record_reference() {
  const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                    ("cbfstl_qp_replay." + std::to_string(::getpid()) + ".jsonl");
  cbfstl::io::RunOptions options;
  options.write_files = false;
  options.dump_qp = log;
  const cbfstl::io::Scenario scenario =
      cbfstl::io::load_scenario(CBFSTL_SOURCE_DIR "/scenarios/reference.yaml");
  static_cast<void>(cbfstl::io::run_scenario(scenario, options));
  std::vector<Problem> logged;
  {
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
      logged.push_back(cbfstl::io::read_qp_log_line(line).problem);
    }
  }
  std::filesystem::remove(log);
  Replay replay;
  for (const Problem& p : logged) {
    replay.capacity.num_variables = std::max(replay.capacity.num_variables, p.num_variables());
    replay.capacity.max_rows = std::max(replay.capacity.max_rows, p.num_rows());
    replay.capacity.max_cones = std::max(replay.capacity.max_cones, p.num_cones());
  }
  for (const Problem& p : logged) {
    Problem q(replay.capacity);
    q.H = p.H;
    q.f = p.f;
    q.lower = p.lower;
    q.upper = p.upper;
    for (int i = 0; i < p.num_rows(); ++i) {
      static_cast<void>(q.add_row(p.A.row(i), p.b[i]));
    }
    q.cones = p.cones;
    q.set_num_cones(p.num_cones());
    replay.problems.push_back(std::move(q));
  }
  return replay;
}

const Replay& reference_replay() {
  static const Replay replay = record_reference();
  return replay;
}

void BM_QpReplay(benchmark::State& state) {
  const Replay& replay = reference_replay();
  cbfstl::qp::SolverSettings settings;
  settings.certificate = state.range(0) != 0;
  settings.least_violation = state.range(0) != 0;
  cbfstl::qp::Solver solver(replay.capacity, settings);
  cbfstl::qp::Result result(replay.capacity);
  std::vector<double> times;
  times.reserve(1 << 22);
  long cone_active = 0;
  std::size_t index = 0;
  for (auto _ : state) {
    const Problem& problem = replay.problems[index];
    index = index + 1 == replay.problems.size() ? 0 : index + 1;
    const auto start = std::chrono::steady_clock::now();
    solver.solve(problem, result);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result.u.data());
    if (times.size() < times.capacity()) {
      times.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
    }
    cone_active += result.cone_multipliers[0] > 0.0 ? 1 : 0;
  }
  std::sort(times.begin(), times.end());
  const auto at = [&](double q) {
    return times.empty()
               ? 0.0
               : times[static_cast<std::size_t>(q * static_cast<double>(times.size() - 1))];
  };
  state.counters["median_ns"] = at(0.5);
  state.counters["p99_ns"] = at(0.99);
  state.counters["max_ns"] = times.empty() ? 0.0 : times.back();
  state.counters["cone_active"] =
      static_cast<double>(cone_active) / static_cast<double>(state.iterations());
  state.counters["problems"] = static_cast<double>(replay.problems.size());
  state.counters["held_cone"] =
      static_cast<double>(solver.held_cone_solves()) / static_cast<double>(state.iterations());
}

// One stretch of the sequence, solved in order (warm), for instruction counts of one class
// of solve: callgrind --toggle-collect='*solve_stretch*' with CBFSTL_BENCH_ITERATIONS=N
// covers N x (last - first) solves. Arguments: the first problem and one past the last.
[[gnu::noinline]] void solve_stretch(cbfstl::qp::Solver& solver, cbfstl::qp::Result& result,
                                     const Replay& replay, std::size_t first, std::size_t last) {
  for (std::size_t i = first; i < last; ++i) {
    solver.solve(replay.problems[i], result);
  }
}

void BM_QpReplayStretch(benchmark::State& state) {
  const Replay& replay = reference_replay();
  cbfstl::qp::SolverSettings settings;
  settings.certificate = false;
  settings.least_violation = false;
  cbfstl::qp::Solver solver(replay.capacity, settings);
  cbfstl::qp::Result result(replay.capacity);
  const auto first = static_cast<std::size_t>(state.range(0));
  const auto last = std::min(static_cast<std::size_t>(state.range(1)), replay.problems.size());
  for (auto _ : state) {
    solve_stretch(solver, result, replay, first, last);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(last - first));
}

BENCHMARK(BM_QpReplay)
    ->Apply(cbfstl::bench::fixed_iterations_from_env)
    ->ArgNames({"certificate"})
    ->Arg(0)
    ->Arg(1);

// 805-885: the speed cap binding step after step; 1108-1150: the same under five active rows
// and bounds; 2000-2100: the cap free.
BENCHMARK(BM_QpReplayStretch)
    ->Apply(cbfstl::bench::fixed_iterations_from_env)
    ->ArgNames({"first", "last"})
    ->Args({805, 885})
    ->Args({1108, 1150})
    ->Args({2000, 2100});

}  // namespace

BENCHMARK_MAIN();
