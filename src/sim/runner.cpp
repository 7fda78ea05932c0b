#include "cbfstl/sim/runner.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::sim {
namespace {

// Step counts beyond this are a typo in duration or period, not a simulation (10^8 records
// would be tens of gigabytes).
constexpr double kMaxSteps = 1e8;

}  // namespace

void RunnerSettings::validate() const {
  const cbfstl::internal::SettingCheck check("runner");
  check.positive("period", period);
  check.non_negative("duration", duration);
  check.require(duration / period <= kMaxSteps, "duration", duration,
                "too many steps for the period (more than 1e8)");
  check.finite("start_time", start_time);
}

Runner::Runner(control::Controller& controller, const Crowd& crowd,
               const FollowerSettings& follower, const DetectionSettings& detection,
               const RunnerSettings& settings, Mission* mission)
    : controller_(controller),
      crowd_(crowd),
      replay_(crowd),
      motion_(&replay_),
      mission_(mission),
      settings_(settings),
      follower_(follower),
      detector_(detection),
      fov_(controller.settings().fov),
      view_band_(view_band(controller.settings().fov)),
      people_(static_cast<std::size_t>(crowd.size()) + 1) {
  settings_.validate();
}

void Runner::set_crowd_motion(CrowdMotion* motion) {
  CrowdMotion* chosen = motion != nullptr ? motion : &replay_;
  if (chosen->size() != crowd_.size()) {
    throw Error("runner: the crowd motion has " + std::to_string(chosen->size()) +
                " pedestrians for a crowd of " + std::to_string(crowd_.size()));
  }
  motion_ = chosen;
}

int Runner::num_steps() const noexcept {
  return static_cast<int>(std::lround(settings_.duration / settings_.period)) + 1;
}

Trace Runner::run(const RunnerInitial& initial) {
  controller_.reset();
  rng_.seed(settings_.seed);
  detector_.reset();
  follower_.set_state(initial.user);
  robot_ = initial.robot;
  if (mission_ != nullptr) mission_->reset();
  motion_->reset(settings_.start_time);
  crowd_record_ = CrowdRecord(crowd_.size(), static_cast<std::size_t>(num_steps()));
  controller_.set_stl_barrier(mission_ != nullptr ? mission_->barrier() : nullptr);

  Trace trace(static_cast<std::size_t>(num_steps()));
  for (int k = 0; k < num_steps(); ++k) step(k, trace[static_cast<std::size_t>(k)]);
  return trace;
}

void Runner::step(int k, TraceRecord& record) noexcept {
  const double t = settings_.start_time + k * settings_.period;
  const FollowerState& user = follower_.state();
  const cbf::User perceived = follower_.observe();

  if (const auto detected_at = detector_.update(t, robot_, user.position)) {
    if (mission_ != nullptr) mission_->on_detection(*detected_at);
  }

  const std::span<PedestrianSample> samples = crowd_record_.step(static_cast<std::size_t>(k));
  motion_->sample(t, samples);
  std::size_t num_people = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!samples[i].present) continue;
    people_[num_people] = samples[i].person;
    people_[num_people++].id = static_cast<int>(i);  // crowd order, for predictors
  }
  control::Observation observation;
  observation.time = t;
  observation.state = robot_;
  if (detector_.detected()) {
    observation.user = perceived;
  } else if (settings_.undetected_user_as_pedestrian) {
    // Coming to be detected, the user stops beside the robot: no anticipating row.
    people_[num_people++] =
        cbf::Person{perceived.position, perceived.velocity, perceived.radius, -1, false};
  }
  observation.people = std::span<const cbf::Person>(people_.data(), num_people);

  if (settings_.record_step_time) {
    const auto start = std::chrono::steady_clock::now();
    controller_.step(observation, result_);
    const auto stop = std::chrono::steady_clock::now();
    record.step_time_us = std::chrono::duration<double, std::micro>(stop - start).count();
  } else {
    controller_.step(observation, result_);
    record.step_time_us = kNaN;
  }

  record.time = t;
  record.robot = robot_;
  record.input = result_.input;
  record.twist = result_.twist;
  record.planar_speed = result_.planar_speed;
  record.user_position = user.position;
  record.user_velocity = user.velocity;
  record.user_heading = user.heading;
  record.detected = detector_.detected();
  record.spec_clock = detector_.detected() ? t - *detector_.detection_time() : kNaN;
  for (int i = 0; i < control::kNumTermKinds; ++i) {
    const auto kind = static_cast<control::TermKind>(i);
    record.min_barrier[static_cast<std::size_t>(i)] = result_.term(kind).min_barrier;
    record.term_rows[static_cast<std::size_t>(i)] = result_.term(kind).rows;
  }

  // The FOV sector rows for the true user, whether or not the controller enforced them.
  std::array<cbf::BarrierSample, 4> fov_rows;
  cbf::TermInput fov_input;
  fov_input.x = robot_;
  fov_input.t = t;
  fov_input.user = &perceived;
  const int written = fov_.write(fov_input, fov_rows);
  record.fov_h1 = written >= 1 ? fov_rows[0].h : kNaN;
  record.fov_h2 = written >= 2 ? fov_rows[1].h : kNaN;
  record.user_distance = cbf::FieldOfViewTerm::relative_position(robot_, user.position).norm();
  record.user_view = user_view(record.fov_h1, record.fov_h2, record.user_distance, view_band_);

  record.stl_slack = result_.stl_slack;
  record.fov_slack = result_.fov_slack;
  record.anticipation_slack = result_.anticipation_slack;
  record.people_slack = result_.people_slack;
  record.fallback = result_.fallback;
  record.escaping = result_.escaping;
  record.status = result_.status;
  record.relaxed_safety_task = result_.relaxed_safety_task;
  record.safety_task_violation = result_.safety_task_violation;
  record.num_active = result_.num_active;
  format_active_rows(result_, record.active_text);
  record.iterations = result_.iterations;
  record.people_observed = static_cast<int>(num_people);
  record.people_dropped = result_.people_dropped;
  record.num_tasks = 0;
  if (mission_ != nullptr) mission_->on_step(t, robot_, perceived, record);
  if (observer_ != nullptr) observer_->after_step(controller_, record);

  // Zero-order hold: the command is held over [t, t + T); the user reacts to the robot pose
  // at the start of the step.
  const model::State robot_before = robot_;
  robot_ = controller_.model().integrate(robot_, result_.input, settings_.period);
  Surroundings surroundings;
  surroundings.robot_position = robot_before.head<2>();
  surroundings.robot_velocity = (robot_.head<2>() - robot_before.head<2>()) / settings_.period;
  surroundings.robot_radius = controller_.settings().robot_radius;
  surroundings.user_position = user.position;
  surroundings.user_velocity = user.velocity;
  surroundings.user_radius = follower_.settings().radius;
  motion_->advance(t, settings_.period, surroundings);
  follower_.step(robot_before, settings_.period, rng_);
}

}  // namespace cbfstl::sim
