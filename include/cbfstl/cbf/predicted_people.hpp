#pragma once
/// \file
/// Anticipating people rows (beyond the paper; docs/design/controller.md): for person j with
/// predicted path P_j (its position now and at t + step, t + 2 step, ... up to the horizon,
/// from a cbf::PeoplePredictor), the barrier keeps the robot off that path:
///     h = min over s in [0, horizon] of ||p - P_j(s)|| - (C_j + spread ||v_j|| s),
///     C_j = sqrt(D_j^2 + (||v_j|| / k)^2),  D_j = r_j + R + d_safe,  dh/dx = [n^T, 0],  dh/dt =
///     -n^T v_j,  n = (p - c) / ||p - c||,
/// with c = P_j(s*) the minimising point of the polyline P_j (on the path itself, n is the
/// normal to the person's left): a disc that grows as the prediction grows uncertain. The distance,
/// not its square as in the hard rows: the squared distance's gradient vanishes on the path,
/// exactly where the row must say which way to step. The path is taken to move with the person
/// (dh/dt uses its velocity; exact for constant velocity, where P_j is a segment sliding at v_j). A
/// person walking at the robot then puts the robot on its path long before the distance row binds,
/// and the row asks the robot to step aside while it still can; a person crossing ahead makes it
/// slow down or pass behind. These rows are soft (the controller gives them one slack): a path can
/// cover the robot when nothing is wrong. The instantaneous people rows (cbf::PeopleTerm) stay the
/// hard guarantee.

#include <limits>

#include "cbfstl/cbf/barrier.hpp"
#include "cbfstl/cbf/people.hpp"
#include "cbfstl/cbf/people_predictor.hpp"

namespace cbfstl::cbf {

/// Where a simulation's anticipating rows take people's paths from. The controller itself
/// asks whatever predictor Controller::set_people_predictor gave it; the simulator reads this
/// choice and plugs the predictor in.
enum class PredictorKind {
  kConstantVelocity,  ///< each person keeps its perceived velocity (what a robot can do)
  kRecording,         ///< the oracle: the crowd's own future (sim::RecordingPredictor)
};

struct AnticipationSettings {
  /// How far ahead each person's path is predicted [s], >= 0; 0 = no anticipating rows (the
  /// paper's controller). 1.5 s: on the real-crowds suite it buys the most contact-free
  /// episodes of 1.5, 2.5 and 3.5 s (docs/evaluation.md); longer predictions of recorded
  /// people are wrong too often.
  double horizon = 1.5;
  /// Time between predicted points [s], > 0; the path has ceil(horizon / step) segments, at
  /// most kMaxPredictedPoints. For constant velocity one segment is exact.
  double step = 0.5;
  /// The heading uncertainty of a prediction [rad], >= 0: a person walking at speed v may
  /// turn, so its position s seconds ahead is known to within about spread v s (15 degrees at
  /// 1.3 m/s: 0.34 m after a second). The row keeps the robot D + spread ||v_j|| s from the
  /// predicted position at t + s; a standing person's disc does not grow.
  double spread = 0.25;
  /// The collision-course test reads the robot's velocity averaged over about this long [s]
  /// (an exponential average of its commands), >= 0; 0 = the previous command alone. The test
  /// decides how high a row sits, and the row shapes the next command: read from the last
  /// command alone, a row can lift the robot off a course and the new course drop the row,
  /// one step after the other (velocity reversals every step, seen on recorded crowds).
  double velocity_smoothing = 0.5;
  /// constant_velocity (the default) or recording (an upper-bound experiment).
  PredictorKind predictor = PredictorKind::kConstantVelocity;
  /// Throws cbfstl::Error naming the field and value.
  void validate() const;
};

/// Points a predicted path may have after the person's current position.
inline constexpr int kMaxPredictedPoints = 16;

/// One row per perceived person (input order, at most people.max_people) on or near a
/// collision course with the robot: with the robot keeping its recent velocity
/// (TermInput::velocity) and the person following its predicted path, m is how far
/// they stay outside the grown clearance within the horizon (the velocity-obstacle test;
/// m < 0: they meet). The row's h is raised by 4 max(0, m), and a person more than 1 m off
/// course adds no row: the path alone would make the robot wait at every crossing it would
/// clear, and a row that appeared and vanished with the course would make it chatter.
/// Nor does one whose nearest path point is where it stands (the hard row holds that). The
/// user is never anticipated (it follows the robot, so its path points at it), nor a person
/// with Person::anticipate false.
class PredictedPeopleTerm final : public BarrierTerm {
 public:
  /// `people` gives the radii and margins (those of the hard rows) and the row capacity;
  /// `hard_row_gain` the hard people rows' gain k (ControllerSettings::person_gain). A person
  /// walking past a standing robot at lateral distance b and speed v keeps its hard row
  /// feasible only if b^2 >= D^2 + (v / k)^2 (the row 2 d ddot <= k (d^2 - D^2) along a
  /// straight pass), so the anticipating row keeps the robot sqrt(D^2 + (v / k)^2) off the
  /// path, not D: where the person passes, the hard row can still hold. Infinity: D.
  /// Throws cbfstl::Error for invalid settings.
  PredictedPeopleTerm(const AnticipationSettings& settings, const PeopleTermSettings& people,
                      double hard_row_gain = std::numeric_limits<double>::infinity());

  /// The predictor to ask (not owned; null = constant velocity).
  void set_predictor(const PeoplePredictor* predictor) noexcept;

  [[nodiscard]] int max_rows() const noexcept override;
  int write(const TermInput& input, std::span<BarrierSample> out) const noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return "anticipation"; }
  [[nodiscard]] bool enabled() const noexcept { return points_ > 0; }
  [[nodiscard]] const AnticipationSettings& settings() const noexcept { return settings_; }

 private:
  AnticipationSettings settings_;
  PeopleTermSettings people_;
  double hard_row_gain_;
  int points_;  // predicted points per path; 0 when the horizon is 0
  ConstantVelocityPredictor constant_velocity_;
  const PeoplePredictor* predictor_;
};

}  // namespace cbfstl::cbf
