#include "cbfstl/control/controller.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "cbfstl/cbf/speed_cap.hpp"
#include "cbfstl/control/step_aside.hpp"

namespace cbfstl::control {
namespace {

/// A slack below this counts as zero: the row was met without relaxation.
constexpr double kSlackTolerance = 1e-9;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// The step aside's candidates meet a row within this much, as strict as the solver's own
/// feasibility: a candidate must not give up what the QP kept.
constexpr double kCandidateRowTolerance = 1e-9;
/// The fallback's people slack [m^2 of barrier]: exact-penalty weights far above every other
/// slack's, so the people rows give way only as far as the conflict forces them.
constexpr double kPeopleSlackLinearWeight = 1e7;
constexpr double kPeopleSlackQuadraticWeight = 1e5;
/// While an escape leads (Liveness), its command is tracked with this weight over the input
/// weight (the robot moves at 90 % of the escape speed), and the STL slack's weights are
/// scaled by kEscapeStlScale: the task's row still pulls, but may lose ground for the few
/// seconds the escape takes (a way round often starts away from the goal).
constexpr double kEscapeWeight = 9.0;
constexpr double kEscapeStlScale = 1e-3;
/// The fallback keeps the robot from closing on the user and on anyone standing
/// (cbf::kStandingSpeed) within kNoClosingReach [m] of their hard clearance
/// (Controller::add_no_closing_rows).
constexpr double kNoClosingReach = 0.25;

bool finite2(const Eigen::Vector2d& v) noexcept {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

/// Turns barrier samples into QP rows: dh/dx (f + g u) + dh/dt >= -k h, i.e.
/// (dh/dx g) u >= -k h - dh/dx f - dh/dt, plus the term's slack column and, for hard rows,
/// the sampled-data margin (ControllerSettings::sampling_period). The number of inputs is a
/// compile-time constant: for rows of 4-5 entries the loop set-up otherwise costs more than
/// the arithmetic. A NaN or infinity in a sample goes into its row as it is: the solver
/// checks every row and answers invalid input, which the step reports.
struct RowWriter {
  const model::InputMatrix& g;
  const model::State& drift;
  double gain;
  double arc_dip_rate;  // > 0 only for hard rows
  double inner_margin;  // rows keep h >= inner_margin: hdot >= -gain (h - inner_margin)
  int slack_column;     // < 0 for hard rows
  int relaxable_rows;   // rows [0, relaxable_rows) get slack_column, the rest are hard
  int first_slack_column;
  int num_variables;

  /// Writes one row per sample into a (row-major, `stride` apart) and b.
  template <int M>
  void write(std::span<const cbf::BarrierSample> samples, double* a, Eigen::Index stride, double* b,
             double& min_barrier) const noexcept {
    std::array<std::array<double, model::kStateSize>, M> gt{};  // g^T, in registers
    for (int i = 0; i < M; ++i) {
      for (int j = 0; j < model::kStateSize; ++j) {
        gt[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = g(j, i);
      }
    }
    const double f0 = drift(0);
    const double f1 = drift(1);
    const double f2 = drift(2);
    int k = 0;
    for (const cbf::BarrierSample& s : samples) {
      min_barrier = std::min(min_barrier, s.h);
      const double d0 = s.dh_dx(0);
      const double d1 = s.dh_dx(1);
      const double d2 = s.dh_dx(2);
      for (int i = 0; i < M; ++i) {
        const auto& gi = gt[static_cast<std::size_t>(i)];
        a[i] = d0 * gi[0] + d1 * gi[1] + d2 * gi[2];
      }
      for (int c = first_slack_column; c < num_variables; ++c) a[c] = 0.0;
      if (slack_column >= 0 && k < relaxable_rows) a[slack_column] = 1.0;
      const double margin = arc_dip_rate > 0.0 ? arc_dip_rate * std::sqrt(d0 * d0 + d1 * d1) : 0.0;
      b[k] = -gain * (s.h - inner_margin) - (d0 * f0 + d1 * f1 + d2 * f2) - s.dh_dt + margin;
      a += stride;
      ++k;
    }
  }
};

qp::SolverSettings with_least_violation(qp::SolverSettings settings, bool least_violation) {
  settings.least_violation = least_violation;
  return settings;
}

}  // namespace

Controller::Controller(const model::RobotModel& model, cbf::StaticObstacles obstacles,
                       const ControllerSettings& settings)
    : model_(model),
      settings_((settings.validate(), settings)),
      obstacle_term_(std::move(obstacles), settings.robot_radius, settings.obstacles),
      people_term_(settings.robot_radius, settings.people),
      anticipation_term_(settings.anticipation, settings.people, settings.robot_radius,
                         settings.person_gain),
      fov_term_(settings.fov),
      liveness_(settings.liveness),
      num_inputs_(model.num_inputs()),
      stl_slack_column_(num_inputs_),
      fov_slack_column_(num_inputs_ + 1),
      people_slack_column_(num_inputs_ + 2),
      reachable_speed_(std::min(settings.max_speed, model::max_planar_speed(model))),
      problem_(qp::Capacity{num_inputs_ + 3,
                            obstacle_term_.max_rows() + people_term_.max_rows() +
                                anticipation_term_.max_rows() + fov_term_.max_rows() +
                                stl_term_.max_rows() + safety_task_term_.max_rows() + 1 +
                                people_term_.settings().max_people,  // + no-closing rows
                            1}),
      qp_result_(problem_.capacity()),
      solver_(problem_.capacity(), with_least_violation(settings.solver, false)),
      fallback_solver_(problem_.capacity(), with_least_violation(settings.solver, true)) {
  samples_.resize(static_cast<std::size_t>(
      std::max({obstacle_term_.max_rows(), people_term_.max_rows(), anticipation_term_.max_rows(),
                fov_term_.max_rows(), stl_term_.max_rows(), safety_task_term_.max_rows()})));
  people_buffer_.resize(static_cast<std::size_t>(settings.people.max_people));
  people_order_.resize(static_cast<std::size_t>(settings.people.max_people));
  g_.resize(model::kStateSize, num_inputs_);
  input_lower_ = model.input_lower();
  input_upper_ = model.input_upper();
  previous_input_.setZero(num_inputs_);
  escape_input_.setZero(num_inputs_);
  step_aside_input_.setZero(num_inputs_);
}

void Controller::set_stl_barrier(cbf::BarrierProvider* provider) noexcept {
  stl_provider_ = provider;
  stl_term_.set_provider(provider);
  safety_task_term_.set_provider(provider);
}

void Controller::set_people_predictor(const cbf::PeoplePredictor* predictor) noexcept {
  anticipation_term_.set_predictor(predictor);
}

bool Controller::validate_observation(const Observation& obs) const noexcept {
  if (!std::isfinite(obs.time) || !obs.state.allFinite()) return false;
  if (obs.user && !(finite2(obs.user->position) && finite2(obs.user->velocity))) return false;
  for (const cbf::Person& p : obs.people) {
    if (!(finite2(p.position) && finite2(p.velocity) && std::isfinite(p.radius) &&
          p.radius >= 0.0)) {
      return false;
    }
  }
  if (obs.nominal && (obs.nominal->size() != num_inputs_ || !obs.nominal->allFinite())) {
    return false;
  }
  return true;
}

std::span<const cbf::Person> Controller::nearest_people(const Observation& obs,
                                                        int& dropped) noexcept {
  const std::size_t capacity = people_buffer_.size();
  dropped = 0;
  if (obs.people.size() <= capacity) return obs.people;

  // Keep the `capacity` nearest people: a max-heap on squared distance over preallocated
  // storage, so the farthest kept person is always at the front and nothing allocates.
  const Eigen::Vector2d p = obs.state.head<2>();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < obs.people.size(); ++i) {
    const double d2 = (obs.people[i].position - p).squaredNorm();
    if (kept < capacity) {
      people_order_[kept++] = {d2, static_cast<int>(i)};
      std::push_heap(people_order_.begin(), people_order_.begin() + static_cast<long>(kept));
    } else if (d2 < people_order_.front().first) {
      std::pop_heap(people_order_.begin(), people_order_.end());
      people_order_.back() = {d2, static_cast<int>(i)};
      std::push_heap(people_order_.begin(), people_order_.end());
    }
  }
  for (std::size_t k = 0; k < capacity; ++k) {
    people_buffer_[k] = obs.people[static_cast<std::size_t>(people_order_[k].second)];
  }
  dropped = static_cast<int>(obs.people.size() - capacity);
  return {people_buffer_.data(), capacity};
}

void Controller::build_cost(const Observation& obs, bool fallback, bool escape) noexcept {
  const int n = problem_.num_variables();
  problem_.H.setZero(n, n);
  problem_.f.setZero(n);
  // u^T Q u = 1/2 u^T (2Q) u; tracking adds w ||u - u_target||^2, the target the nominal or,
  // while escaping a standstill, the escape's command. The fallback prefers stopping: nothing
  // pulls it. It keeps the smoothing term: without it the command jumps between the
  // fallback's and the normal step's answers and chatters.
  escape = escape && !fallback;
  const model::Input* target =
      escape ? &escape_input_ : (!fallback && obs.nominal ? &*obs.nominal : nullptr);
  const double weight = escape ? kEscapeWeight * settings_.input_weight : settings_.nominal_weight;
  const bool track = target != nullptr && weight > 0.0;
  // The first step after construction or reset() has no previous command to stay close to.
  const double smoothing = has_previous_input_ ? settings_.smoothing_weight : 0.0;
  const double input_curvature =
      2.0 * (settings_.input_weight + (track ? weight : 0.0) + smoothing);
  for (int i = 0; i < num_inputs_; ++i) problem_.H(i, i) = input_curvature;
  if (track) problem_.f.head(num_inputs_) = -2.0 * weight * (*target);
  if (smoothing > 0.0) problem_.f.head(num_inputs_) -= 2.0 * smoothing * previous_input_;
  const double stl_scale = escape ? kEscapeStlScale : 1.0;
  problem_.H(stl_slack_column_, stl_slack_column_) =
      2.0 * stl_scale * settings_.stl_slack_quadratic_weight;
  problem_.H(fov_slack_column_, fov_slack_column_) = 2.0 * settings_.fov_slack_quadratic_weight;
  problem_.f(stl_slack_column_) = stl_scale * settings_.stl_slack_linear_weight;
  problem_.f(fov_slack_column_) = settings_.fov_slack_linear_weight;
  problem_.H(people_slack_column_, people_slack_column_) =
      2.0 *
      (fallback ? kPeopleSlackQuadraticWeight : settings_.anticipation_slack_quadratic_weight);
  problem_.f(people_slack_column_) =
      fallback ? kPeopleSlackLinearWeight : settings_.anticipation_slack_linear_weight;
}

void Controller::add_heading_cost(const model::State& x) noexcept {
  // Below this speed [m/s] the direction of travel says nothing; the heading is held.
  constexpr double kMinTravelSpeed = 0.1;
  // The wanted yaw rate: kTurnGain [1/s] times the heading error, at most kMaxTurnRate
  // [rad/s]: a guide turning calmly, not spinning.
  constexpr double kTurnGain = 2.0;
  constexpr double kMaxTurnRate = 1.5;
  // The weight makes the turn cost a quarter of the input cost of the same yaw rate: the
  // robot turns at 3/4 of the wanted rate when nothing else asks, and a FOV row (exact
  // penalty, 1e3 per metre) always outweighs it.
  constexpr double kTurnWeight = 3.0;
  if (recent_velocity_.norm() < kMinTravelSpeed) return;
  const double travel = std::atan2(recent_velocity_.y(), recent_velocity_.x());
  const double error = std::remainder(travel - x(2), 2.0 * std::numbers::pi);
  const double wanted = std::clamp(kTurnGain * error, -kMaxTurnRate, kMaxTurnRate);
  // omega = a u with a the yaw row of g; scale-free: w ||a||^2 = kTurnWeight input_weight.
  double a2 = 0.0;
  for (int i = 0; i < num_inputs_; ++i) a2 += g_(2, i) * g_(2, i);
  if (!(a2 > 0.0)) return;  // the model cannot turn
  const double w = kTurnWeight * settings_.input_weight / a2;
  for (int i = 0; i < num_inputs_; ++i) {
    for (int j = 0; j < num_inputs_; ++j) problem_.H(i, j) += 2.0 * w * g_(2, i) * g_(2, j);
    problem_.f(i) -= 2.0 * w * wanted * g_(2, i);
  }
}

Controller::TwistMap Controller::twist_to_input() const noexcept {
  // Least squares over the inputs: u = (g^T g + ridge)^-1 g^T twist. The ridge, far below the
  // entries, only keeps a model with fewer planar directions than inputs solvable.
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, model::kMaxInputs,
                               model::kMaxInputs>;
  Square normal = g_.transpose() * g_;
  const double ridge = 1e-12 * std::max(1.0, normal.trace());
  normal.diagonal().array() += ridge;
  return normal.ldlt().solve(g_.transpose());
}

bool Controller::input_for(const TwistMap& map, const Eigen::Vector2d& v, double omega,
                           model::Input& u) const noexcept {
  const Eigen::Vector3d twist(v.x() - drift_(0), v.y() - drift_(1), omega - drift_(2));
  u.noalias() = map * twist;
  // Only the planar velocity must come out exactly; the yaw rate is the model's best.
  return u.allFinite() && (g_.topRows<2>() * u - twist.head<2>()).norm() <= 1e-6 * (1.0 + v.norm());
}

bool Controller::plan_escape(const cbf::TermInput& input) noexcept {
  if (!liveness_.escaping(input.t)) return false;
  const LivenessSettings& live = liveness_.settings();
  const auto terms = blockers();
  const Eigen::Vector2d ahead = stl_progress_.normalized();
  Eigen::Vector2d direction;
  if (stl_progress_.isZero() || way_is_free(input, ahead, terms, live.clear_distance, samples_) ||
      !choose_escape_direction(input, stl_progress_, terms, live.clear_distance, liveness_.side(),
                               SideRule::kRequire, samples_, direction)) {
    liveness_.stop();
    return false;
  }
  return input_for(twist_to_input(), std::min(live.escape_speed, reachable_speed_) * direction, 0.0,
                   escape_input_);
}

void Controller::update_liveness(const cbf::TermInput& input, const StepResult& result) noexcept {
  if (!liveness_.observe(input.t, result.planar_speed, result.stl_slack > kSlackTolerance) ||
      stl_progress_.isZero()) {
    return;
  }
  // The first escape goes round on the side with the way most along the progress (ties to the
  // right); later ones prefer the side the last took, so that the robot does not go back and
  // forth in front of the same group.
  Eigen::Vector2d direction;
  if (choose_escape_direction(input, stl_progress_, blockers(), liveness_.settings().clear_distance,
                              liveness_.side(), SideRule::kPrefer, samples_, direction)) {
    const int side = side_of(stl_progress_, direction);
    liveness_.start(input.t, side != 0 ? side : (liveness_.side() != 0 ? liveness_.side() : -1));
  }
}

void Controller::build_bounds() noexcept {
  problem_.clear_constraints();
  // The model's wheel box, read at construction (models are immutable).
  problem_.lower.head(num_inputs_) = input_lower_;
  problem_.upper.head(num_inputs_) = input_upper_;
  // A slack column is pinned to 0 until its term writes a row.
  for (int column : {stl_slack_column_, fov_slack_column_, people_slack_column_}) {
    problem_.lower(column) = 0.0;
    problem_.upper(column) = 0.0;
  }
  cbf::write_speed_cap(g_, settings_.max_speed, problem_.num_variables(), problem_.cones[0]);
  problem_.set_num_cones(1);
  num_row_terms_ = 0;
  row_start_[0] = 0;
}

Eigen::Vector2d Controller::previous_velocity(const model::State& x) const noexcept {
  if (!has_previous_input_) return Eigen::Vector2d::Zero();
  const model::Twist twist = model_.body_twist(x, previous_input_);
  const double c = std::cos(x(2));
  const double s = std::sin(x(2));
  return {c * twist(0) - s * twist(1), s * twist(0) + c * twist(1)};
}

const Eigen::Vector2d& Controller::update_recent_velocity(const model::State& x,
                                                          double t) noexcept {
  const Eigen::Vector2d last = previous_velocity(x);
  const double tau = settings_.anticipation.velocity_smoothing;
  if (!has_recent_velocity_ || tau <= 0.0) {
    recent_velocity_ = last;
  } else {
    // An exponential average over time, not steps: the weight of the new sample follows the
    // time since the last (0 for a repeated time, 1 after a long gap).
    const double weight = std::clamp((t - recent_velocity_time_) / tau, 0.0, 1.0);
    recent_velocity_ += weight * (last - recent_velocity_);
  }
  has_recent_velocity_ = true;
  recent_velocity_time_ = t;
  return recent_velocity_;
}

double Controller::max_yaw_rate() const noexcept {
  double omega = 0.0;
  for (int i = 0; i < num_inputs_; ++i) {
    const double limit = std::max(std::abs(problem_.lower(i)), std::abs(problem_.upper(i)));
    omega += std::abs(g_(2, i)) * limit;
  }
  return omega;
}

void Controller::add_term_rows(const cbf::BarrierTerm& term, TermKind kind,
                               const cbf::TermInput& input, double gain, int slack_column,
                               double arc_dip_rate, StepResult& result,
                               int relaxable_rows) noexcept {
  const int written = term.write(input, std::span<cbf::BarrierSample>(samples_));
  TermReport& report = result.terms[static_cast<int>(kind)];
  report.rows = written;
  const int first = problem_.num_rows();
  const double inner_margin = kind == TermKind::kFieldOfView ? settings_.fov_margin : 0.0;
  const RowWriter writer{g_,
                         drift_,
                         gain,
                         arc_dip_rate,
                         inner_margin,
                         slack_column,
                         relaxable_rows,
                         num_inputs_,
                         problem_.num_variables()};
  const std::span<const cbf::BarrierSample> samples(samples_.data(),
                                                    static_cast<std::size_t>(written));
  const Eigen::Index stride = problem_.A.cols();
  double* a = problem_.A.data() + static_cast<Eigen::Index>(first) * stride;
  double* b = problem_.b.data() + first;
  switch (num_inputs_) {
    case 3:
      writer.write<3>(samples, a, stride, b, report.min_barrier);
      break;
    case 2:
      writer.write<2>(samples, a, stride, b, report.min_barrier);
      break;
    default:
      writer.write<1>(samples, a, stride, b, report.min_barrier);
      break;
  }
  problem_.set_num_rows(first + written);
  row_term_[static_cast<std::size_t>(num_row_terms_)] = kind;
  row_start_[static_cast<std::size_t>(++num_row_terms_)] = first + written;
  if (slack_column >= 0 && std::min(written, relaxable_rows) > 0) {
    problem_.upper(slack_column) = kInfinity;
  }
}

void Controller::write_no_closing_row(const model::State& x,
                                      const Eigen::Vector2d& position) noexcept {
  // d/dt ||p - position||^2 with the other held still: 2 (p - position)^T (f + g u) >= 0.
  const Eigen::Vector2d offset = x.head<2>() - position;
  const int row = problem_.num_rows();
  problem_.A.row(row).setZero();
  for (int i = 0; i < num_inputs_; ++i) {
    problem_.A(row, i) = offset.x() * g_(0, i) + offset.y() * g_(1, i);
  }
  problem_.b(row) = -(offset.x() * drift_(0) + offset.y() * drift_(1));
  problem_.set_num_rows(row + 1);
}

void Controller::add_no_closing_rows(const cbf::TermInput& input, int people_rows) noexcept {
  const int first = problem_.num_rows();
  if (input.user != nullptr) write_no_closing_row(input.x, input.user->position);
  // And every standing person within kNoClosingReach of their hard clearance: one standing
  // cannot get out of the way, so closing on them is the robot's doing alone (the fallback
  // steps seen among recorded crowds crept into standing people at 0.1-0.3 m/s for a second
  // or more while fleeing others). A walker is left to the people rows: closing on one that
  // walks on is how the robot flees another. Standing still meets every one of these rows,
  // so they never conflict.
  const double margin = people_term_.margin();
  const Eigen::Vector2d p = input.x.head<2>();
  for (int j = 0; j < people_rows; ++j) {
    const cbf::Person& person = input.people[static_cast<std::size_t>(j)];
    const double reach = person.radius + margin + kNoClosingReach;
    if (person.velocity.norm() < cbf::kStandingSpeed &&
        (p - person.position).squaredNorm() < reach * reach) {
      write_no_closing_row(input.x, person.position);
    }
  }
  if (problem_.num_rows() == first) return;
  row_term_[static_cast<std::size_t>(num_row_terms_)] = TermKind::kPeople;
  row_start_[static_cast<std::size_t>(++num_row_terms_)] = problem_.num_rows();
}

void Controller::fail(StepStatus status, StepResult& result) noexcept {
  result.status = status;
  result.input.setZero(num_inputs_);
  previous_input_.setZero(num_inputs_);
  has_previous_input_ = true;
  result.twist.setZero();
  result.planar_speed = 0.0;
  result.stl_slack = 0.0;
  result.fov_slack = 0.0;
  result.anticipation_slack = 0.0;
  result.people_slack = 0.0;
  result.num_active = 0;
}

void Controller::step(const Observation& obs, StepResult& result) noexcept {
  result.terms = {};
  result.num_active = 0;
  result.iterations = 0;
  result.people_dropped = 0;
  result.fallback = Fallback::kNone;
  result.people_slack = 0.0;
  result.escaping = false;
  result.relaxed_safety_task = -1;
  result.safety_task_violation = 0.0;
  result.qp_status = qp::Status::kInvalidInput;
  if (!validate_observation(obs)) return fail(StepStatus::kInvalidInput, result);

  const model::State& x = obs.state;
  model_.input_matrix(x, g_);
  drift_ = model_.drift(x);

  build_bounds();

  int dropped = 0;
  const cbf::User* user = obs.user ? &*obs.user : nullptr;
  const cbf::TermInput input{x, obs.time, nearest_people(obs, dropped), user,
                             update_recent_velocity(x, obs.time)};
  result.people_dropped = dropped;
  // The step order (docs/design/controller.md): the STL barrier advances to this step once,
  // here, and decides which hard tasks it hands over; every row below, in the first QP and in
  // the fallback alike, reads that one state.
  if (stl_provider_ != nullptr) stl_provider_->update(input, safety_task_term_.max_rows());

  // Hard rows get the sampled-data margin; see ControllerSettings::sampling_period.
  const double arc_dip_rate =
      settings_.sampling_period > 0.0
          ? 0.5 * max_yaw_rate() * reachable_speed_ * settings_.sampling_period
          : 0.0;
  bool out_of_reach = false;  // a people row alone asks more than the cap allows
  if (separate_safety_rows_) {
    add_term_rows(obstacle_term_, TermKind::kObstacles, input, settings_.obstacle_gain, -1,
                  arc_dip_rate, result);
    const int people_first = problem_.num_rows();
    add_term_rows(people_term_, TermKind::kPeople, input, settings_.person_gain, -1, arc_dip_rate,
                  result);
    out_of_reach = any_row_out_of_reach(people_first, problem_.num_rows() - people_first);
    add_term_rows(anticipation_term_, TermKind::kAnticipation, input, settings_.anticipation_gain,
                  people_slack_column_, 0.0, result);
  }
  // Static like the walls, so hard like them (in folded mode the provider has none to give).
  add_term_rows(safety_task_term_, TermKind::kSafetyTasks, input, settings_.obstacle_gain, -1,
                arc_dip_rate, result);
  add_soft_rows(input, result);
  result.escaping = plan_escape(input);
  build_cost(obs, false, result.escaping);
  if (settings_.heading == HeadingPolicy::kFaceMotion) add_heading_cost(x);

  // A row no command under the cap can meet dooms the first QP, and proving that through the
  // cone's multiplier costs tens of microseconds: go to the fallback at once.
  qp::Status qp_status =
      out_of_reach ? qp::Status::kInfeasible : solver_.solve(problem_, qp_result_);
  if (qp_status == qp::Status::kInfeasible) {
    qp_status = solve_fallback(obs, input, arc_dip_rate, result);
  }
  result.qp_status = qp_status;
  result.iterations = qp_result_.iterations;
  switch (qp_status) {
    case qp::Status::kSolved:
    case qp::Status::kInfeasible:
      fill_result(x, result);
      if (result.fallback == Fallback::kLeastViolation) note_relaxed_safety_task(result);
      if (result.fallback != Fallback::kNone) {
        result.status = StepStatus::kInfeasible;
      } else {
        // The anticipating rows are advice, not a requirement: their slack is reported
        // (anticipation_slack) but does not make the step "relaxed".
        const bool relaxed =
            result.stl_slack > kSlackTolerance || result.fov_slack > kSlackTolerance;
        result.status = relaxed ? StepStatus::kRelaxed : StepStatus::kSolved;
      }
      update_liveness(input, result);
      return;
    case qp::Status::kIterationLimit:
      return fail(StepStatus::kSolverFailure, result);
    case qp::Status::kInvalidInput:
      return fail(StepStatus::kInvalidInput, result);
  }
}

qp::Status Controller::solve_fallback(const Observation& obs, const cbf::TermInput& input,
                                      double arc_dip_rate, StepResult& result) noexcept {
  // The terms' reports describe the rows of the QP that was solved: this one.
  result.terms = {};
  build_bounds();
  result.escaping = false;
  build_cost(obs, true, false);
  int people_first = 0;
  int people_rows = 0;
  double capped = 0.0;  // the largest relaxation the capping below made
  if (separate_safety_rows_) {
    add_term_rows(obstacle_term_, TermKind::kObstacles, input, settings_.obstacle_gain, -1,
                  arc_dip_rate, result);
    // The user's row is the term's last and stays hard; the people rows before it give way.
    people_first = problem_.num_rows();
    people_rows =
        std::min(static_cast<int>(input.people.size()), people_term_.settings().max_people);
    add_term_rows(people_term_, TermKind::kPeople, input, settings_.person_gain,
                  people_slack_column_, arc_dip_rate, result, people_rows);
    capped = cap_people_rows(people_first, people_rows);
  }
  // The fallback keeps them hard with the obstacles: they are fixed sets too.
  add_term_rows(safety_task_term_, TermKind::kSafetyTasks, input, settings_.obstacle_gain, -1,
                arc_dip_rate, result);
  add_no_closing_rows(input, people_rows);
  const int hard_end = problem_.num_rows();  // the soft rows follow
  add_soft_rows(input, result);

  // Each person's row asks no more than the robot can do for it alone, the others unchanged:
  // one person walking in faster than the robot can retreat then does not loosen the rows of
  // the people around it. Where the capped rows still conflict, all of them give way by one
  // common slack; its exact penalty keeps it at 0 wherever the capped rows can hold, so one
  // QP answers both cases (proving the capped rows' conflict first and solving again cost the
  // p99 of a conflict step: 15.5 us, against 10 us allowed).
  if (people_rows > 0) problem_.upper(people_slack_column_) = kInfinity;
  const qp::Status status = fallback_solver_.solve(problem_, qp_result_);
  if (status == qp::Status::kSolved) {
    result.fallback = Fallback::kPeopleRelaxed;
    result.people_slack = capped + std::max(0.0, qp_result_.u(people_slack_column_));
    if (step_aside(input, people_first, people_rows, hard_end)) {
      result.fallback = Fallback::kSteppedAside;
    }
    return qp::Status::kInfeasible;  // the first QP's verdict: the hard rows conflicted
  }
  if (status == qp::Status::kInfeasible) result.fallback = Fallback::kLeastViolation;
  return status;
}

double Controller::input_part(int r, const model::Input& u) const noexcept {
  double au = 0.0;
  for (int i = 0; i < num_inputs_; ++i) au += problem_.A(r, i) * u(i);
  return au;
}

bool Controller::meets_hard_rows(const model::Input& u, int relaxed_first, int relaxed_count,
                                 int hard_end) const noexcept {
  constexpr double kTolerance = kCandidateRowTolerance;
  for (int i = 0; i < num_inputs_; ++i) {
    if (u(i) < problem_.lower(i) - kTolerance || u(i) > problem_.upper(i) + kTolerance) {
      return false;
    }
  }
  for (int r = 0; r < hard_end; ++r) {
    if (r >= relaxed_first && r < relaxed_first + relaxed_count) continue;
    if (input_part(r, u) < problem_.b(r) - kTolerance) return false;
  }
  return true;
}

bool Controller::keeps_view(const model::Input& u) const noexcept {
  // The FOV rows with the QP's own FOV slack: the user no further out of view than the QP's
  // command would leave them.
  constexpr double kTolerance = kCandidateRowTolerance;
  for (int j = 0; j < num_row_terms_; ++j) {
    const auto js = static_cast<std::size_t>(j);
    if (row_term_[js] != TermKind::kFieldOfView) continue;
    for (int r = row_start_[js]; r < row_start_[js + 1]; ++r) {
      const double au =
          problem_.A(r, fov_slack_column_) * qp_result_.u(fov_slack_column_) + input_part(r, u);
      if (au < problem_.b(r) - kTolerance) return false;
    }
  }
  return true;
}

bool Controller::step_aside(const cbf::TermInput& input, int relaxed_first, int relaxed_count,
                            int hard_end) noexcept {
  const double horizon = settings_.anticipation.horizon;
  if (!(horizon > 0.0)) return false;
  const Eigen::Vector2d p = input.x.head<2>();
  const double radius = settings_.robot_radius;
  const auto u_qp = qp_result_.u.head(num_inputs_);
  const Eigen::Vector2d own = g_.topRows<2>() * u_qp + drift_.head<2>();
  // A candidate changes the planar velocity only: it keeps the QP's turn, which the FOV rows
  // may need.
  const double omega = g_.row(2).dot(u_qp) + drift_(2);
  const double latest = earliest_contact(p, own, input.people, input.user, radius, horizon);
  if (latest == kInfinity) return false;  // the QP's command touches no one
  // Within the no-closing reach the robot does not close on anyone itself, walkers included:
  // a step aside that grazes a person walking away (parting, so it never touches on the
  // prediction) is the robot moving into them when they slow down.
  const double near = people_term_.margin() + kNoClosingReach;
  // The candidate that touches latest; of those as late, the nearest to the QP's command (and
  // of those the first). One no later than the QP's own command leaves it. Closing and the
  // times are cheap, the row checks are not: score every candidate, then check them best
  // first.
  constexpr int kCandidates =
      kStepAsideDirections * static_cast<int>(kStepAsideSpeedFractions.size());
  std::array<double, kCandidates> touch{};
  std::array<double, kCandidates> change{};
  for (int k = 0; k < kCandidates; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const Eigen::Vector2d v = step_aside_candidate(k, reachable_speed_);
    // The user's no-closing row, a hard row checked below, is this dot product: reject early.
    const bool closes_on_user =
        input.user != nullptr && (p - input.user->position).dot(v) < -kCandidateRowTolerance;
    touch[ks] = closes_on_user || closes_on_someone(p, v, input.people, near)
                    ? -kInfinity
                    : earliest_contact(p, v, input.people, input.user, radius, horizon);
    change[ks] = (v - own).squaredNorm();
  }
  const TwistMap map = twist_to_input();  // one factorisation for every candidate
  bool found = false;
  while (!found) {
    int best = -1;
    for (int k = 0; k < kCandidates; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      if (!(touch[ks] > latest)) continue;
      const auto bs = static_cast<std::size_t>(best);
      if (best < 0 || touch[ks] > touch[bs] ||
          (touch[ks] == touch[bs] && change[ks] < change[bs])) {
        best = k;
      }
    }
    if (best < 0) break;
    const Eigen::Vector2d v = step_aside_candidate(best, reachable_speed_);
    found = input_for(map, v, omega, step_aside_input_) &&
            meets_hard_rows(step_aside_input_, relaxed_first, relaxed_count, hard_end) &&
            keeps_view(step_aside_input_);
    touch[static_cast<std::size_t>(best)] = -kInfinity;  // checked
  }
  if (found) qp_result_.u.head(num_inputs_) = step_aside_input_;
  return found;
}

void Controller::add_soft_rows(const cbf::TermInput& input, StepResult& result) noexcept {
  if (settings_.enable_fov) {
    add_term_rows(fov_term_, TermKind::kFieldOfView, input, settings_.fov_gain, fov_slack_column_,
                  0.0, result);
  }
  add_term_rows(stl_term_, TermKind::kStl, input, settings_.stl_gain, stl_slack_column_, 0.0,
                result);
  // The STL term writes last, so its sample is the first in samples_.
  stl_progress_ = result.term(TermKind::kStl).rows > 0
                      ? Eigen::Vector2d(samples_[0].dh_dx.head<2>())
                      : Eigen::Vector2d::Zero();
}

double Controller::most_row_can_ask(int r) const noexcept {
  // A people row reads a u >= b with a u = dh/dp . v (people rows do not depend on the
  // heading; the drift is in b) and the speed cap allows any v with ||v|| <= reachable_speed().
  return reachable_speed_ * samples_[static_cast<std::size_t>(r)].dh_dx.head<2>().norm();
}

bool Controller::any_row_out_of_reach(int first, int count) const noexcept {
  for (int r = 0; r < count; ++r) {
    if (problem_.b(first + r) > most_row_can_ask(r)) return true;
  }
  return false;
}

double Controller::cap_people_rows(int first, int count) noexcept {
  // A hair below what the row can ask alone, so the capped row keeps an interior point.
  constexpr double kReachableFraction = 0.999;
  double largest = 0.0;
  for (int r = 0; r < count; ++r) {
    const double most = kReachableFraction * most_row_can_ask(r);
    double& b = problem_.b(first + r);
    if (b > most) {
      largest = std::max(largest, b - most);
      b = most;
    }
  }
  return largest;
}

void Controller::fill_result(const model::State& x, StepResult& result) noexcept {
  const qp::Vector& u = qp_result_.u;
  result.input = u.head(num_inputs_);
  previous_input_ = result.input;
  has_previous_input_ = true;
  result.stl_slack = std::max(0.0, u(stl_slack_column_));
  result.fov_slack = std::max(0.0, u(fov_slack_column_));
  result.anticipation_slack =
      result.fallback == Fallback::kNone ? std::max(0.0, u(people_slack_column_)) : 0.0;
  result.twist = model_.body_twist(x, result.input);
  result.planar_speed = cbf::planar_speed(g_, result.input);

  result.num_active = 0;
  for (int k = 0; k < qp_result_.num_active; ++k) {
    const qp::ActiveConstraint& c = qp_result_.active[static_cast<std::size_t>(k)];
    ActiveRow row;
    switch (c.kind) {
      case qp::ConstraintKind::kRow: {
        int j = 0;
        while (c.index >= row_start_[static_cast<std::size_t>(j + 1)]) ++j;
        const auto js = static_cast<std::size_t>(j);
        row = {ActiveRow::Kind::kTermRow, row_term_[js], c.index - row_start_[js]};
        break;
      }
      case qp::ConstraintKind::kLower:
      case qp::ConstraintKind::kUpper:
        row.kind =
            c.index < num_inputs_ ? ActiveRow::Kind::kInputBound : ActiveRow::Kind::kSlackBound;
        row.index = c.index;
        break;
      case qp::ConstraintKind::kCone:
        row.kind = ActiveRow::Kind::kSpeedCap;
        break;
    }
    result.active[static_cast<std::size_t>(result.num_active++)] = row;
  }
}

void Controller::note_relaxed_safety_task(StepResult& result) const noexcept {
  // A row counts as given up only beyond the solver's feasibility tolerance.
  constexpr double kViolationTolerance = 1e-7;
  for (int j = 0; j < num_row_terms_; ++j) {
    const auto js = static_cast<std::size_t>(j);
    if (row_term_[js] != TermKind::kSafetyTasks) continue;
    for (int r = row_start_[js]; r < row_start_[js + 1]; ++r) {
      const double deficit = problem_.b(r) - problem_.A.row(r).dot(qp_result_.u);
      if (deficit > kViolationTolerance && deficit > result.safety_task_violation) {
        result.safety_task_violation = deficit;
        result.relaxed_safety_task = safety_task_term_.task(r - row_start_[js]);
      }
    }
  }
}

}  // namespace cbfstl::control
