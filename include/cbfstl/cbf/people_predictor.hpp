#pragma once
/// \file
/// Where the perceived people will be: the anticipating people rows (cbf::PredictedPeopleTerm)
/// ask a predictor for each person's path over a horizon. The default assumes constant
/// velocity; the simulator supplies others (sim::RecordingPredictor reads a recording's
/// future, for upper-bound experiments). A predictor is called inside the control step: it
/// must not allocate or throw.

#include <Eigen/Core>
#include <span>

#include "cbfstl/cbf/barrier.hpp"

namespace cbfstl::cbf {

class PeoplePredictor {
 public:
  virtual ~PeoplePredictor() = default;
  /// Writes `person`'s predicted positions at t + (k + 1) step for k = 0 .. out.size() - 1
  /// [m], `person` as perceived at time t [s]. Never allocates or throws.
  virtual void predict(const Person& person, double t, double step,
                       std::span<Eigen::Vector2d> out) const noexcept = 0;
};

/// Each person keeps its perceived velocity: a straight path.
class ConstantVelocityPredictor final : public PeoplePredictor {
 public:
  void predict(const Person& person, double t, double step,
               std::span<Eigen::Vector2d> out) const noexcept override;
};

}  // namespace cbfstl::cbf
