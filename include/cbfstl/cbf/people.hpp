#pragma once
/// \file
/// Moving people (method.md section 5): for person j at o_j(t) with velocity v_j,
///     h = ||p - o_j||^2 - D_j^2,  D_j = r_j + R + d_safe,
///     dh/dx = [2 (p - o_j)^T, 0],  dh/dt = -2 (p - o_j)^T v_j.

#include "cbfstl/cbf/barrier.hpp"

namespace cbfstl::cbf {

/// The radii are not settings of the term: R is the robot's (given to the constructor), r_j
/// each person's and the user's as perceived (Person::radius, User::radius).
struct PeopleTermSettings {
  double safety_margin = 0.2;  ///< d_safe [m], >= 0; personal space beyond the body radius
  int max_people = 64;         ///< rows reserved; extra people beyond this are ignored (reported)
  /// Also treat the guided user as a person to avoid (radius User::radius).
  bool include_user = true;
  void validate() const;  ///< throws cbfstl::Error naming the field and value
};

/// How far beyond a person's radius the robot's centre stays [m]: R + d_safe. Every row that
/// keeps the robot off people (the hard rows, the anticipating rows, the folded barrier) reads
/// it from here.
[[nodiscard]] inline double people_margin(double robot_radius,
                                          const PeopleTermSettings& settings) noexcept {
  return robot_radius + settings.safety_margin;
}

/// One row per perceived person in input order, at most max_people (the rest are ignored; the
/// controller reports the overflow), then one for the user if include_user and a user is
/// perceived.
class PeopleTerm final : public BarrierTerm {
 public:
  /// `robot_radius` R [m], > 0 (throws cbfstl::Error otherwise, or for invalid settings).
  explicit PeopleTerm(double robot_radius, const PeopleTermSettings& settings = {});
  [[nodiscard]] int max_rows() const noexcept override;
  int write(const TermInput& input, std::span<BarrierSample> out) const noexcept override;
  [[nodiscard]] const PeopleTermSettings& settings() const noexcept { return settings_; }
  [[nodiscard]] double robot_radius() const noexcept { return robot_radius_; }
  /// people_margin() of this term's R and settings [m].
  [[nodiscard]] double margin() const noexcept { return people_margin(robot_radius_, settings_); }

 private:
  double robot_radius_;
  PeopleTermSettings settings_;
};

}  // namespace cbfstl::cbf
