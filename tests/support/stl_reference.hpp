#pragma once
// A brute-force robustness evaluator written straight from the definitions of method.md
// section 2: every window is found by scanning the whole trace, every min/max by a loop.
// Quadratic (cubic for until/since) and deliberately naive: it is the oracle the fast
// monitors are checked against.

#include <vector>

#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/trace.hpp"

namespace cbfstl::stl::testing {

/// rho(f, t_i) for every sample i; signals are looked up by name in the trace (no binding).
std::vector<double> reference_robustness(const Formula& f, const Trace& trace);

}  // namespace cbfstl::stl::testing
