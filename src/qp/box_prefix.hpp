#pragma once
/// \file
/// The factorisation of a warm start's leading box bounds, kept between solves. The dual
/// active-set method keeps J and R with J^T N = [R; 0] for the active normals N; for box
/// bounds N holds unit vectors, so J and R depend only on H (through its factor) and on
/// which bounds are active, never on f, the bound values or the rows. A control loop re-adds
/// the same bounds every step (typically the slack columns' lower bounds, each a full add
/// with its rotations, ~1000 instructions for n = 5); with J and R kept, the start is the
/// minimiser over those bounds held as equalities, computed in closed form (DualActiveSet::
/// restore_prefix), and is used when its multipliers are >= 0, i.e. when it is dual feasible,
/// which is all the dual method needs of a starting point.

#include <array>

#include "cbfstl/qp/problem.hpp"

namespace cbfstl::qp::internal {

/// Fixed 8 x 8 storage: a compile-time column stride, so that the size-templated kernels
/// (fixed_size.hpp) index without multiplications by a run-time size.
using Square = Eigen::Matrix<double, kMaxVariables, kMaxVariables>;

struct BoxPrefix {
  bool valid = false;

  // What J and R were computed from.
  long factor_id = -1;  // DualActiveSet::factor_id() of the factor in use
  int n = 0;
  int m = 0;                              // constraint indices are offset by the rows
  int length = 0;                         // leading warm entries, all box bounds
  std::array<int, kMaxVariables> warm{};  // those entries (constraint indices)

  // The active set they left and its factors.
  int q = 0;
  std::array<int, kMaxVariables> active{};
  Square J = Square::Zero();
  Square R = Square::Zero();
};

}  // namespace cbfstl::qp::internal
