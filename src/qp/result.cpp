#include "cbfstl/qp/result.hpp"

#include "cbfstl/qp/solver.hpp"

namespace cbfstl::qp {

std::string_view to_string(Status status) noexcept {
  switch (status) {
    case Status::kSolved:
      return "solved";
    case Status::kInfeasible:
      return "infeasible";
    case Status::kIterationLimit:
      return "iteration_limit";
    case Status::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

Result::Result(const Capacity& capacity) {
  capacity.validate();
  u = Vector::Zero(capacity.num_variables);
  row_multipliers = Eigen::VectorXd::Zero(capacity.max_rows);
  bound_multipliers = Vector::Zero(capacity.num_variables);
  for (auto& w : cone_duals) {
    w.resize(0);
  }
}

}  // namespace cbfstl::qp
