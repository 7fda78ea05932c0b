// B(x, t) with dB/dx and dB/dt for a compiled 6-task specification (target <= 200 ns), and
// the per-step task update. Median and worst case over repetitions are in
// docs/design/stl-barrier.md.

#include <benchmark/benchmark.h>

#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/parser.hpp"

namespace {

using namespace cbfstl::stl;

Specification six_task_spec() {
  Vocabulary v;
  v.add_place("Home", Place{Eigen::Vector2d(0.0, 0.0), std::nullopt});
  v.add_place("P1", Place{Eigen::Vector2d(4.0, 1.0), std::nullopt});
  v.add_place("P2", Place{Eigen::Vector2d(8.0, -2.0), std::nullopt});
  v.add_region("Corridor", Region{{{-1.0, -3.0}, {12.0, -3.0}, {12.0, 3.0}, {-1.0, 3.0}}});
  return parse_specification(
      "eventually[0,15] (dist(robot, Home) < 0.3) and eventually[20,60] (dist(robot, P1) < 0.3)"
      " and eventually[65,110] (dist(robot, P2) < 0.3) and always[0,110] (dist(robot, user) < 3)"
      " and always[0,110] (in(robot, Corridor) > 0) and always[0,110] (robot.x < 11.5)",
      v);
}

void BM_StlBarrierEvaluate(benchmark::State& state) {
  // Lindemann's policy activates every task at t = 0: all six contribute to B.
  BarrierSettings settings;
  settings.policy = BarrierPolicy::kLindemann;
  SpecificationBarrier barrier(six_task_spec(), settings);
  BarrierInput in;
  in.robot = Eigen::Vector3d(1.0, 0.5, 0.2);
  in.user_position = Eigen::Vector2d(-0.5, 0.4);
  in.user_velocity = Eigen::Vector2d(0.3, 0.0);
  barrier.update(in);
  int active = 0;
  for (int i = 0; i < barrier.num_tasks(); ++i) active += barrier.active(i) ? 1 : 0;
  BarrierValue out;
  double t = 1.0;
  for (auto _ : state) {
    in.t = t;
    benchmark::DoNotOptimize(barrier.evaluate(in, out));
    benchmark::DoNotOptimize(out);
    t += 1e-6;
  }
  state.counters["active_tasks"] = active;
}
BENCHMARK(BM_StlBarrierEvaluate)->Name("BM_StlBarrierEvaluate/tasks:6");

void BM_StlBarrierUpdate(benchmark::State& state) {
  BarrierSettings settings;
  settings.policy = BarrierPolicy::kLindemann;
  SpecificationBarrier barrier(six_task_spec(), settings);
  BarrierInput in;
  in.robot = Eigen::Vector3d(1.0, 0.5, 0.2);
  in.user_position = Eigen::Vector2d(-0.5, 0.4);
  barrier.update(in);
  double t = 1.0;
  for (auto _ : state) {
    in.t = t;
    barrier.update(in);
    t += 1e-6;
  }
}
BENCHMARK(BM_StlBarrierUpdate)->Name("BM_StlBarrierUpdate/tasks:6");

}  // namespace
BENCHMARK_MAIN();
