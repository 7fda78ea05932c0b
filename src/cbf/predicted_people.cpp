#include "cbfstl/cbf/predicted_people.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::cbf {
namespace {

using cbfstl::internal::format_number;

/// Nearer than this to the predicted path [m], the robot counts as on it.
constexpr double kOnPath = 1e-9;
/// How much a metre off a collision course raises the row [1], and beyond how many metres
/// off it the row is dropped.
constexpr double kCourseGain = 4.0;
constexpr double kCourseCutoff = 1.0;

/// The point of segment [a, b] (a at path time 0, b at 1 in the segment's own time) where
/// d(p, point) - growth * s is smallest, as s in [0, 1]: the disc around the path grows by
/// `growth` along the segment. d(p, a + s (b - a)) - growth s is convex in s; its stationary
/// point is s_c + growth l / (L sqrt(L^2 - growth^2)), s_c the foot of the perpendicular, l
/// the distance to the line and L = ||b - a||, clamped to [0, 1].
double worst_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b, double growth) noexcept {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  if (length2 <= growth * growth) return 1.0;  // the disc grows faster than it moves
  const double foot = (p - a).dot(d) / length2;
  const double lateral = (p - a - foot * d).norm();
  const double s = foot + growth * lateral / std::sqrt(length2 * (length2 - growth * growth));
  return std::clamp(s, 0.0, 1.0);
}

/// Where robot and person come nearest within the horizon, the robot keeping velocity v and
/// the person following its predicted path: `margin` is by how much they then stay clear of
/// the clearance grown to that time [m] (< 0: they meet), `time` when [s], `miss` the robot's
/// offset from the person then.
struct Approach {
  double margin = std::numeric_limits<double>::infinity();
  double time = 0.0;
  Eigen::Vector2d miss = Eigen::Vector2d::Zero();
};

Approach closest_approach(const Eigen::Vector2d& p, const Eigen::Vector2d& v,
                          const Eigen::Vector2d& start, std::span<const Eigen::Vector2d> path,
                          double step, double clearance, double growth) noexcept {
  // Segment by segment both move linearly: the person along its path, the robot at v. The
  // closest approach of the offset o(s) = o0 + s w over the segment's [0, step].
  Approach best;
  double nearest = std::numeric_limits<double>::infinity();
  Eigen::Vector2d from = start;
  double time = 0.0;
  for (const Eigen::Vector2d& to : path) {
    const Eigen::Vector2d offset = (p + time * v) - from;
    const Eigen::Vector2d closing = v - (to - from) / step;
    const double closing2 = closing.squaredNorm();
    const double s = closing2 > 0.0 ? std::clamp(-offset.dot(closing) / closing2, 0.0, step) : 0.0;
    const Eigen::Vector2d miss = offset + s * closing;
    const double distance = miss.norm();
    // Nearest by distance, the growth counted at that time: the growth would otherwise
    // make the nearest point jump between the path's start and a later segment.
    if (distance < nearest) {
      nearest = distance;
      best = {distance - (clearance + growth * (time + s)), time + s, miss};
    }
    from = to;
    time += step;
  }
  return best;
}

/// Nearer in time than this [s], a closest approach counts as this near: the row asks the
/// miss divided by the time left, which must stay bounded as the time goes to 0 (below it
/// the hard row is binding anyway).
constexpr double kMinLead = 0.5;
/// A sideways step counts at least this much of itself towards the miss [1].
constexpr double kMinAlignment = 0.5;
/// Ahead of a group member by less than this [cos of the angle between the miss and its
/// heading], or short of clearing it by less than this [m], its row is only partly the
/// group's (group_weight).
constexpr double kAheadBlend = 0.1;
constexpr double kThreatBlend = 0.25;
/// The unit normal to the left of a direction of travel.
Eigen::Vector2d left_of(const Eigen::Vector2d& direction) noexcept {
  const Eigen::Vector2d heading = direction.normalized();
  return {-heading.y(), heading.x()};
}

/// How far a person must stay from the robot's centre [m]: the hard rows' D_j grown so that
/// the hard row still holds where the person passes (the header's C_j).
double course_clearance(const Person& person, double margin, double hard_row_gain) noexcept {
  const double hard = person.radius + margin;
  const double pass = person.velocity.norm() / hard_row_gain;
  return std::sqrt(hard * hard + pass * pass);
}

/// The lateral band [low, high] a walker's group takes at look-ahead time `time`: each
/// member's offset from the walker along `left`, the unit normal to the left of the group's
/// mean velocity, widened by its clearance grown to that time. Members are found through
/// internal::WalkingGroups (transitively, at most 8). Every member of a group gets the same
/// frame, so they all send the robot the same way.
struct Band {
  double low = 0.0;
  double high = 0.0;
  double robot = 0.0;  ///< the robot's offset now, in the same frame
  Eigen::Vector2d left = Eigen::Vector2d::Zero();
  double weight = 0.0;  ///< how much of the member's row is the group's (group_weight)
  int members = 0;
};

Band group_band(std::span<const Person> people, std::span<const int> group, std::size_t walker,
                const Eigen::Vector2d& p, double time, double margin, double hard_row_gain,
                double spread) noexcept {
  Band band;
  band.members = static_cast<int>(group.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const int m : group) mean += people[static_cast<std::size_t>(m)].velocity;
  const Eigen::Vector2d left = left_of(mean);
  band.left = left;
  band.robot = (p - people[walker].position).dot(left);
  band.low = std::numeric_limits<double>::infinity();
  band.high = -std::numeric_limits<double>::infinity();
  for (const int m : group) {
    const Person& member = people[static_cast<std::size_t>(m)];
    const double offset = (member.position - people[walker].position).dot(left);
    const double reach =
        course_clearance(member, margin, hard_row_gain) + spread * member.velocity.norm() * time;
    band.low = std::min(band.low, offset - reach);
    band.high = std::max(band.high, offset + reach);
  }
  return band;
}

/// Which way a row asks the robot to move (unit) and by how much it then clears the person
/// (< 0: short of it) [m].
struct Clearing {
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();
  double to_clear = 0.0;
};

/// Whether the robot would be ahead of a walking person at the closest approach.
bool ahead_of(const Approach& approach, const Person& person) noexcept {
  return approach.miss.norm() > kOnPath && person.velocity.norm() > 0.0 &&
         approach.miss.dot(person.velocity) > 0.0;
}

/// Ahead of a walker at the closest approach: out of its way sideways, not on ahead of it,
/// which a faster walker catches up with, to the side the robot would pass on, the sideways
/// change moving the miss by its alignment with the miss direction (at least kMinAlignment
/// counted). Where the robot comes alongside, this is the miss direction itself.
Clearing own_side(const Approach& approach, const Person& person) noexcept {
  const Eigen::Vector2d left = left_of(person.velocity);
  const double side = approach.miss.dot(left);
  const double alignment = std::max(std::abs(side) / approach.miss.norm(), kMinAlignment);
  return {side >= 0.0 ? left : Eigen::Vector2d(-left), approach.margin / alignment};
}

/// Ahead of a member of a group: to the side of the group's band nearer the robot, the same
/// for every member, across this member's line if that side is beyond it.
Clearing group_side(const Approach& approach, const Band& band) noexcept {
  // The side from where the robot is now, not from the miss, which moves with the robot's
  // recent velocity: decided from the velocity, the side would follow the command it shapes.
  // Moving to one side moves the robot away from the band's middle, so the choice holds.
  const bool left = band.high - band.robot <= band.robot - band.low;
  const Eigen::Vector2d normal = left ? band.left : Eigen::Vector2d(-band.left);
  // The same lateral measure on both sides of the member's line: the robot's offset along
  // the normal at the closest approach less the clearance grown to then (||e|| - m).
  return {normal, approach.miss.dot(normal) - (approach.miss.norm() - approach.margin)};
}

/// How much of the group's row a member's row is [0, 1]: none where the member is not
/// walking at the robot (it is alongside or past) or where the robot would clear it anyway
/// (margin >= 0), all from kAheadBlend ahead of it and kThreatBlend short of clearing, so
/// that the row changes continuously as the member comes alongside or the course changes.
double group_weight(const Eigen::Vector2d& p, const Approach& approach,
                    const Person& person) noexcept {
  const Eigen::Vector2d offset = p - person.position;
  const double distance = offset.norm();
  const double walking = person.velocity.norm();
  if (distance <= kOnPath || walking <= 0.0) return 0.0;
  const double ahead = offset.dot(person.velocity) / (distance * walking);
  return std::clamp(ahead / kAheadBlend, 0.0, 1.0) *
         std::clamp(-approach.margin / kThreatBlend, 0.0, 1.0);
}

/// The course row of one person (the header's formulas) into `row`; false when there is
/// none: nearest now, where the hard row says all this one would.
bool write_course_row(const Approach& approach, const Person& person, const Band& band,
                      const Eigen::Vector2d& velocity, double horizon,
                      BarrierSample& row) noexcept {
  if (approach.time <= 0.0) return false;
  // Changing the velocity by dv moves the closest approach by lead dv (the envelope theorem:
  // the time of closest approach is stationary), so the row asks, along the miss direction n,
  // the change that clears the person by then: n.(v - v0) >= -margin / lead, written as a
  // sample with h = margin / lead, dh/dx = n, dh/dt = -n.v0 (and scaled, below). The
  // controller's anticipation gain scales how much of it one step asks (1: all).
  const double lead = std::max(approach.time, kMinLead);
  const double miss = approach.miss.norm();
  Clearing clearing;
  if (ahead_of(approach, person)) {
    clearing = own_side(approach, person);
  } else if (miss > kOnPath) {
    clearing = {approach.miss / miss, approach.margin};
  } else {
    // Dead on course: pass on the person's left, the right of the robot's relative motion.
    const Eigen::Vector2d relative = velocity - person.velocity;
    const double speed = relative.norm();
    clearing = {speed > 0.0 ? Eigen::Vector2d(relative.y(), -relative.x()) / speed
                            : Eigen::Vector2d(0.0, 1.0),
                approach.margin};
  }
  if (band.members >= 2 && band.weight > 0.0) {
    // The member's own row and the group's, mixed: their weighted sum, a row again.
    const Clearing group = group_side(approach, band);
    clearing = {band.weight * group.normal + (1.0 - band.weight) * clearing.normal,
                band.weight * group.to_clear + (1.0 - band.weight) * clearing.to_clear};
  }
  // The row scaled by horizon / lead: its slack costs more the sooner the contact, so an
  // imminent one outranks a task and a distant one yields to it.
  const double urgency = horizon / lead;
  row.h = urgency * clearing.to_clear / lead;
  row.dh_dx << urgency * clearing.normal.x(), urgency * clearing.normal.y(), 0.0;
  row.dh_dt = -urgency * clearing.normal.dot(velocity);
  return true;
}

/// The path row of one person (the header's formulas) into `row`, raised by kCourseGain times
/// the course margin `course` so that it fades in; false when the path's nearest point is
/// where the person stands (the hard row says all this one would).
bool write_path_row(const Eigen::Vector2d& p, const Person& person,
                    std::span<const Eigen::Vector2d> predicted, double step, double clearance,
                    double growth, double course, BarrierSample& row) noexcept {
  // h = min over the path of d(p, path point) - (D + growth * its time).
  double best = (p - person.position).norm() - clearance;
  Eigen::Vector2d nearest = person.position;
  double nearest_time = 0.0;
  Eigen::Vector2d from = person.position;
  double from_time = 0.0;
  for (const Eigen::Vector2d& to : predicted) {
    const double s = worst_on_segment(p, from, to, growth * step);
    const Eigen::Vector2d c = from + s * (to - from);
    const double time = from_time + s * step;
    const double h = (p - c).norm() - (clearance + growth * time);
    if (h < best) {
      best = h;
      nearest = c;
      nearest_time = time;
    }
    from = to;
    from_time += step;
  }
  if (nearest_time <= 0.0) return false;
  // The distance itself, not its square: its gradient has unit length even on the path,
  // where the squared distance's vanishes and the row could not say which way to go.
  const double distance = (p - nearest).norm();
  Eigen::Vector2d normal;
  if (distance > kOnPath) {
    normal = (p - nearest) / distance;
  } else {
    // On the path: step to the person's left (the side a person keeping right leaves free).
    normal = left_of(predicted.back() - person.position);
  }
  row.h = best + kCourseGain * std::max(0.0, course);
  row.dh_dx << normal.x(), normal.y(), 0.0;
  row.dh_dt = -normal.dot(person.velocity);
  return true;
}

}  // namespace

void ConstantVelocityPredictor::predict(const Person& person, double /*t*/, double step,
                                        std::span<Eigen::Vector2d> out) const noexcept {
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = person.position + static_cast<double>(k + 1) * step * person.velocity;
  }
}

void AnticipationSettings::validate() const {
  const cbfstl::internal::SettingCheck check("anticipation");
  check.non_negative("horizon", horizon);
  check.non_negative("spread", spread);
  check.non_negative("velocity_smoothing", velocity_smoothing);
  check.positive("step", step);
  check.require(std::ceil(horizon / step - 1e-9) <= kMaxPredictedPoints, "step", step,
                "must be >= horizon / " + std::to_string(kMaxPredictedPoints) + " = " +
                    format_number(horizon / kMaxPredictedPoints));
}

PredictedPeopleTerm::PredictedPeopleTerm(const AnticipationSettings& settings,
                                         const PeopleTermSettings& people, double robot_radius,
                                         double hard_row_gain)
    : settings_((settings.validate(), settings)),
      people_((people.validate(), people)),
      robot_radius_(robot_radius),
      hard_row_gain_(hard_row_gain > 0.0 ? hard_row_gain : std::numeric_limits<double>::infinity()),
      points_(
          settings.horizon > 0.0
              ? std::max(1, static_cast<int>(std::ceil(settings.horizon / settings.step - 1e-9)))
              : 0),
      predictor_(&constant_velocity_),
      groups_(people.max_people) {
  cbfstl::internal::SettingCheck("people").positive("robot_radius", robot_radius_);
}

void PredictedPeopleTerm::set_predictor(const PeoplePredictor* predictor) noexcept {
  predictor_ = predictor != nullptr ? predictor : &constant_velocity_;
}

int PredictedPeopleTerm::max_rows() const noexcept { return enabled() ? people_.max_people : 0; }

int PredictedPeopleTerm::write(const TermInput& input,
                               std::span<BarrierSample> out) const noexcept {
  if (!enabled()) return 0;
  const Eigen::Vector2d p = input.x.head<2>();
  const double margin = people_margin(robot_radius_, people_);
  // Equal steps ending at the horizon. Constant velocity predicts a straight path: one
  // segment is exact, and the rows' cost grows with the segments (100 people at 3 s in 0.5 s
  // steps: 5.5 against 4.4 us p50).
  const int points = predictor_ == &constant_velocity_ ? 1 : points_;
  const double step = settings_.horizon / points;
  std::array<Eigen::Vector2d, kMaxPredictedPoints> path;
  const std::span<Eigen::Vector2d> predicted(path.data(), static_cast<std::size_t>(points));
  std::size_t k = 0;
  const auto capacity = static_cast<std::size_t>(people_.max_people);
  groups_.start(input.people, margin);  // found when a row first needs its group
  for (std::size_t j = 0; j < input.people.size() && j < capacity && k < out.size(); ++j) {
    const Person& person = input.people[j];
    if (!person.anticipate) continue;
    const double clearance = course_clearance(person, margin, hard_row_gain_);
    const double growth = settings_.spread * person.velocity.norm();
    predictor_->predict(person, input.t, step, predicted);
    // More than kCourseCutoff off a collision course, no row: a row that appeared and
    // vanished with the course while it binds would switch the command back and forth.
    const Approach approach =
        closest_approach(p, input.velocity, person.position, predicted, step, clearance, growth);
    if (approach.margin > kCourseCutoff) continue;
    bool wrote = false;
    if (settings_.row == AnticipationRow::kCourse) {
      // The group is looked for only where its row would count.
      const double weight = settings_.groups ? group_weight(p, approach, person) : 0.0;
      Band band;
      if (weight > 0.0) {
        band = group_band(input.people, groups_.group_of(static_cast<int>(j)), j, p, approach.time,
                          margin, hard_row_gain_, settings_.spread);
        band.weight = weight;
      }
      wrote = write_course_row(approach, person, band, input.velocity, settings_.horizon, out[k]);
    } else {
      wrote =
          write_path_row(p, person, predicted, step, clearance, growth, approach.margin, out[k]);
    }
    if (wrote) ++k;
  }
  return static_cast<int>(k);
}

}  // namespace cbfstl::cbf
