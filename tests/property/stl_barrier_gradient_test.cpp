// dB/dx, dB/dp_user and the explicit dB/dt of compiled specifications against central
// differences at seeded random states and times. Points at a kink (norm at 0, min/abs/region
// switches) are recognised by two step sizes disagreeing and are skipped; most points count.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cbfstl/stl/barrier.hpp"
#include "support/stl_barrier_fixtures.hpp"

namespace cbfstl::stl {
namespace {

using testing::barrier_input;
using testing::parse_barrier_spec;

const char* const kSpecs[] = {
    "eventually[0,12] (dist(robot, A) < 0.3) and eventually[15,30] (dist(robot, B) < 0.3)",
    "always[0,20] (dist(robot, user) < 2.5 and in(robot, Corridor) > 0.1)",
    "eventually[0,20] (robot.x * robot.y + sqrt(1 + robot.x * robot.x) / (2 + "
    "abs(robot.theta)) > 1)",
    "(norm(robot.x - user.x, robot.y - user.y, 0.5) < 3) until[2,9] (max(robot.x - 1, "
    "min(robot.y, user.y)) > 0.5)",
    "always[0,9] not (robot.x - 3 * user.x > 4) and eventually[1,8] (-(robot.y) > -2 and "
    "in(robot.x + 0.1 * robot.theta, robot.y, Corridor) > 0.2)",
};

double value(SpecificationBarrier& b, const BarrierInput& in) {
  BarrierValue v;
  EXPECT_TRUE(b.evaluate(in, v));
  return v.value;
}

TEST(StlBarrierGradient, AnalyticDerivativesMatchCentralDifferences) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> pos(-4.0, 5.0);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> time(0.0, 6.0);
  int checked = 0;
  int total = 0;
  for (const char* text : kSpecs) {
    for (const BarrierPolicy policy : {BarrierPolicy::kAnytime, BarrierPolicy::kLindemann}) {
      BarrierSettings settings;
      settings.policy = policy;
      SpecificationBarrier b(parse_barrier_spec(text), settings);
      b.update(barrier_input(0.0, 0.2, -0.3, 0.1, -1.0, 0.2));
      for (int k = 0; k < 200; ++k) {
        BarrierInput in =
            barrier_input(time(rng), pos(rng), pos(rng), angle(rng), pos(rng), pos(rng), 0.0, 0.0);
        BarrierValue v;
        ASSERT_TRUE(b.evaluate(in, v)) << text;
        // Numeric partials: x, y, theta, user x, user y, t.
        double analytic[6] = {v.d_dx(0),    v.d_dx(1),    v.d_dx(2),
                              v.d_duser(0), v.d_duser(1), v.d_dt_explicit};
        bool smooth = true;
        double worst = 0.0;
        for (int c = 0; c < 6; ++c) {
          const auto partial = [&](double h) {
            BarrierInput plus = in;
            BarrierInput minus = in;
            double* p = c < 3 ? &plus.robot(c) : c < 5 ? &plus.user_position(c - 3) : &plus.t;
            double* m = c < 3 ? &minus.robot(c) : c < 5 ? &minus.user_position(c - 3) : &minus.t;
            *p += h;
            *m -= h;
            return (value(b, plus) - value(b, minus)) / (2.0 * h);
          };
          const double coarse = partial(1e-5);
          const double fine = partial(5e-6);
          if (std::abs(coarse - fine) > 1e-6 * (1.0 + std::abs(fine))) {
            smooth = false;
            break;
          }
          worst = std::max(worst, std::abs(fine - analytic[c]) / (1.0 + std::abs(fine)));
        }
        ++total;
        if (!smooth) continue;
        ++checked;
        EXPECT_LT(worst, 1e-6) << text << " at t = " << in.t << ", x = " << in.robot.transpose()
                               << ", user = " << in.user_position.transpose();
        // d_dt is what the CBF row needs: explicit part plus the user's motion.
        in.user_velocity = Eigen::Vector2d(0.3, -0.7);
        ASSERT_TRUE(b.evaluate(in, v));
        EXPECT_NEAR(v.d_dt, v.d_dt_explicit + 0.3 * v.d_duser(0) - 0.7 * v.d_duser(1), 1e-12);
      }
    }
  }
  EXPECT_GT(checked, total * 9 / 10);
}

}  // namespace
}  // namespace cbfstl::stl
