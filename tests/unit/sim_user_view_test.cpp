// The user's view and why not: each reason of sim::user_view by hand, the guided-user
// statistics over the guiding phase from the records' classification (TraceRecord::user_view,
// which the runner fills with sim::user_view), and compute_metrics' in-view ratio from it.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cbfstl/sim/guided_user.hpp"
#include "cbfstl/sim/metrics.hpp"
#include "cbfstl/sim/user_view.hpp"

namespace cbfstl::sim {
namespace {

const ViewBand kBand{0.6, 3.0};

TEST(UserView, EachReasonByHand) {
  EXPECT_EQ(user_view(0.5, 0.5, 1.2, kBand), UserView::kInView);
  EXPECT_EQ(user_view(0.0, 0.0, 0.6, kBand), UserView::kInView);  // edges and band included
  EXPECT_EQ(user_view(0.5, 0.5, 3.0, kBand), UserView::kInView);
  EXPECT_EQ(user_view(0.5, 0.5, 0.4, kBand), UserView::kTooClose);
  EXPECT_EQ(user_view(0.5, 0.5, 4.0, kBand), UserView::kTooFar);
  EXPECT_EQ(user_view(-0.1, 0.5, 1.2, kBand), UserView::kOutsideSector);
  EXPECT_EQ(user_view(0.5, -0.1, 1.2, kBand), UserView::kOutsideSector);
  EXPECT_EQ(user_view(std::nan(""), 0.5, 1.2, kBand), UserView::kOutsideSector);
  // Both reasons: the distance is named.
  EXPECT_EQ(user_view(-0.1, 0.5, 0.4, kBand), UserView::kTooClose);
  EXPECT_EQ(user_view(-0.1, 0.5, 4.0, kBand), UserView::kTooFar);
  // Without a band only the sector counts.
  EXPECT_EQ(user_view(0.5, 0.5, 40.0), UserView::kInView);
  EXPECT_EQ(user_view(0.5, 0.5, 0.0), UserView::kInView);
  EXPECT_TRUE(user_in_view(0.5, 0.5, 1.2, kBand));
  EXPECT_FALSE(user_in_view(0.5, 0.5, 0.4, kBand));
}

TEST(UserView, NamesAreTheSummaryKeys) {
  EXPECT_EQ(to_string(UserView::kInView), "in_view");
  EXPECT_EQ(to_string(UserView::kTooClose), "too_close");
  EXPECT_EQ(to_string(UserView::kTooFar), "too_far");
  EXPECT_EQ(to_string(UserView::kOutsideSector), "outside_sector");
}

// 11 records 1 s apart, the user in view at 1 m; records 2, 3 too close (0.5 m), 5 too far
// (3.5 m), 7 outside the sector (at 2 m), 10 (the last, lasting 0) too far (4 m).
Trace guided() {
  Trace trace(11);
  for (std::size_t k = 0; k < trace.size(); ++k) {
    TraceRecord& r = trace[k];
    r.time = static_cast<double>(k);
    r.fov_h1 = 0.5;
    r.fov_h2 = 0.5;
    r.user_distance = 1.0;
    r.status = control::StepStatus::kSolved;
  }
  trace[2].user_distance = 0.5;
  trace[3].user_distance = 0.5;
  trace[5].user_distance = 3.5;
  trace[7].user_distance = 2.0;
  trace[7].fov_h1 = -0.2;
  trace[10].user_distance = 4.0;
  for (TraceRecord& r : trace) {
    r.user_position = {-r.user_distance, 0.0};                            // robot at 0
    r.user_view = user_view(r.fov_h1, r.fov_h2, r.user_distance, kBand);  // as the runner does
  }
  return trace;
}

TEST(UserView, TheBandOfAFovConstraint) {
  const ViewBand band = view_band(true, 0.6, 3.0);
  EXPECT_EQ(band.min_distance, 0.6);
  EXPECT_EQ(band.max_distance, 3.0);
  const ViewBand none = view_band(false, 0.6, 3.0);
  EXPECT_EQ(none.min_distance, 0.0);
  EXPECT_EQ(none.max_distance, std::numeric_limits<double>::infinity());
}

TEST(GuidedUser, OutOfViewTimeByReasonAndDistanceStatistics) {
  const GuidedUserMetrics m = compute_guided_user(guided(), MetricsSettings{});
  EXPECT_EQ(m.phase_steps, 11);
  EXPECT_EQ(m.in_view_steps, 6);
  EXPECT_DOUBLE_EQ(m.in_view_ratio(), 6.0 / 11.0);
  EXPECT_DOUBLE_EQ(m.too_close_time, 2.0);
  EXPECT_DOUBLE_EQ(m.too_far_time, 1.0);  // record 10 lasts 0
  EXPECT_DOUBLE_EQ(m.outside_sector_time, 1.0);
  EXPECT_DOUBLE_EQ(m.out_of_view_time, 4.0);
  EXPECT_DOUBLE_EQ(m.distance_min, 0.5);
  EXPECT_DOUBLE_EQ(m.distance_max, 4.0);
  EXPECT_DOUBLE_EQ(m.distance_mean, (6 * 1.0 + 2 * 0.5 + 3.5 + 2.0 + 4.0) / 11.0);
  // Sorted: 0.5 0.5 1 1 1 1 1 1 2 3.5 4; rank ceil(0.9 * 11) = 10: 3.5.
  EXPECT_DOUBLE_EQ(m.distance_p90, 3.5);
}

TEST(GuidedUser, OnlyThePhaseCounts) {
  MetricsSettings s;
  s.view_from = 4.0;
  s.view_to = 8.0;  // records 4 .. 8: too far at 5, outside at 7
  const GuidedUserMetrics m = compute_guided_user(guided(), s);
  EXPECT_EQ(m.phase_steps, 5);
  EXPECT_EQ(m.in_view_steps, 3);
  EXPECT_DOUBLE_EQ(m.too_far_time, 1.0);
  EXPECT_DOUBLE_EQ(m.outside_sector_time, 1.0);
  EXPECT_EQ(m.too_close_time, 0.0);
  EXPECT_DOUBLE_EQ(m.distance_max, 3.5);

  s.view_from = 20.0;
  s.view_to = 30.0;
  const GuidedUserMetrics none = compute_guided_user(guided(), s);
  EXPECT_TRUE(std::isnan(none.in_view_ratio()));
  EXPECT_TRUE(std::isnan(none.distance_mean));
}

TEST(GuidedUser, TheMetricsRatioCountsTheRecordedClassification) {
  Trace trace = guided();
  const Metrics m = compute_metrics(trace, World{}, nullptr, MetricsSettings{});
  EXPECT_DOUBLE_EQ(m.in_view_ratio, 6.0 / 11.0);
  EXPECT_DOUBLE_EQ(m.user.too_close_time, 2.0);
  // The metrics read the record's classification, not the rows: a record marked in view
  // counts although its rows say too close.
  trace[2].user_view = UserView::kInView;
  const Metrics changed = compute_metrics(trace, World{}, nullptr, MetricsSettings{});
  EXPECT_DOUBLE_EQ(changed.in_view_ratio, 7.0 / 11.0);
  EXPECT_DOUBLE_EQ(changed.user.too_close_time, 1.0);
}

}  // namespace
}  // namespace cbfstl::sim
