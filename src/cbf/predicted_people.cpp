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

/// By how much robot and person, the robot keeping velocity v and the person following its
/// predicted path, stay clear of the grown clearance within the horizon [m] (< 0: they meet).
double course_margin(const Eigen::Vector2d& p, const Eigen::Vector2d& v,
                     const Eigen::Vector2d& start, std::span<const Eigen::Vector2d> path,
                     double step, double clearance, double growth) noexcept {
  // Segment by segment both move linearly: the person along its path, the robot at v. The
  // closest approach of the offset o(s) = o0 + s w over the segment's [0, step].
  Eigen::Vector2d from = start;
  double time = 0.0;
  double margin = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& to : path) {
    const Eigen::Vector2d offset = from - (p + time * v);
    const Eigen::Vector2d closing = (to - from) / step - v;
    const double closing2 = closing.squaredNorm();
    const double s = closing2 > 0.0 ? std::clamp(-offset.dot(closing) / closing2, 0.0, step) : 0.0;
    margin = std::min(margin, (offset + s * closing).norm() - (clearance + growth * (time + s)));
    from = to;
    time += step;
  }
  return margin;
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
                                         const PeopleTermSettings& people, double hard_row_gain)
    : settings_((settings.validate(), settings)),
      people_((people.validate(), people)),
      hard_row_gain_(hard_row_gain > 0.0 ? hard_row_gain : std::numeric_limits<double>::infinity()),
      points_(
          settings.horizon > 0.0
              ? std::max(1, static_cast<int>(std::ceil(settings.horizon / settings.step - 1e-9)))
              : 0),
      predictor_(&constant_velocity_) {}

void PredictedPeopleTerm::set_predictor(const PeoplePredictor* predictor) noexcept {
  predictor_ = predictor != nullptr ? predictor : &constant_velocity_;
}

int PredictedPeopleTerm::max_rows() const noexcept { return enabled() ? people_.max_people : 0; }

int PredictedPeopleTerm::write(const TermInput& input,
                               std::span<BarrierSample> out) const noexcept {
  if (!enabled()) return 0;
  const Eigen::Vector2d p = input.x.head<2>();
  const double margin = people_.robot_radius + people_.safety_margin;
  // Equal steps ending at the horizon.
  const double step = settings_.horizon / points_;
  std::array<Eigen::Vector2d, kMaxPredictedPoints> path;
  const std::span<Eigen::Vector2d> predicted(path.data(), static_cast<std::size_t>(points_));
  std::size_t k = 0;
  const auto capacity = static_cast<std::size_t>(people_.max_people);
  for (std::size_t j = 0; j < input.people.size() && j < capacity && k < out.size(); ++j) {
    const Person& person = input.people[j];
    if (!person.anticipate) continue;
    const double hard_clearance = person.radius + margin;
    const double pass = person.velocity.norm() / hard_row_gain_;
    const double clearance = std::sqrt(hard_clearance * hard_clearance + pass * pass);
    const double growth = settings_.spread * person.velocity.norm();
    predictor_->predict(person, input.t, step, predicted);
    // Off a collision course by m, the row is raised by kCourseGain m, and dropped where
    // that puts it out of reach: a row that appears and vanishes with the course would
    // switch the command back and forth.
    const double course =
        course_margin(p, input.velocity, person.position, predicted, step, clearance, growth);
    if (course > kCourseCutoff) continue;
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
    // Nearest where the person stands: the hard row already says all this one would.
    if (nearest_time <= 0.0) continue;
    // The distance itself, not its square: its gradient has unit length even on the path,
    // where the squared distance's vanishes and the row could not say which way to go.
    const double distance = (p - nearest).norm();
    Eigen::Vector2d normal;
    if (distance > kOnPath) {
      normal = (p - nearest) / distance;
    } else {
      // On the path: step to the person's left (the side a person keeping right leaves free).
      const Eigen::Vector2d heading = (predicted.back() - person.position).normalized();
      normal = Eigen::Vector2d(-heading.y(), heading.x());
    }
    BarrierSample& s = out[k++];
    s.h = best + kCourseGain * std::max(0.0, course);
    s.dh_dx << normal.x(), normal.y(), 0.0;
    s.dh_dt = -normal.dot(person.velocity);
  }
  return static_cast<int>(k);
}

}  // namespace cbfstl::cbf
