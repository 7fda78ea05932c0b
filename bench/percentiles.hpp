#pragma once
// Per-call latency percentiles for Google Benchmark: each timed call is measured with
// steady_clock into a preallocated buffer (and given to the benchmark as manual time) and reported
// as counters p50_ns, p99_ns, max_ns. The clock read itself (~20 ns on this machine, see
// docs/performance.md) is included.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace cbfstl::bench {

class LatencyRecorder {
 public:
  explicit LatencyRecorder(std::size_t capacity) { samples_.reserve(capacity); }

  /// Runs `call`, records its duration and returns it in seconds (for SetIterationTime).
  template <class F>
  double time(F&& call) {
    const auto start = std::chrono::steady_clock::now();
    call();
    const auto stop = std::chrono::steady_clock::now();
    const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
    if (samples_.size() < samples_.capacity()) samples_.push_back(ns);
    return ns * 1e-9;
  }

  void report(benchmark::State& state) {
    if (samples_.empty()) return;
    std::sort(samples_.begin(), samples_.end());
    auto at = [&](double q) {
      return samples_[std::min(samples_.size() - 1,
                               static_cast<std::size_t>(q * static_cast<double>(samples_.size())))];
    };
    state.counters["p50_ns"] = at(0.50);
    state.counters["p99_ns"] = at(0.99);
    state.counters["max_ns"] = samples_.back();
  }

 private:
  std::vector<double> samples_;
};

}  // namespace cbfstl::bench
