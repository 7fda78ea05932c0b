#include "support/stl_barrier_fixtures.hpp"

namespace cbfstl::stl::testing {

const Vocabulary& barrier_vocabulary() {
  static const Vocabulary vocabulary = [] {
    Vocabulary v;
    v.add_place("A", Place{Eigen::Vector2d(2.0, 0.0), std::nullopt});
    v.add_place("B", Place{Eigen::Vector2d(2.0, 2.5), std::nullopt});
    v.add_place("C", Place{Eigen::Vector2d(-1.0, 1.0), std::nullopt});
    v.add_place("Home", Place{Eigen::Vector2d(0.0, 0.0), std::nullopt});
    v.add_region("Corridor", Region{{{-1.0, -1.0}, {6.0, -1.0}, {6.0, 1.0}, {-1.0, 1.0}}});
    return v;
  }();
  return vocabulary;
}

Specification parse_barrier_spec(std::string_view text) {
  return parse_specification(text, barrier_vocabulary());
}

BarrierInput barrier_input(double t, double x, double y, double theta, double ux, double uy,
                           double vx, double vy) {
  BarrierInput in;
  in.t = t;
  in.robot = Eigen::Vector3d(x, y, theta);
  in.user_position = Eigen::Vector2d(ux, uy);
  in.user_velocity = Eigen::Vector2d(vx, vy);
  return in;
}

}  // namespace cbfstl::stl::testing
