#include "cbfstl/io/people_csv.hpp"

#include <ostream>

#include "cbfstl/io/atomic_file.hpp"
#include "cbfstl/io/trace_csv_writer.hpp"

namespace cbfstl::io {
namespace {

// x, y, vx, vy, present: the column group of one pedestrian (people_columns()).
constexpr std::size_t kFieldsPerPedestrian = 5;

// Where an absent pedestrian is drawn before it has been seen: where it will appear.
Eigen::Vector2d first_position(const sim::Crowd& crowd, std::size_t index) {
  const std::size_t scripted = crowd.scripted().size();
  if (index < scripted) return crowd.scripted()[index].settings().waypoints.front().position;
  return crowd.tracks()[index - scripted].samples().front().position;
}

}  // namespace

std::vector<std::string> pedestrian_names(const sim::Crowd& crowd) {
  std::vector<std::string> names;
  for (int i = 0; i < crowd.size(); ++i) names.emplace_back("p").append(std::to_string(i));
  return names;
}

sim::PedestrianSample pedestrian_at(const sim::Crowd& crowd, std::size_t index, double t) noexcept {
  const std::size_t scripted = crowd.scripted().size();
  if (index < scripted) return crowd.scripted()[index].at(t);
  return crowd.tracks()[index - scripted].at(t);
}

double pedestrian_radius(const sim::Crowd& crowd, std::size_t index) noexcept {
  const std::size_t scripted = crowd.scripted().size();
  if (index < scripted) return crowd.scripted()[index].settings().radius;
  return crowd.tracks()[index - scripted].radius();
}

std::vector<std::string> people_columns(const sim::Crowd& crowd) {
  std::vector<std::string> columns;
  for (const std::string& name : pedestrian_names(crowd)) {
    for (const char* field : {".x", ".y", ".vx", ".vy", ".present"}) {
      columns.push_back(name + field);
    }
  }
  return columns;
}

stl::Trace people_trace(const sim::Crowd& crowd, std::span<const sim::TraceRecord> trace) {
  std::vector<std::string> names = people_columns(crowd);
  std::vector<double> times;
  times.reserve(trace.size());
  std::vector<std::vector<double>> columns(names.size());
  for (auto& column : columns) column.reserve(trace.size());

  const auto count = static_cast<std::size_t>(crowd.size());
  std::vector<Eigen::Vector2d> last_seen(count);
  for (std::size_t i = 0; i < count; ++i) last_seen[i] = first_position(crowd, i);
  for (const sim::TraceRecord& record : trace) {
    times.push_back(record.time);
    for (std::size_t i = 0; i < count; ++i) {
      const sim::PedestrianSample sample = pedestrian_at(crowd, i, record.time);
      if (sample.present) last_seen[i] = sample.person.position;
      const Eigen::Vector2d velocity =
          sample.present ? sample.person.velocity : Eigen::Vector2d::Zero();
      std::vector<double>* column = columns.data() + kFieldsPerPedestrian * i;
      column[0].push_back(last_seen[i].x());
      column[1].push_back(last_seen[i].y());
      column[2].push_back(velocity.x());
      column[3].push_back(velocity.y());
      column[4].push_back(sample.present ? 1.0 : 0.0);
    }
  }
  return stl::Trace(std::move(names), std::move(times), std::move(columns));
}

void write_people_csv(std::ostream& out, const sim::Crowd& crowd,
                      std::span<const sim::TraceRecord> trace) {
  write_trace_csv(out, people_trace(crowd, trace));
}

void write_people_csv_file(const std::filesystem::path& path, const sim::Crowd& crowd,
                           std::span<const sim::TraceRecord> trace) {
  write_file_atomically(path, [&](std::ostream& out) { write_people_csv(out, crowd, trace); });
}

}  // namespace cbfstl::io
