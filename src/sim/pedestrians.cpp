#include "cbfstl/sim/pedestrians.hpp"

#include <algorithm>
#include <cmath>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::sim {
namespace {

using cbfstl::internal::format_value;
using cbfstl::internal::SettingCheck;

PedestrianSample present(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                         double radius) noexcept {
  return PedestrianSample{true, cbf::Person{position, velocity, radius}};
}

}  // namespace

void ScriptedPedestrianSettings::validate(const std::string& prefix) const {
  const SettingCheck check(prefix);
  check.positive("radius", radius);
  if (waypoints.empty()) check.fail("waypoints", "", "empty: needs >= 1");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const SettingCheck waypoint(check.path("waypoints[" + std::to_string(i) + "]"));
    waypoint.require(waypoints[i].position.allFinite(), "position", waypoints[i].position,
                     "must be finite");
    const bool has_leg = i + 1 < waypoints.size();
    if (has_leg) waypoint.positive("speed", waypoints[i].speed);
  }
  check.finite("start_time", start_time);
  check.require(end_time > start_time, "end_time", end_time,
                "must be > start_time = " + format_value(start_time));
}

ScriptedPedestrian::ScriptedPedestrian(ScriptedPedestrianSettings settings,
                                       const std::string& prefix)
    : settings_(std::move(settings)) {
  settings_.validate(prefix);
  const auto& w = settings_.waypoints;
  leg_end_.reserve(w.size());
  leg_end_.push_back(settings_.start_time);
  for (std::size_t i = 1; i < w.size(); ++i) {
    leg_end_.push_back(leg_end_.back() +
                       (w[i].position - w[i - 1].position).norm() / w[i - 1].speed);
  }
}

ScriptedPedestrian ScriptedPedestrian::constant_velocity(const Eigen::Vector2d& position,
                                                         const Eigen::Vector2d& velocity,
                                                         double radius, double start_time,
                                                         double end_time) {
  ScriptedPedestrianSettings settings;
  settings.radius = radius;
  settings.start_time = start_time;
  settings.end_time = end_time;
  const double speed = velocity.norm();
  if (speed > 0.0) {
    // One leg of one second, walked on for ever.
    settings.waypoints = {Waypoint{position, speed}, Waypoint{position + velocity, speed}};
    settings.at_end = EndBehavior::kContinue;
  } else {
    settings.waypoints = {Waypoint{position, 0.0}};
    settings.at_end = EndBehavior::kStand;
  }
  return ScriptedPedestrian(std::move(settings), "constant_velocity");
}

PedestrianSample ScriptedPedestrian::at(double t) const noexcept {
  const auto& w = settings_.waypoints;
  const double r = settings_.radius;
  if (!(t >= settings_.start_time) || t > settings_.end_time) return {};
  const double arrival = leg_end_.back();
  if (t >= arrival) {
    const Eigen::Vector2d& last = w.back().position;
    switch (settings_.at_end) {
      case EndBehavior::kStand:
        return present(last, Eigen::Vector2d::Zero(), r);
      case EndBehavior::kDisappear:
        // Present at the arrival instant itself, absent after.
        if (t > arrival) return {};
        return present(last, Eigen::Vector2d::Zero(), r);
      case EndBehavior::kContinue: {
        if (w.size() < 2) return present(last, Eigen::Vector2d::Zero(), r);
        const Eigen::Vector2d leg = last - w[w.size() - 2].position;
        const double length = leg.norm();
        const Eigen::Vector2d velocity =
            length > 0.0 ? Eigen::Vector2d(leg * (w[w.size() - 2].speed / length))
                         : Eigen::Vector2d::Zero();
        return present(last + velocity * (t - arrival), velocity, r);
      }
    }
  }
  // The leg i with leg_end_[i] <= t < leg_end_[i + 1]; zero-length legs take no time and are
  // skipped by upper_bound.
  const auto it = std::upper_bound(leg_end_.begin(), leg_end_.end(), t);
  const auto i = static_cast<std::size_t>(it - leg_end_.begin()) - 1;
  const Eigen::Vector2d leg = w[i + 1].position - w[i].position;
  const Eigen::Vector2d velocity = leg * (w[i].speed / leg.norm());
  return present(w[i].position + velocity * (t - leg_end_[i]), velocity, r);
}

TrackPedestrian::TrackPedestrian(std::vector<TrackSample> samples, double radius,
                                 const std::string& prefix)
    : samples_(std::move(samples)), radius_(radius) {
  const SettingCheck check(prefix);
  check.positive("radius", radius);
  if (samples_.empty()) check.fail("samples", "", "empty: needs >= 1");
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const SettingCheck sample(check.path("samples[" + std::to_string(i) + "]"));
    sample.finite("t", samples_[i].t);
    sample.require(samples_[i].position.allFinite(), "position", samples_[i].position,
                   "must be finite");
    if (i > 0) {
      sample.require(samples_[i].t > samples_[i - 1].t, "t", samples_[i].t,
                     "must be > the previous sample's t = " + format_value(samples_[i - 1].t));
    }
  }
}

PedestrianSample TrackPedestrian::at(double t) const noexcept {
  if (!(t >= samples_.front().t) || t > samples_.back().t) return {};
  if (samples_.size() == 1)
    return present(samples_.front().position, Eigen::Vector2d::Zero(), radius_);
  // Segment [i, i + 1] with samples_[i].t <= t < samples_[i + 1].t (the last one at the end).
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](double time, const TrackSample& s) { return time < s.t; });
  const std::size_t i =
      std::min(static_cast<std::size_t>(it - samples_.begin()) - 1, samples_.size() - 2);
  const TrackSample& a = samples_[i];
  const TrackSample& b = samples_[i + 1];
  const Eigen::Vector2d velocity = (b.position - a.position) / (b.t - a.t);
  return present(a.position + velocity * (t - a.t), velocity, radius_);
}

Crowd::Crowd(std::vector<ScriptedPedestrian> scripted, std::vector<TrackPedestrian> tracks)
    : scripted_(std::move(scripted)), tracks_(std::move(tracks)) {
  buffer_.resize(scripted_.size() + tracks_.size());
}

int Crowd::fill(double t, std::span<cbf::Person> out) const noexcept {
  int k = 0;
  const auto capacity = static_cast<int>(out.size());
  auto add = [&](const PedestrianSample& sample) {
    if (sample.present && k < capacity) out[static_cast<std::size_t>(k++)] = sample.person;
  };
  for (const ScriptedPedestrian& p : scripted_) add(p.at(t));
  for (const TrackPedestrian& p : tracks_) add(p.at(t));
  return k;
}

void Crowd::fill(double t, std::vector<cbf::Person>& out) const noexcept {
  out.clear();
  auto add = [&](const PedestrianSample& sample) {
    if (sample.present && out.size() < out.capacity()) out.push_back(sample.person);
  };
  for (const ScriptedPedestrian& p : scripted_) add(p.at(t));
  for (const TrackPedestrian& p : tracks_) add(p.at(t));
}

void Crowd::sample_all(double t, std::span<PedestrianSample> out) const noexcept {
  const std::size_t n = std::min(out.size(), buffer_.size());
  for (std::size_t i = 0; i < n; ++i) out[i] = member(i, t);
}

PedestrianSample Crowd::member(std::size_t index, double t) const noexcept {
  if (index < scripted_.size()) return scripted_[index].at(t);
  return tracks_[index - scripted_.size()].at(t);
}

Eigen::Vector2d Crowd::first_position(std::size_t index) const noexcept {
  if (index < scripted_.size()) return scripted_[index].settings().waypoints.front().position;
  return tracks_[index - scripted_.size()].samples().front().position;
}

double Crowd::first_time(std::size_t index) const noexcept {
  if (index < scripted_.size()) return scripted_[index].settings().start_time;
  return tracks_[index - scripted_.size()].start_time();
}

double Crowd::radius(std::size_t index) const noexcept {
  if (index < scripted_.size()) return scripted_[index].settings().radius;
  return tracks_[index - scripted_.size()].radius();
}

std::span<const cbf::Person> Crowd::at(double t) noexcept {
  const int k = fill(t, std::span<cbf::Person>(buffer_));
  return {buffer_.data(), static_cast<std::size_t>(k)};
}

}  // namespace cbfstl::sim
