#pragma once
// Seeded random formulas and traces for the property tests of the STL monitors.

#include <random>

#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/trace.hpp"

namespace cbfstl::stl::testing {

/// A random formula over the signals x, y, z with every operator kind, time bounds on a
/// 0.25 s grid (so that window edges hit sample times exactly) and unbounded forms.
Formula random_formula(std::mt19937& rng, int depth);

/// A random trace with columns x, y, z: 1..max_samples samples, sample times either on a
/// 0.25 s grid with irregular gaps or at arbitrary irregular times; values with frequent
/// ties and occasional +-inf.
Trace random_trace(std::mt19937& rng, int max_samples);

}  // namespace cbfstl::stl::testing
