#pragma once
// Field-by-field comparison of two io::RunData (a run in memory and its files read back): the
// scene and the events by their typed fields, the traces value by value and sign by sign.
// Header-only, for the io and the report tests alike.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "cbfstl/io/outputs/run_data.hpp"

namespace cbfstl::testing {

/// A number as the JSON files keep it: a finite value exactly, a non-finite one as null, which
/// reads back as NaN (events.json's details, io::events_from_json).
inline bool same_as_written(double memory, double file) {
  return std::isfinite(memory) ? memory == file : std::isnan(file);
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

/// Every field: the scene by Scene's operator== (each of its fields), the summary, the events,
/// both traces.
inline void expect_same_run_data(const io::RunData& memory, const io::RunData& file) {
  EXPECT_EQ(memory.scene, file.scene);
  EXPECT_EQ(memory.summary, file.summary);
  expect_same_events(memory.events, file.events);
  expect_same_trace(memory.trace, file.trace);
  expect_same_trace(memory.people, file.people);
}

}  // namespace cbfstl::testing
