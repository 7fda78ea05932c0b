#include "cbfstl/report/run_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "cbfstl/error.hpp"
#include "cbfstl/stl/trace_csv.hpp"

namespace cbfstl::report {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path.string() + ": cannot read: " + std::strerror(errno));
  return std::move(text).str();
}

std::size_t line_of(const std::string& text, std::size_t byte) {
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(std::min(byte, text.size()));
  return 1 + static_cast<std::size_t>(std::count(text.begin(), end, '\n'));
}

nlohmann::json read_json(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message repeats its own position; the line is what a reader needs.
    throw Error(path.string() + ":" + std::to_string(line_of(text, e.byte)) +
                ": not valid JSON: " + e.what());
  }
}

stl::Trace read_csv(const std::filesystem::path& path) {
  // parse_trace_csv names the file, line and column of a malformed value.
  return stl::parse_trace_csv(read_text(path), path.string());
}

void require(bool ok, const std::filesystem::path& path, const std::string& what) {
  if (!ok) throw Error(path.string() + ": " + what);
}

void check_scene(const nlohmann::json& scene, const std::filesystem::path& path) {
  require(scene.is_object(), path, "expected a JSON object");
  require(scene.value("format", "") == "cbfstl-scene/1", path,
          "format: expected \"cbfstl-scene/1\"");
  for (const char* key : {"world", "robot", "user", "fov", "pedestrians", "tasks", "sim"}) {
    require(scene.contains(key), path, std::string("missing key '") + key + "'");
  }
  require(scene["pedestrians"].is_array(), path, "pedestrians: expected an array");
  require(scene["tasks"].is_array(), path, "tasks: expected an array");
}

void check_trace(const stl::Trace& trace, const std::filesystem::path& path) {
  require(!trace.empty(), path, "no rows");
  for (const char* column : {"robot.x", "robot.y", "robot.theta", "user.x", "user.y",
                             "user.distance", "robot.speed", "status"}) {
    require(trace.find(column).has_value(), path, std::string("no column '") + column + "'");
  }
}

// people.csv has one row per trace row at the same times, and the columns of scene.json's
// pedestrians.
void check_people(const stl::Trace& people, const stl::Trace& trace, const nlohmann::json& scene,
                  const std::filesystem::path& path) {
  for (const nlohmann::json& pedestrian : scene["pedestrians"]) {
    const std::string name = pedestrian.value("name", "");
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

RunFiles read_run_files(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw Error(dir.string() +
                ": not a run directory (expected the directory `cbfstl run --out` "
                "wrote)");
  }
  RunFiles files;
  const auto scene_path = dir / "scene.json";
  files.scene = read_json(scene_path);
  check_scene(files.scene, scene_path);
  const auto summary_path = dir / "summary.json";
  files.summary = read_json(summary_path);
  require(files.summary.is_object(), summary_path, "expected a JSON object");
  const auto events_path = dir / "events.json";
  files.events = read_json(events_path);
  require(files.events.is_array(), events_path, "expected a JSON array");
  const auto trace_path = dir / "trace.csv";
  files.trace = read_csv(trace_path);
  check_trace(files.trace, trace_path);
  const auto people_path = dir / "people.csv";
  files.people = read_csv(people_path);
  check_people(files.people, files.trace, files.scene, people_path);
  return files;
}

}  // namespace cbfstl::report
