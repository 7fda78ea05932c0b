#pragma once
// Instruction counts (valgrind --tool=callgrind, docs/performance.md) compare two builds only
// over the same calls, but Google Benchmark picks the number of iterations from the time
// they take. CBFSTL_BENCH_ITERATIONS=N fixes it, so that a profile covers exactly N calls.

#include <benchmark/benchmark.h>

#include <cstdlib>

namespace cbfstl::bench {

/// For ->Apply(): applies CBFSTL_BENCH_ITERATIONS (when set to a positive number) to `b`.
inline void fixed_iterations_from_env(benchmark::internal::Benchmark* b) {
  if (const char* text = std::getenv("CBFSTL_BENCH_ITERATIONS")) {
    const long n = std::strtol(text, nullptr, 10);
    if (n > 0) b->Iterations(n);
  }
}

}  // namespace cbfstl::bench
