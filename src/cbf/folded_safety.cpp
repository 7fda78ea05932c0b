#include "cbfstl/cbf/folded_safety.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::cbf {
namespace {

/// Terms with eta (h_k - min) above this weigh less than e^-40 ~ 4e-18 relative to the
/// smallest: below double round-off, skipped (as in the specification barrier).
constexpr double kNegligibleExponent = 40.0;

void write_person(const Eigen::Vector2d& p, const Eigen::Vector2d& position,
                  const Eigen::Vector2d& velocity, double clearance, BarrierSample& s) noexcept {
  const Eigen::Vector2d offset = p - position;
  const double distance = offset.norm();
  // The distance has no gradient at the centre: use the unit subgradient +x there.
  const Eigen::Vector2d n =
      distance > 0.0 ? Eigen::Vector2d(offset / distance) : Eigen::Vector2d::UnitX();
  s.h = distance - clearance;
  s.dh_dx << n.x(), n.y(), 0.0;
  s.dh_dt = -n.dot(velocity);
}

}  // namespace

void FoldedSafetySettings::validate() const {
  const cbfstl::internal::SettingCheck check("folded");
  check.positive("eta", eta);
  check.positive("robot_radius", robot_radius);
  obstacles.validate();
  people.validate();
}

BarrierSample smooth_minimum(std::span<const BarrierSample> terms, double eta) noexcept {
  std::size_t argmin = 0;
  bool nan = false;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    nan = nan || std::isnan(terms[k].h);
    if (terms[k].h < terms[argmin].h) argmin = k;
  }
  BarrierSample out = terms[argmin];
  if (nan) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    out.h = kNaN;
    out.dh_dx.setConstant(kNaN);
    out.dh_dt = kNaN;
    return out;
  }
  if (terms.size() == 1) return out;
  const double m = terms[argmin].h;
  double sum = 1.0;  // the smallest term weighs e^0
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const double z = eta * (terms[k].h - m);
    if (k == argmin || z > kNegligibleExponent) continue;
    const double w = std::exp(-z);
    sum += w;
    out.dh_dx += w * terms[k].dh_dx;
    out.dh_dt += w * terms[k].dh_dt;
  }
  out.h = m - std::log(sum) / eta;
  out.dh_dx /= sum;
  out.dh_dt /= sum;
  return out;
}

FoldedSafetyBarrier::FoldedSafetyBarrier(BarrierProvider* tasks, StaticObstacles obstacles,
                                         const FoldedSafetySettings& settings)
    : tasks_(tasks),
      obstacles_((settings.validate(), std::move(obstacles)), settings.robot_radius,
                 settings.obstacles),
      settings_(settings) {
  scratch_.resize(static_cast<std::size_t>(1 + obstacles_.max_rows() + settings.people.max_people +
                                           (settings.people.include_user ? 1 : 0)));
}

void FoldedSafetyBarrier::update(const TermInput& input, int /*hard_capacity*/) noexcept {
  if (tasks_ != nullptr) tasks_->update(input, 0);
}

int FoldedSafetyBarrier::write_terms(const TermInput& input,
                                     std::span<BarrierSample> out) const noexcept {
  std::size_t n = 0;
  if (!out.empty() && tasks_ != nullptr && tasks_->evaluate(input, out[0])) n = 1;
  n += static_cast<std::size_t>(obstacles_.write(input, out.subspan(n)));

  const Eigen::Vector2d p = input.x.head<2>();
  const PeopleTermSettings& people = settings_.people;
  const double margin = people_margin(settings_.robot_radius, people);
  const std::size_t max_people = static_cast<std::size_t>(people.max_people);
  for (std::size_t j = 0; j < input.people.size() && j < max_people && n < out.size(); ++j) {
    const Person& person = input.people[j];
    write_person(p, person.position, person.velocity, person.radius + margin, out[n++]);
  }
  if (people.include_user && input.user != nullptr && n < out.size()) {
    write_person(p, input.user->position, input.user->velocity, input.user->radius + margin,
                 out[n++]);
  }
  return static_cast<int>(n);
}

bool FoldedSafetyBarrier::evaluate(const TermInput& input, BarrierSample& out) const noexcept {
  const int n = write_terms(input, scratch_);
  if (n == 0) return false;
  out = smooth_minimum(std::span<const BarrierSample>(scratch_.data(), static_cast<std::size_t>(n)),
                       settings_.eta);
  return true;
}

}  // namespace cbfstl::cbf
