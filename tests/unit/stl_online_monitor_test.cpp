// Online monitor: answer timing by hand and rejected samples (no allocation per sample:
// stl_online_monitor_no_alloc_test.cpp).

#include <gtest/gtest.h>

#include <limits>

#include "cbfstl/stl/online_monitor.hpp"
#include "cbfstl/stl/parser.hpp"

namespace cbfstl::stl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(StlOnlineMonitor, BoundedFutureAnswersOnceTheWindowHasPassed) {
  OnlineMonitor m(parse_formula("eventually[0,2] x > 0"), {"x"});
  EXPECT_EQ(m.horizon(), 2.0);
  const double x[] = {-1, -2, 3, -4, -5, -6};
  // t = 0..5: the answer for t_i is final when a sample later than t_i + 2 arrives.
  for (int i = 0; i <= 2; ++i) {
    const auto r = m.push(i, std::span<const double>(&x[i], 1));
    EXPECT_EQ(r.status, PushStatus::kOk);
    EXPECT_TRUE(r.answers.empty()) << i;
  }
  auto r = m.push(3, std::span<const double>(&x[3], 1));
  ASSERT_EQ(r.answers.size(), 1u);
  EXPECT_EQ(r.answers[0].index, 0u);
  EXPECT_EQ(r.answers[0].robustness, 3);  // max(-1, -2, 3)
  EXPECT_EQ(r.answers[0].delay, 3.0);
  r = m.push(4, std::span<const double>(&x[4], 1));
  ASSERT_EQ(r.answers.size(), 1u);
  EXPECT_EQ(r.answers[0].robustness, 3);  // max(-2, 3, -4)
  // A gap finalises several answers at once.
  r = m.push(10, std::span<const double>(&x[5], 1));
  ASSERT_EQ(r.answers.size(), 3u);
  EXPECT_EQ(r.answers[0].robustness, 3);   // t=2: max(3, -4, -5)
  EXPECT_EQ(r.answers[1].robustness, -4);  // t=3: max(-4, -5)
  EXPECT_EQ(r.answers[2].robustness, -5);  // t=4: max(-5)
  const auto rest = m.finish();
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].index, 5u);
  EXPECT_EQ(rest[0].robustness, -6);
  EXPECT_EQ(rest[0].delay, 0.0);
}

TEST(StlOnlineMonitor, PastOperatorsAnswerImmediately) {
  OnlineMonitor m(parse_formula("x since[0,1] y > 0 and once[1,2] x"), {"x", "y"});
  EXPECT_EQ(m.horizon(), 0.0);
  const double s0[] = {1, 2};
  const double s1[] = {-1, -3};
  auto r = m.push(0, s0);
  ASSERT_EQ(r.answers.size(), 1u);
  EXPECT_EQ(r.answers[0].robustness, -kInf);  // once[1,2] x: empty window at t = 0
  r = m.push(1, s1);
  ASSERT_EQ(r.answers.size(), 1u);
  // since: max(min(y1 = -3), min(y0 = 2, x1 = -1)) = -1; once[1,2]: x0 = 1; and: -1
  EXPECT_EQ(r.answers[0].robustness, -1);
  EXPECT_EQ(r.answers[0].delay, 0.0);
}

TEST(StlOnlineMonitor, UnboundedFutureIsAnsweredByFinish) {
  OnlineMonitor m(parse_formula("always x"), {"x"});
  EXPECT_EQ(m.horizon(), kInf);
  const double x[] = {3, 1, 2};
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(m.push(i, std::span<const double>(&x[i], 1)).answers.empty());
  const auto r = m.finish();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].robustness, 1);
  EXPECT_EQ(r[2].robustness, 2);
  EXPECT_EQ(r[0].delay, 2.0);
}

TEST(StlOnlineMonitor, RejectsBadSamples) {
  OnlineMonitor m(parse_formula("x > 0"), {"x"});
  const double one[] = {1};
  const double two[] = {1, 2};
  EXPECT_EQ(m.push(0, two).status, PushStatus::kWrongSampleSize);
  EXPECT_EQ(m.push(0, one).status, PushStatus::kOk);
  EXPECT_EQ(m.push(0, one).status, PushStatus::kTimeNotIncreasing);
  EXPECT_EQ(m.push(std::nan(""), one).status, PushStatus::kTimeNotIncreasing);
  EXPECT_EQ(m.samples_seen(), 1u);
  (void)m.finish();
  EXPECT_EQ(m.push(5, one).status, PushStatus::kFinished);
}

TEST(StlOnlineMonitor, UnknownColumnIsASetupError) {
  try {
    OnlineMonitor m(parse_formula("always robot.xx > 0"), {"robot.x"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown signal 'robot.xx': the trace has no such column (did you mean 'robot.x'?)");
  }
}

}  // namespace
}  // namespace cbfstl::stl
