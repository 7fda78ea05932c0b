#pragma once
// Field-by-field comparison of two io::RunData (a run in memory and its files read back): the
// scene and the events by their typed fields, the traces value by value and sign by sign.
// Header-only, for the io and the report tests alike.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <variant>

#include "cbfstl/io/outputs/run_data.hpp"

namespace cbfstl::testing {

/// A number as the JSON files keep it: a finite value exactly, a non-finite one as null, which
/// reads back as the field's "none" (NaN, or +inf where the reader says so).
inline bool same_as_written(double memory, double file) {
  return std::isfinite(memory) ? memory == file : !std::isfinite(file);
}
inline bool same_as_written(const std::optional<double>& memory,
                            const std::optional<double>& file) {
  return memory.has_value() == file.has_value() && (!memory || same_as_written(*memory, *file));
}

// EXPECT that two numbers are the same as written, naming the field.
#define CBFSTL_EXPECT_AS_WRITTEN(memory, file, field) \
  EXPECT_TRUE(::cbfstl::testing::same_as_written((memory).field, (file).field)) << #field

/// Every field summary.json holds (io::summary_from_json), one by one.
inline void expect_same_summary(const io::RunSummary& a, const io::RunSummary& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.expect.outcome, b.expect.outcome);
  EXPECT_EQ(a.expect.reason, b.expect.reason);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.pedestrian_model, b.pedestrian_model);
  EXPECT_EQ(a.version, b.version);
  CBFSTL_EXPECT_AS_WRITTEN(a, b, duration_s);
  EXPECT_EQ(a.specification, b.specification);
  CBFSTL_EXPECT_AS_WRITTEN(a, b, spec_start_s);
  CBFSTL_EXPECT_AS_WRITTEN(a, b, robustness);
  EXPECT_EQ(a.satisfied, b.satisfied);
  ASSERT_EQ(a.conjuncts.size(), b.conjuncts.size());
  for (std::size_t i = 0; i < a.conjuncts.size(); ++i) {
    EXPECT_EQ(a.conjuncts[i].text, b.conjuncts[i].text);
    CBFSTL_EXPECT_AS_WRITTEN(a.conjuncts[i], b.conjuncts[i], robustness);
    EXPECT_EQ(a.conjuncts[i].satisfied, b.conjuncts[i].satisfied);
  }
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].name, b.tasks[i].name);
    EXPECT_EQ(a.tasks[i].source, b.tasks[i].source);
    CBFSTL_EXPECT_AS_WRITTEN(a.tasks[i], b.tasks[i], robustness);
    EXPECT_EQ(a.tasks[i].satisfied, b.tasks[i].satisfied);
    CBFSTL_EXPECT_AS_WRITTEN(a.tasks[i], b.tasks[i], completion_time_s);
  }
  CBFSTL_EXPECT_AS_WRITTEN(a, b, speed_cap_mps);
  CBFSTL_EXPECT_AS_WRITTEN(a, b, guiding_from_s);
  CBFSTL_EXPECT_AS_WRITTEN(a, b, guiding_to_s);
  EXPECT_EQ(a.guiding_phase, b.guiding_phase);
  EXPECT_EQ(a.view_required, b.view_required);
  EXPECT_EQ(a.success, b.success);
  CBFSTL_EXPECT_AS_WRITTEN(a, b, time_to_goal_s);

  const sim::Metrics& m = a.metrics;
  const sim::Metrics& n = b.metrics;
  EXPECT_EQ(m.steps, n.steps);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, min_obstacle_clearance);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, min_pedestrian_clearance);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, min_user_clearance);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, min_clearance);
  EXPECT_EQ(m.collision_steps, n.collision_steps);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, max_planar_speed);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, in_view_ratio);
  EXPECT_EQ(m.reversal_bursts, n.reversal_bursts);
  EXPECT_EQ(m.relaxed_steps, n.relaxed_steps);
  EXPECT_EQ(m.infeasible_steps, n.infeasible_steps);
  EXPECT_EQ(m.failed_steps, n.failed_steps);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, step_time_p50_us);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, step_time_p99_us);
  CBFSTL_EXPECT_AS_WRITTEN(m, n, step_time_max_us);
  for (const auto field :
       {&sim::PathMetrics::from, &sim::PathMetrics::to, &sim::PathMetrics::length,
        &sim::PathMetrics::efficiency, &sim::PathMetrics::irregularity,
        &sim::PathMetrics::jerk_mean, &sim::PathMetrics::jerk_max}) {
    EXPECT_TRUE(same_as_written(m.path.*field, n.path.*field));
  }
  CBFSTL_EXPECT_AS_WRITTEN(m.freezing, n.freezing, time);
  CBFSTL_EXPECT_AS_WRITTEN(m.freezing, n.freezing, longest);
  const sim::ContactMetrics& c = m.contacts;
  const sim::ContactMetrics& d = n.contacts;
  EXPECT_EQ(c.pedestrian_by_cause, d.pedestrian_by_cause);
  EXPECT_EQ(c.user, d.user);
  EXPECT_EQ(c.obstacle, d.obstacle);
  EXPECT_EQ(c.robot_caused, d.robot_caused);
  ASSERT_EQ(c.contacts.size(), d.contacts.size());
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const sim::Contact& x = c.contacts[i];
    const sim::Contact& y = d.contacts[i];
    EXPECT_EQ(x.with, y.with);
    EXPECT_EQ(x.person, y.person);
    EXPECT_EQ(x.obstacle, y.obstacle);
    EXPECT_EQ(x.cause, y.cause);
    EXPECT_EQ(x.steps, y.steps);
    EXPECT_EQ(x.status, y.status);
    CBFSTL_EXPECT_AS_WRITTEN(x, y, start_time);
    CBFSTL_EXPECT_AS_WRITTEN(x, y, duration);
    CBFSTL_EXPECT_AS_WRITTEN(x, y, robot_speed);
    CBFSTL_EXPECT_AS_WRITTEN(x, y, min_clearance);
  }
  for (const auto space : {&sim::ProxemicsMetrics::intimate, &sim::ProxemicsMetrics::personal}) {
    const sim::ProxemicSpace& p = m.proxemics.*space;
    const sim::ProxemicSpace& q = n.proxemics.*space;
    CBFSTL_EXPECT_AS_WRITTEN(p, q, radius);
    CBFSTL_EXPECT_AS_WRITTEN(p, q, time);
    EXPECT_EQ(p.people, q.people);
  }
  CBFSTL_EXPECT_AS_WRITTEN(m.proxemics, n.proxemics, min_centre_distance);
  for (const auto field :
       {&sim::GuidedUserMetrics::out_of_view_time, &sim::GuidedUserMetrics::too_close_time,
        &sim::GuidedUserMetrics::too_far_time, &sim::GuidedUserMetrics::outside_sector_time,
        &sim::GuidedUserMetrics::distance_min, &sim::GuidedUserMetrics::distance_mean,
        &sim::GuidedUserMetrics::distance_max, &sim::GuidedUserMetrics::distance_p90}) {
    EXPECT_TRUE(same_as_written(m.user.*field, n.user.*field));
  }
}

inline void expect_same_events(const std::vector<io::Event>& memory,
                               const std::vector<io::Event>& file) {
  ASSERT_EQ(memory.size(), file.size());
  for (std::size_t i = 0; i < memory.size(); ++i) {
    SCOPED_TRACE("event " + std::to_string(i));
    const io::Event& a = memory[i];
    const io::Event& b = file[i];
    EXPECT_TRUE(same_as_written(a.time, b.time)) << a.time << " vs " << b.time;
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.kind, b.kind);
    ASSERT_EQ(a.details.size(), b.details.size());
    for (std::size_t d = 0; d < a.details.size(); ++d) {
      EXPECT_EQ(a.details[d].key, b.details[d].key);
      ASSERT_EQ(a.details[d].value.index(), b.details[d].value.index()) << a.details[d].key;
      if (const double* x = std::get_if<double>(&a.details[d].value)) {
        const double y = std::get<double>(b.details[d].value);
        EXPECT_TRUE(same_as_written(*x, y)) << a.details[d].key << ": " << *x << " vs " << y;
      } else {
        EXPECT_EQ(a.details[d].value, b.details[d].value) << a.details[d].key;
      }
    }
  }
}

inline void expect_same_trace(const stl::Trace& memory, const stl::Trace& file) {
  ASSERT_EQ(memory.names(), file.names());
  ASSERT_EQ(memory.size(), file.size());
  for (std::size_t k = 0; k < memory.size(); ++k) {
    ASSERT_EQ(memory.times()[k], file.times()[k]) << k;
  }
  for (std::size_t c = 0; c < memory.names().size(); ++c) {
    for (std::size_t k = 0; k < memory.size(); ++k) {
      // The same value and sign (0 and -0 compare equal but are written differently).
      ASSERT_EQ(memory.column(c)[k], file.column(c)[k]) << memory.names()[c] << " row " << k;
      ASSERT_EQ(std::signbit(memory.column(c)[k]), std::signbit(file.column(c)[k]))
          << memory.names()[c] << " row " << k;
    }
  }
}

/// Every field: the scene by Scene's operator== (each of its fields), the summary and the
/// events field by field, both traces value by value.
inline void expect_same_run_data(const io::RunData& memory, const io::RunData& file) {
  EXPECT_EQ(memory.scene, file.scene);
  expect_same_summary(memory.summary, file.summary);
  expect_same_events(memory.events, file.events);
  expect_same_trace(memory.trace, file.trace);
  expect_same_trace(memory.people, file.people);
}

}  // namespace cbfstl::testing
