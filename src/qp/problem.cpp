#include "cbfstl/qp/problem.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::qp {

void Capacity::validate() const {
  const cbfstl::internal::SettingCheck check("qp.capacity");
  check.require(num_variables >= 1 && num_variables <= kMaxVariables, "num_variables",
                num_variables, "must be in [1, " + std::to_string(kMaxVariables) + "]");
  check.require(max_rows >= 0, "max_rows", max_rows, "must be >= 0");
  check.require(max_cones >= 0 && max_cones <= kMaxCones, "max_cones", max_cones,
                "must be in [0, " + std::to_string(kMaxCones) + "]");
}

namespace {
const Capacity& validated(const Capacity& capacity) {
  capacity.validate();
  return capacity;
}
}  // namespace

Problem::Problem(const Capacity& capacity) : capacity_(validated(capacity)) {
  const int n = capacity_.num_variables;
  H = Matrix::Identity(n, n);
  f = Vector::Zero(n);
  A = RowMatrix::Zero(capacity_.max_rows, n);
  b = Eigen::VectorXd::Zero(capacity_.max_rows);
  lower = Vector::Constant(n, -std::numeric_limits<double>::infinity());
  upper = Vector::Constant(n, std::numeric_limits<double>::infinity());
  for (Cone& cone : cones) {
    cone.C = decltype(cone.C)::Zero(0, n);
    cone.c.resize(0);
    cone.d = 0.0;
  }
}

void Problem::set_num_rows(int rows) noexcept {
  num_rows_ = std::clamp(rows, 0, capacity_.max_rows);
}

void Problem::set_num_cones(int cones_in_use) noexcept {
  num_cones_ = std::clamp(cones_in_use, 0, capacity_.max_cones);
}

int Problem::add_row(const Eigen::Ref<const Eigen::RowVectorXd>& a, double rhs) noexcept {
  if (num_rows_ >= capacity_.max_rows || a.size() != capacity_.num_variables) {
    return -1;
  }
  A.row(num_rows_) = a;
  b(num_rows_) = rhs;
  return num_rows_++;
}

void Problem::clear_constraints() noexcept {
  num_rows_ = 0;
  num_cones_ = 0;
  lower.setConstant(-std::numeric_limits<double>::infinity());
  upper.setConstant(std::numeric_limits<double>::infinity());
}

}  // namespace cbfstl::qp
