#include "cbfstl/io/outputs/run_data.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/events_json.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "cbfstl/io/outputs/trace_csv_reader.hpp"
#include "cbfstl/sim/user_view.hpp"

namespace cbfstl::io {
namespace {

// The whole file in one read into a string of its size (a stringstream would grow and copy
// a 5 MB trace several times).
std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path.string() + ": cannot open: " + std::strerror(errno));
  const std::streamoff size = in.tellg();
  in.seekg(0);
  std::string text(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad() || in.gcount() != static_cast<std::streamsize>(text.size())) {
    throw Error(path.string() + ": cannot read: " + std::strerror(errno));
  }
  return text;
}

std::size_t line_of(const std::string& text, std::size_t byte) {
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(std::min(byte, text.size()));
  return 1 + static_cast<std::size_t>(std::count(text.begin(), end, '\n'));
}

// Ordered: the readers keep the file's order (an event's details).
nlohmann::ordered_json read_json(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    // nlohmann's message repeats its own position; the line is what a reader needs.
    throw Error(path.string() + ":" + std::to_string(line_of(text, e.byte)) +
                ": not valid JSON: " + e.what());
  }
}

stl::Trace read_csv(const std::filesystem::path& path) {
  // parse_trace_csv names the file, line and column of a malformed value.
  return io::parse_trace_csv(read_text(path), path.string());
}

void require(bool ok, const std::filesystem::path& path, const std::string& what) {
  if (!ok) throw Error(path.string() + ": " + what);
}

// The rows and the columns every run has; user.in_view also unless `in_view` is false (a trace
// not yet given the column, with_in_view_column).
void check_trace(const stl::Trace& trace, const std::filesystem::path& path, bool in_view = true) {
  require(!trace.empty(), path, "no rows");
  for (const char* column : {"robot.x", "robot.y", "robot.theta", "user.x", "user.y",
                             "user.distance", "robot.speed", "status"}) {
    require(trace.find(column).has_value(), path, std::string("no column '") + column + "'");
  }
  if (in_view) require(trace.find("user.in_view").has_value(), path, "no column 'user.in_view'");
}

// A trace.csv written before the user.in_view column existed: the column computed once, from
// the FOV rows and the distance with the scene's band, by the run's own definition.
stl::Trace with_in_view_column(stl::Trace trace, const SceneFov& fov,
                               const std::filesystem::path& path) {
  if (trace.find("user.in_view")) return trace;
  const auto h1 = trace.find("fov.h1");
  const auto h2 = trace.find("fov.h2");
  const auto distance = trace.find("user.distance");
  require(h1 && h2 && distance, path,
          "no column 'user.in_view' (nor fov.h1 and fov.h2 to compute it from)");
  const sim::ViewBand band = sim::view_band(fov.distance_band, fov.min_distance, fov.max_distance);
  std::vector<double> in_view(trace.size());
  for (std::size_t r = 0; r < trace.size(); ++r) {
    const bool seen = sim::user_in_view(trace.column(*h1)[r], trace.column(*h2)[r],
                                        trace.column(*distance)[r], band);
    in_view[r] = seen ? 1.0 : 0.0;
  }
  std::vector<std::string> names = trace.names();
  std::vector<std::vector<double>> columns;
  columns.reserve(names.size() + 1);
  for (std::size_t c = 0; c < names.size(); ++c) {
    const auto column = trace.column(c);
    columns.emplace_back(column.begin(), column.end());
  }
  names.emplace_back("user.in_view");
  columns.push_back(std::move(in_view));
  const auto times = trace.times();
  return stl::Trace(std::move(names), std::vector<double>(times.begin(), times.end()),
                    std::move(columns));
}

// people.csv has one row per trace row at the same times, and the columns of scene.json's
// pedestrians.
void check_people(const stl::Trace& people, const stl::Trace& trace, const Scene& scene,
                  const std::filesystem::path& path) {
  for (const ScenePedestrian& pedestrian : scene.pedestrians) {
    const std::string& name = pedestrian.name;
    for (const char* field : {".x", ".y", ".vx", ".vy", ".present"}) {
      require(people.find(name + field).has_value(), path,
              "no column '" + name + field + "' (scene.json lists pedestrian '" + name + "')");
    }
  }
  require(people.size() == trace.size(), path,
          std::to_string(people.size()) + " rows, trace.csv has " + std::to_string(trace.size()));
  const auto a = people.times();
  const auto b = trace.times();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) {
      throw Error(path.string() + ":" + std::to_string(i + 2) + ": time " + std::to_string(a[i]) +
                  " differs from trace.csv's " + std::to_string(b[i]) + " at the same row");
    }
  }
}

}  // namespace

void check_run_data(const RunData& data, const std::filesystem::path& dir) {
  check_trace(data.trace, dir / "trace.csv");
  check_people(data.people, data.trace, data.scene, dir / "people.csv");
}

RunData read_run_data(const std::filesystem::path& dir, RunDataParts parts) {
  if (!std::filesystem::is_directory(dir)) {
    throw Error(dir.string() +
                ": not a run directory (expected the directory `cbfstl run --out` "
                "wrote)");
  }
  // Each file is checked as soon as it is read, so the first bad one is the one named.
  RunData data;
  const auto scene_path = dir / "scene.json";
  data.scene = scene_from_json(read_json(scene_path), scene_path.string());
  if (parts == RunDataParts::kAll) {
    const auto summary_path = dir / "summary.json";
    data.summary = summary_from_json(read_json(summary_path), summary_path.string());
    const auto events_path = dir / "events.json";
    data.events = events_from_json(read_json(events_path), events_path.string());
  }
  const auto trace_path = dir / "trace.csv";
  data.trace = read_csv(trace_path);
  check_trace(data.trace, trace_path, false);
  data.trace = with_in_view_column(std::move(data.trace), data.scene.fov, trace_path);
  const auto people_path = dir / "people.csv";
  data.people = read_csv(people_path);
  check_people(data.people, data.trace, data.scene, people_path);
  return data;
}

}  // namespace cbfstl::io
