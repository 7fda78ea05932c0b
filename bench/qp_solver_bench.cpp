// qp::Solver on the controller's QP (method.md section 5): 3 omni wheel speeds + 2 slacks
// (STL, field of view), a wheel-speed box, the planar speed cap ||J_v u|| <= v_max as a cone
// and `rows` linear rows (STL, two FOV rows, obstacles and people). The problems form a
// slowly varying closed sequence, as in a control loop, so warm starts matter; the nominal
// command exceeds v_max in part of it so that the cone is active in a good share.
//
// Every solve is timed on its own; the counters report the median and p99 [ns] and the share
// of solves with the cone active. Run: bench_qp_solver --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "cbfstl/qp/solver.hpp"
#include "fixed_iterations.hpp"

namespace {

using cbfstl::qp::Capacity;
using cbfstl::qp::Problem;
using cbfstl::qp::Result;
using cbfstl::qp::Solver;
using cbfstl::qp::Status;

constexpr int kWheels = 3;
constexpr int kVariables = 5;
constexpr int kSteps = 2000;           // one period of the sequence
constexpr double kVMax = 1.0;          // [m/s]
constexpr double kWheelMax = 30.0;     // [rad/s]
constexpr double kWheelRadius = 0.05;  // [m]
constexpr double kBaseRadius = 0.2;    // [m]

// Body velocity (vx, vy, omega) -> wheel speeds, and its inverse.
Eigen::Matrix3d wheel_map() {
  Eigen::Matrix3d M;
  for (int i = 0; i < kWheels; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / kWheels;
    M(i, 0) = -std::sin(theta) / kWheelRadius;
    M(i, 1) = std::cos(theta) / kWheelRadius;
    M(i, 2) = kBaseRadius / kWheelRadius;
  }
  return M;
}

std::vector<Problem> make_sequence(int rows) {
  const Eigen::Matrix3d M = wheel_map();
  const Eigen::Matrix3d J = M.inverse();
  Capacity capacity;
  capacity.num_variables = kVariables;
  capacity.max_rows = rows;
  capacity.max_cones = 1;
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Obstacles/people: fixed directions with phases, drifting slowly.
  const int others = rows - 3;
  std::vector<double> heading(static_cast<std::size_t>(std::max(others, 0)));
  std::vector<double> phase(heading.size());
  for (std::size_t j = 0; j < heading.size(); ++j) {
    heading[j] = 2.0 * std::numbers::pi * std::uniform_real_distribution<double>(0, 1)(rng);
    phase[j] = 2.0 * std::numbers::pi * std::uniform_real_distribution<double>(0, 1)(rng);
  }
  std::vector<Problem> sequence;
  sequence.reserve(kSteps);
  for (int step = 0; step < kSteps; ++step) {
    const double s = 2.0 * std::numbers::pi * step / kSteps;  // closed loop in s
    Problem p(capacity);
    // 1/2 u^T H u + f^T u = ||u - u_nom||^2 (wheels) + w s^2 (slacks)
    const double speed = kVMax * (1.0 + 0.4 * std::sin(3.0 * s));
    const Eigen::Vector3d v_nom(speed * std::cos(s), speed * std::sin(s), 0.3 * std::sin(2 * s));
    const Eigen::Vector3d u_nom = M * v_nom;
    p.H.setZero();
    p.H.topLeftCorner<3, 3>() = 2.0 * Eigen::Matrix3d::Identity();
    p.H(3, 3) = 2e3;
    p.H(4, 4) = 2e4;
    p.f.setZero();
    p.f.head<3>() = -2.0 * u_nom;
    for (int i = 0; i < kWheels; ++i) {
      p.lower[i] = -kWheelMax;
      p.upper[i] = kWheelMax;
    }
    p.lower[3] = 0.0;
    p.lower[4] = 0.0;
    // STL row: progress towards a goal direction, slack 3.
    Eigen::Matrix<double, 1, 5> a = Eigen::Matrix<double, 1, 5>::Zero();
    const Eigen::RowVector3d toward(std::cos(s + 0.3), std::sin(s + 0.3), 0.0);
    a.head<3>() = toward * J;
    a[3] = 1.0;
    p.add_row(a, 0.6 + 0.2 * std::sin(5.0 * s));
    // FOV rows: keep the user in view (heading rate bounded around a drifting target).
    a.setZero();
    a.head<3>() = Eigen::RowVector3d(0.1 * std::sin(s), -0.1 * std::cos(s), 1.0) * J;
    a[4] = 1.0;
    p.add_row(a, -0.5 + 0.3 * std::sin(4.0 * s));
    a.head<3>() = -Eigen::RowVector3d(0.1 * std::sin(s), -0.1 * std::cos(s), 1.0) * J;
    p.add_row(a, -0.5 - 0.3 * std::sin(4.0 * s));
    // Obstacles and people: -n^T v >= -(k h + n^T v_j); some close enough to bind.
    for (int j = 0; j < others; ++j) {
      const auto js = static_cast<std::size_t>(j);
      const double angle = heading[js] + 0.2 * std::sin(s + phase[js]);
      a.setZero();
      a.head<3>() = -Eigen::RowVector3d(std::cos(angle), std::sin(angle), 0.0) * J;
      const double clearance = 0.6 + 2.0 * (0.5 + 0.5 * std::sin(2.0 * s + phase[js]));
      p.add_row(a, -clearance);
    }
    // Planar speed cap ||J_v u|| <= v_max.
    p.cones[0].C = Eigen::MatrixXd::Zero(2, kVariables);
    p.cones[0].C.leftCols<3>() = J.topRows<2>();
    p.cones[0].c = Eigen::Vector2d::Zero();
    p.cones[0].d = kVMax;
    p.set_num_cones(1);
    sequence.push_back(std::move(p));
  }
  return sequence;
}

// Arguments: rows, and certificate (1: the default SolverSettings; 0: without the dual
// residual and complementarity, as control::Controller runs it).
void BM_QpSolve(benchmark::State& state) {
  const int rows = static_cast<int>(state.range(0));
  const std::vector<Problem> sequence = make_sequence(rows);
  cbfstl::qp::SolverSettings settings;
  settings.certificate = state.range(1) != 0;
  Solver solver(sequence.front().capacity(), settings);
  Result result(sequence.front().capacity());
  std::vector<double> times;
  times.reserve(1 << 20);
  long solved = 0;
  long cone_active = 0;
  long iterations = 0;
  std::size_t index = 0;
  for (auto _ : state) {
    const Problem& problem = sequence[index];
    index = index + 1 == sequence.size() ? 0 : index + 1;
    const auto start = std::chrono::steady_clock::now();
    const Status status = solver.solve(problem, result);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result.u.data());
    if (times.size() < times.capacity()) {
      times.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
    }
    solved += status == Status::kSolved ? 1 : 0;
    cone_active += result.cone_multipliers[0] > 0.0 ? 1 : 0;
    iterations += result.iterations;
  }
  std::sort(times.begin(), times.end());
  const auto at = [&](double q) {
    return times.empty()
               ? 0.0
               : times[static_cast<std::size_t>(q * static_cast<double>(times.size() - 1))];
  };
  const auto n = static_cast<double>(state.iterations());
  state.counters["median_ns"] = at(0.5);
  state.counters["p99_ns"] = at(0.99);
  state.counters["max_ns"] = times.empty() ? 0.0 : times.back();
  state.counters["cone_active"] = static_cast<double>(cone_active) / n;
  state.counters["solved"] = static_cast<double>(solved) / n;
  state.counters["iterations"] = static_cast<double>(iterations) / n;
  // Share of solves that started from the kept box-bound factors (SolverSettings).
  state.counters["box_reuse"] = static_cast<double>(solver.box_prefix_starts()) / n;
}

BENCHMARK(BM_QpSolve)
    ->Apply(cbfstl::bench::fixed_iterations_from_env)
    ->ArgNames({"rows", "certificate"})
    ->Args({16, 1})
    ->Args({16, 0})
    ->Args({64, 1})
    ->Args({256, 1})
    ->Args({1024, 1});

}  // namespace

BENCHMARK_MAIN();
