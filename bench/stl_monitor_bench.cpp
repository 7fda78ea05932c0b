// STL monitor throughput for always[0,10](eventually[0,2](x > 0)) sampled every 10 ms:
// offline over a 10^6-sample trace (target >= 5e7 samples/s) and one online push (target
// <= 50 ns).

#include <benchmark/benchmark.h>

#include <cmath>

#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/online_monitor.hpp"
#include "cbfstl/stl/parser.hpp"

namespace {

constexpr const char* kSpec = "always[0,10](eventually[0,2](x > 0))";
constexpr double kStep = 0.01;  // [s]

double signal(long i) { return std::sin(0.013 * static_cast<double>(i)) + 0.2; }

void BM_StlOffline(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> times(n);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    times[i] = kStep * static_cast<double>(i);
    x[i] = signal(static_cast<long>(i));
  }
  const cbfstl::stl::Trace trace({"x"}, std::move(times), {std::move(x)});
  const cbfstl::stl::Formula formula = cbfstl::stl::parse_formula(kSpec);
  const bool reuse = state.range(1) != 0;
  cbfstl::stl::OfflineMonitor monitor(formula, trace.names());
  for (auto _ : state) {
    if (reuse) {
      // The workspace is kept: the steady state of monitoring many traces.
      const auto rho = monitor.evaluate(trace);
      benchmark::DoNotOptimize(rho.data());
    } else {
      // robustness_signal(): fresh workspace and result vector every call.
      const std::vector<double> rho = cbfstl::stl::robustness_signal(formula, trace);
      benchmark::DoNotOptimize(rho.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_StlOffline)
    ->ArgNames({"samples", "reuse"})
    ->Args({1000000, 1})
    ->Args({1000000, 0})
    ->Unit(benchmark::kMillisecond);

void BM_StlOnlinePush(benchmark::State& state) {
  cbfstl::stl::OnlineMonitor monitor(cbfstl::stl::parse_formula(kSpec), {"x"});
  // Values precomputed so that the loop measures the monitor, not std::sin.
  constexpr long kTable = 1 << 16;
  std::vector<double> values(kTable);
  for (long k = 0; k < kTable; ++k) values[static_cast<std::size_t>(k)] = signal(k);
  long i = 0;
  double sample = 0.0;
  for (; i < 20000; ++i) {  // fill the windows: steady state from here on
    sample = values[static_cast<std::size_t>(i & (kTable - 1))];
    (void)monitor.push(kStep * static_cast<double>(i), {&sample, 1});
  }
  for (auto _ : state) {
    sample = values[static_cast<std::size_t>(i & (kTable - 1))];
    const auto result = monitor.push(kStep * static_cast<double>(i), {&sample, 1});
    benchmark::DoNotOptimize(result.answers.data());
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StlOnlinePush);

}  // namespace

BENCHMARK_MAIN();
