#pragma once
/// \file
/// The controller: every step it assembles one QP from the constraint terms (method.md
/// section 5), solves it and applies the relaxation ladder (docs/design/controller.md):
///   hard    : static obstacles, the STL barrier's hard safety tasks, people and the user,
///             wheel box, planar speed cap (cone)
///   soft    : the anticipating people rows, the FOV rows and the STL row, each group with
///             its own slack and weights
///   fallback: if the hard rows conflict (kInfeasible), a second QP keeps obstacles, the
///             user's row and "never close on the user" hard, relaxes the people rows by
///             the least amount, and prefers stopping (Fallback::kPeopleRelaxed), then
///             steps aside when that command would be walked into (Fallback::kSteppedAside);
///             only if those conflict too, the least-violation command
///             (Fallback::kLeastViolation).
/// step() never throws and never allocates; all storage is sized at construction.

#include <array>
#include <memory>
#include <vector>

#include "cbfstl/cbf/field_of_view.hpp"
#include "cbfstl/cbf/obstacles.hpp"
#include "cbfstl/cbf/people.hpp"
#include "cbfstl/cbf/predicted_people.hpp"
#include "cbfstl/cbf/safety_tasks.hpp"
#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/control/liveness.hpp"
#include "cbfstl/control/settings.hpp"
#include "cbfstl/control/step_result.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/qp/problem.hpp"
#include "cbfstl/qp/solver.hpp"

namespace cbfstl::control {

class Controller {
 public:
  /// Validates the settings and obstacles (throws cbfstl::Error) and sizes every buffer.
  /// `model` must outlive the controller.
  Controller(const model::RobotModel& model, cbf::StaticObstacles obstacles,
             const ControllerSettings& settings = {});

  /// The STL barrier to enforce (not owned; null = none). step() calls its update() once,
  /// before any row; its hard safety tasks (BarrierProvider::hard_rows, up to
  /// cbf::kMaxSafetyTaskRows) become hard rows, the rest its one soft row.
  void set_stl_barrier(cbf::BarrierProvider* provider) noexcept;
  /// Where the anticipating rows expect people to go (not owned; null = constant velocity).
  void set_people_predictor(const cbf::PeoplePredictor* predictor) noexcept;
  /// false: no obstacle and people rows, because the STL barrier carries them (folded safety,
  /// cbf::FoldedSafetyBarrier). Default true.
  void set_separate_safety_rows(bool enabled) noexcept { separate_safety_rows_ = enabled; }

  /// One control step. Never throws, never allocates; `result.input` is always finite.
  void step(const Observation& observation, StepResult& result) noexcept;

  /// The QP of the last step and its answer (for logging, e.g. io::QpLogWriter).
  [[nodiscard]] const qp::Problem& last_problem() const noexcept { return problem_; }
  [[nodiscard]] const qp::Result& last_qp_result() const noexcept { return qp_result_; }

  [[nodiscard]] const ControllerSettings& settings() const noexcept { return settings_; }
  [[nodiscard]] const model::RobotModel& model() const noexcept { return model_; }
  [[nodiscard]] int max_rows() const noexcept { return problem_.capacity().max_rows; }
  /// The planar speed the robot can actually reach [m/s]: the smaller of the cap
  /// (settings().max_speed) and what the wheel box allows (model::max_planar_speed). The
  /// sampled-data margin is sized with it, so a cap above the wheels' limit (a user's "no
  /// cap") does not inflate the margin and make the hard rows infeasible.
  [[nodiscard]] double reachable_speed() const noexcept { return reachable_speed_; }

  /// Makes the next solve start cold (e.g. after a jump in time) and forgets the previous
  /// command (ControllerSettings::smoothing_weight has nothing to hold on to until the next).
  /// Also forgets a standstill and any escape from it.
  void reset() noexcept {
    solver_.reset();
    fallback_solver_.reset();
    has_previous_input_ = false;
    has_recent_velocity_ = false;
    liveness_.reset();
  }

 private:
  bool validate_observation(const Observation& observation) const noexcept;
  std::span<const cbf::Person> nearest_people(const Observation& observation,
                                              int& dropped) noexcept;
  /// The cost; `fallback`: no nominal (stopping preferred) and the people slack's weights.
  /// `escape` (not with fallback): escape_input_ replaces the nominal and the STL slack is
  /// made cheap (Liveness).
  void build_cost(const Observation& observation, bool fallback, bool escape) noexcept;
  /// HeadingPolicy::kFaceMotion: adds w (omega - omega_wanted)^2 to the cost, omega the
  /// command's yaw rate, turning towards the recent direction of travel.
  void add_heading_cost(const model::State& x) noexcept;
  /// The least-squares map from a world-frame twist [vx, vy, omega] to the inputs at this
  /// step's g(x).
  using TwistMap = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, model::kMaxInputs, 3>;
  [[nodiscard]] TwistMap twist_to_input() const noexcept;
  /// The input closest (least squares, `map` from twist_to_input()) to moving at world-frame
  /// planar velocity v and yaw rate omega, into u; false if the model cannot move at v.
  bool input_for(const TwistMap& map, const Eigen::Vector2d& v, double omega,
                 model::Input& u) const noexcept;
  /// While an escape is under way (Liveness): this step's escape command into escape_input_,
  /// or false when the escape ends here (the way ahead is free, or no way round is).
  bool plan_escape(const cbf::TermInput& input) noexcept;
  /// After a solved step: feeds the standstill detector and starts an escape when it fires.
  void update_liveness(const cbf::TermInput& input, const StepResult& result) noexcept;
  /// What blocks the robot, for probing free space: obstacles and people, the user included.
  [[nodiscard]] std::array<const cbf::BarrierTerm*, 2> blockers() const noexcept {
    return {&obstacle_term_, &people_term_};
  }
  /// The wheel box, the slack columns pinned to 0 and the speed cap.
  void build_bounds() noexcept;
  double max_yaw_rate() const noexcept;
  /// The world-frame planar velocity the previous command gives at x (zero before the first).
  Eigen::Vector2d previous_velocity(const model::State& x) const noexcept;
  /// Folds the previous command's velocity at x into the recent velocity the anticipating
  /// rows read (AnticipationSettings::velocity_smoothing) and returns it.
  const Eigen::Vector2d& update_recent_velocity(const model::State& x, double t) noexcept;
  /// Writes the term's rows; arc_dip_rate > 0 adds the sampled-data margin. The first
  /// `relaxable_rows` rows get the slack column (when >= 0), the rest are hard.
  void add_term_rows(const cbf::BarrierTerm& term, TermKind kind, const cbf::TermInput& input,
                     double gain, int slack_column, double arc_dip_rate, StepResult& result,
                     int relaxable_rows = kAllRows) noexcept;
  /// The row "the robot's own velocity does not reduce its distance to `position`".
  void write_no_closing_row(const model::State& x, const Eigen::Vector2d& position) noexcept;
  /// The fallback's hard no-closing rows: on the user, and on each of the first
  /// `people_rows` people near the robot; reported as one people segment.
  void add_no_closing_rows(const cbf::TermInput& input, int people_rows) noexcept;
  /// The second QP of the relaxation ladder, after the first proved the hard rows conflict.
  qp::Status solve_fallback(const Observation& observation, const cbf::TermInput& input,
                            double arc_dip_rate, StepResult& result) noexcept;
  /// Row r's input part at input u: A(r, inputs) u (the slack columns left out).
  [[nodiscard]] double input_part(int r, const model::Input& u) const noexcept;
  /// Whether input u keeps the wheel box and every row before `hard_end` but the
  /// `relaxed_count` relaxed people rows from `relaxed_first` (the fallback's hard rows).
  [[nodiscard]] bool meets_hard_rows(const model::Input& u, int relaxed_first, int relaxed_count,
                                     int hard_end) const noexcept;
  /// Whether input u, with the last QP's FOV slack, meets this QP's FOV rows.
  [[nodiscard]] bool keeps_view(const model::Input& u) const noexcept;
  /// After a fallback QP with the people rows relaxed: replaces its command by the sampled
  /// planar velocity (step_aside.hpp) that touches no one or touches latest, if later than
  /// the QP's command and meeting the hard rows; returns whether it did.
  bool step_aside(const cbf::TermInput& input, int relaxed_first, int relaxed_count,
                  int hard_end) noexcept;
  /// Lowers each of the `count` people rows from row `first` to what the robot could do for
  /// that row alone; returns the largest lowering (the fallback's first stage).
  double cap_people_rows(int first, int count) noexcept;
  /// The FOV rows (when enabled) and the STL row, each group with its slack.
  void add_soft_rows(const cbf::TermInput& input, StepResult& result) noexcept;
  /// The most people row r of this step's samples can ask alone under the cap:
  /// ||dh/dp|| reachable_speed().
  [[nodiscard]] double most_row_can_ask(int r) const noexcept;
  /// Whether one of the `count` people rows from row `first` asks more than the robot could do
  /// for it alone under the cap (then the first QP cannot be feasible).
  [[nodiscard]] bool any_row_out_of_reach(int first, int count) const noexcept;
  void fill_result(const model::State& x, StepResult& result) noexcept;
  /// After a least-violation command: the hard safety task row it violated most, if any, into
  /// result.relaxed_safety_task and safety_task_violation.
  void note_relaxed_safety_task(StepResult& result) const noexcept;

  static constexpr int kAllRows = 1 << 30;
  void fail(StepStatus status, StepResult& result) noexcept;

  const model::RobotModel& model_;
  ControllerSettings settings_;
  cbf::ObstacleTerm obstacle_term_;
  cbf::PeopleTerm people_term_;
  cbf::PredictedPeopleTerm anticipation_term_;
  cbf::FieldOfViewTerm fov_term_;
  // Both terms read the provider; step() advances it (BarrierProvider::update).
  cbf::BarrierProvider* stl_provider_ = nullptr;
  cbf::StlBarrierTerm stl_term_;
  cbf::SafetyTaskTerm safety_task_term_;
  Liveness liveness_;

  bool separate_safety_rows_ = true;
  int num_inputs_;
  int stl_slack_column_;
  int fov_slack_column_;
  // The anticipating rows' slack; in the fallback QP the people rows' slack.
  int people_slack_column_;

  model::Input input_lower_;  // the model's wheel box, read at construction
  model::Input input_upper_;
  double reachable_speed_;       // reachable_speed(), fixed at construction
  model::Input previous_input_;  // the last step's command (smoothing_weight)
  bool has_previous_input_ = false;
  Eigen::Vector2d recent_velocity_ = Eigen::Vector2d::Zero();
  double recent_velocity_time_ = 0.0;
  bool has_recent_velocity_ = false;
  model::Input escape_input_;      // this step's escape command (Liveness), when escaping
  model::Input step_aside_input_;  // the step aside's candidate being checked
  // The STL row's dh/dp this step (zero without a row): the way the task wants to go.
  Eigen::Vector2d stl_progress_ = Eigen::Vector2d::Zero();

  // Per-step storage, sized at construction.
  model::InputMatrix g_;
  model::State drift_;
  std::vector<cbf::BarrierSample> samples_;
  // This step's terms in the order their rows were written: rows [row_start_[j],
  // row_start_[j + 1]) are term row_term_[j]'s.
  // One more entry for the fallback's no-closing rows (reported as people rows).
  std::array<TermKind, kNumTermKinds + 1> row_term_{};
  std::array<int, kNumTermKinds + 2> row_start_{};
  int num_row_terms_ = 0;
  std::vector<cbf::Person> people_buffer_;
  std::vector<std::pair<double, int>> people_order_;
  qp::Problem problem_;
  qp::Result qp_result_;
  qp::Solver solver_;           // the first QP: reports a conflict, no least-violation search
  qp::Solver fallback_solver_;  // the fallback QP, warm-started from its own last solve
};

}  // namespace cbfstl::control
