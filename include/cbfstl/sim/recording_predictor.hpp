#pragma once
/// \file
/// The oracle predictor (controller.anticipation.predictor: recording): each person's path is
/// what the scenario's crowd will actually do, read from its recording or script. Only a
/// simulation has it; it measures how far better predictions could take the anticipating
/// rows (an upper bound), not something a robot can deploy. Exact for replayed people; for
/// reactive ones (social force) it is where their recording would have gone.

#include "cbfstl/cbf/people_predictor.hpp"
#include "cbfstl/sim/pedestrians.hpp"

namespace cbfstl::sim {

class RecordingPredictor final : public cbf::PeoplePredictor {
 public:
  /// `crowd` must outlive the predictor; Person::id is taken as the crowd index (as the
  /// runner sets it). A person without a valid id keeps its velocity.
  explicit RecordingPredictor(const Crowd& crowd) : crowd_(crowd) {}
  /// Where the recording puts the person at t + (k + 1) step; past the end of its recording
  /// the path stays at its last recorded point.
  void predict(const cbf::Person& person, double t, double step,
               std::span<Eigen::Vector2d> out) const noexcept override;

 private:
  const Crowd& crowd_;
};

}  // namespace cbfstl::sim
