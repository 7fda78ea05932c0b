#pragma once
/// \file
/// Seeded random small qp::Problems for the property tests, including the degenerate cases
/// the solver must survive: duplicate, parallel, opposite, zero and linearly dependent rows,
/// fixed variables, rank-deficient cones, cones with d = 0 and cones whose boundary passes
/// through the origin, and deliberately conflicting rows.

#include <random>

#include "cbfstl/qp/problem.hpp"

namespace cbfstl::qp::testing {

struct RandomProblemOptions {
  int max_variables = 5;
  int max_rows = 8;
  int max_cones = 1;
  double cone_probability = 0.5;
  double box_probability = 0.5;
  double conflict_probability = 0.15;  ///< chance that a row ignores the feasible point
};

/// Capacity that fits every problem drawn with `options`.
[[nodiscard]] Capacity random_capacity(const RandomProblemOptions& options);

/// Fills `problem` (of random_capacity(options)) with a random instance; its number of
/// variables is drawn too, so `problem` is rebuilt.
[[nodiscard]] Problem random_problem(std::mt19937& rng, const RandomProblemOptions& options);

}  // namespace cbfstl::qp::testing
