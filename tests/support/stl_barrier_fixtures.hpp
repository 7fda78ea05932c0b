#pragma once
// Shared vocabulary and helpers for the barrier tests: places A, B, C and Home, a corridor
// region, and a parse shorthand.

#include <string_view>

#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/parser.hpp"
#include "cbfstl/stl/vocabulary.hpp"

namespace cbfstl::stl::testing {

/// Places A = (2, 0), B = (2, 2.5), C = (-1, 1), Home = (0, 0); region Corridor = the
/// rectangle [-1, 6] x [-1, 1]; entities robot and user.
const Vocabulary& barrier_vocabulary();

/// parse_specification(text, barrier_vocabulary()).
Specification parse_barrier_spec(std::string_view text);

/// A BarrierInput at robot (x, y, theta), time t, user at (ux, uy) with velocity (vx, vy).
BarrierInput barrier_input(double t, double x, double y, double theta = 0.0, double ux = -1.0,
                           double uy = 0.0, double vx = 0.0, double vy = 0.0);

}  // namespace cbfstl::stl::testing
