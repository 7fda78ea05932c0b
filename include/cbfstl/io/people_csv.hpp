#pragma once
/// \file
/// people.csv: the pedestrians of a run over time, one row per trace record (same times), so a
/// viewer can draw them without re-simulating the crowd. Header
/// `time,p0.x,p0.y,p0.vx,p0.vy,p0.present,p1.x,...` with the names of pedestrian_names(); the
/// same CSV rules as trace.csv (shortest round-trip numbers, `\n` line ends), so
/// stl::read_trace_csv reads it. Format in docs/outputs.md.

#include <filesystem>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/sim/pedestrians.hpp"
#include "cbfstl/sim/trace.hpp"
#include "cbfstl/stl/trace.hpp"

namespace cbfstl::io {

/// The crowd's pedestrians in crowd order (scripted first, then tracks): p0, p1, ...
[[nodiscard]] std::vector<std::string> pedestrian_names(const sim::Crowd& crowd);

/// Pedestrian `index` (crowd order) at time t [s].
[[nodiscard]] sim::PedestrianSample pedestrian_at(const sim::Crowd& crowd, std::size_t index,
                                                  double t) noexcept;

/// Body radius [m] of pedestrian `index` (crowd order).
[[nodiscard]] double pedestrian_radius(const sim::Crowd& crowd, std::size_t index) noexcept;

/// The column names after `time`: NAME.x, NAME.y, NAME.vx, NAME.vy, NAME.present per name.
[[nodiscard]] std::vector<std::string> people_columns(const sim::Crowd& crowd);

/// The pedestrians at the records' times as an stl::Trace with the columns of people_columns().
/// An absent pedestrian has present = 0, velocity 0, and the last position it was seen at in
/// this trace (before it was first seen: its first position, i.e. its first waypoint or track
/// sample). Throws cbfstl::Error if the records' times are not strictly increasing.
[[nodiscard]] stl::Trace people_trace(const sim::Crowd& crowd,
                                      std::span<const sim::TraceRecord> trace);

/// Writes people_trace(crowd, trace) as CSV (io::write_trace_csv): the header and one row per
/// record, at the record's time.
void write_people_csv(std::ostream& out, const sim::Crowd& crowd,
                      std::span<const sim::TraceRecord> trace);

/// write_people_csv into `path`, atomically (write_file_atomically).
void write_people_csv_file(const std::filesystem::path& path, const sim::Crowd& crowd,
                           std::span<const sim::TraceRecord> trace);

}  // namespace cbfstl::io
