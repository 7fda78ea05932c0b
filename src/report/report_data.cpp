#include "cbfstl/report/report_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace cbfstl::report {
namespace {

using Column = std::span<const double>;

// How a number is shortened in the report (see report_data.hpp).
struct Quantum {
  int decimals = -1;  // fixed decimals; -1: 4 significant digits
};
constexpr Quantum kSignificant{-1};
constexpr Quantum kMillimetre{3};
constexpr Quantum kCentimetre{2};
constexpr Quantum kTime{4};
constexpr Quantum kDecimetre{1};

void append_number(std::string& out, double value, Quantum q) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[40];
  char* end = nullptr;
  // Counts, flags and status codes are exact integers; keep them exact.
  if (value == std::trunc(value) && std::abs(value) < 1e9) {
    end = std::to_chars(buffer, buffer + sizeof buffer, static_cast<long long>(value)).ptr;
  } else if (q.decimals < 0) {
    end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 4).ptr;
  } else {
    const double scale = std::pow(10.0, q.decimals);
    const double rounded = std::round(value * scale) / scale;
    end = std::to_chars(buffer, buffer + sizeof buffer, rounded == 0.0 ? 0.0 : rounded).ptr;
  }
  out.append(buffer, end);
}

void append_string(std::string& out, const std::string& text) {
  out += nlohmann::json(text).dump();
}

// Appends `"key":[v0,v1,...]` over the given rows of a column.
void append_array(std::string& out, const std::string& key, std::span<const double> values,
                  Quantum q) {
  append_string(out, key);
  out += ":[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    append_number(out, values[i], q);
  }
  out += ']';
}

std::vector<double> pick(Column column, std::span<const std::size_t> rows) {
  std::vector<double> values;
  values.reserve(rows.size());
  for (const std::size_t r : rows) values.push_back(column[r]);
  return values;
}

std::optional<Column> column_of(const stl::Trace& trace, const std::string& name) {
  const auto index = trace.find(name);
  if (!index) return std::nullopt;
  return trace.column(*index);
}

// The trace columns the charts draw, in trace order.
std::vector<std::string> chart_columns(const stl::Trace& trace) {
  static const std::vector<std::string> kFixed = {
      "robot.speed",    "user.distance", "barrier.obstacles",
      "barrier.people", "barrier.fov",   "barrier.stl",
      "fov.h1",         "fov.h2",        "slack.stl",
      "slack.fov",      "status",        "step_time_us",
      "people.observed"};
  std::vector<std::string> names;
  for (const std::string& name : trace.names()) {
    const bool input =
        name.size() >= 2 && name[0] == 'u' &&
        std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (input || name.rfind("task.", 0) == 0 ||
        std::find(kFixed.begin(), kFixed.end(), name) != kFixed.end()) {
      names.push_back(name);
    }
  }
  return names;
}

// Min and max of the finite values of rows [begin, end); NaN when there is none.
std::pair<double, double> finite_range(Column column, std::size_t begin, std::size_t end) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t i = begin; i < end; ++i) {
    if (std::isfinite(column[i])) {
      lo = std::min(lo, column[i]);
      hi = std::max(hi, column[i]);
    }
  }
  if (lo > hi) return {std::nan(""), std::nan("")};
  return {lo, hi};
}

void append_series(std::string& out, const stl::Trace& trace, const ReportLimits& limits) {
  const std::size_t rows = trace.size();
  const std::vector<std::string> names = chart_columns(trace);
  const std::size_t max_points = std::max<std::size_t>(limits.max_chart_points, 2);
  const bool envelope = rows > max_points;
  // Two points per bucket in envelope mode.
  const std::size_t bucket = envelope ? (rows + max_points / 2 - 1) / (max_points / 2) : 1;
  std::vector<Column> columns;
  for (const std::string& name : names) columns.push_back(*column_of(trace, name));
  std::vector<double> time;
  std::vector<std::vector<double>> values(names.size());
  const Column times = trace.times();
  for (std::size_t begin = 0; begin < rows; begin += bucket) {
    const std::size_t end = std::min(rows, begin + bucket);
    if (!envelope) {
      time.push_back(times[begin]);
      for (std::size_t c = 0; c < names.size(); ++c) {
        values[c].push_back(columns[c][begin]);
      }
      continue;
    }
    // The bucket's minimum at its first time, its maximum at its middle time: drawn as a line,
    // the zig-zag fills the band the signal moved in.
    const std::size_t middle = std::min(end - 1, begin + bucket / 2);
    time.push_back(times[begin]);
    if (middle != begin) time.push_back(times[middle]);
    for (std::size_t c = 0; c < names.size(); ++c) {
      const auto [lo, hi] = finite_range(columns[c], begin, end);
      values[c].push_back(lo);
      if (middle != begin) values[c].push_back(hi);
    }
  }
  out += "\"series\":{\"rows\":" + std::to_string(rows) +
         ",\"envelope\":" + (envelope ? "true" : "false") +
         ",\"bucket\":" + std::to_string(bucket) + ",";
  append_array(out, "time", time, kTime);
  out += ",\"columns\":{";
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c > 0) out += ',';
    append_array(out, names[c], values[c], kSignificant);
  }
  out += "}}";
}

// The user is in view: inside the sector (h1, h2 >= 0) and, with the band, within it.
std::vector<double> in_view(const stl::Trace& trace, const nlohmann::json& fov,
                            std::span<const std::size_t> rows) {
  const auto h1 = column_of(trace, "fov.h1");
  const auto h2 = column_of(trace, "fov.h2");
  const Column distance = *column_of(trace, "user.distance");
  const bool band = fov.value("distance_band", false);
  const auto bound = [&](const char* key, double fallback) {
    return fov.contains(key) && fov[key].is_number() ? fov[key].get<double>() : fallback;
  };
  const double near = bound("min_distance", 0.0);
  const double far = bound("max_distance", std::numeric_limits<double>::infinity());
  std::vector<double> flags;
  for (const std::size_t r : rows) {
    const bool sector = h1 && h2 && (*h1)[r] >= 0.0 && (*h2)[r] >= 0.0;
    const bool within = !band || (distance[r] >= near && distance[r] <= far);
    flags.push_back(sector && within ? 1.0 : 0.0);
  }
  return flags;
}

void append_entity(std::string& out, const stl::Trace& trace, std::span<const std::size_t> rows,
                   const std::vector<std::pair<std::string, std::string>>& fields, Quantum q) {
  out += '{';
  bool first = true;
  for (const auto& [key, column] : fields) {
    const auto values = column_of(trace, column);
    if (!values) continue;
    if (!first) out += ',';
    first = false;
    append_array(out, key, pick(*values, rows),
                 key == "theta" || key == "heading" ? kMillimetre : q);
  }
  out += '}';
}

// Rows 0, k, 2k, ... and the last: at most max(2, max_frames) of them, with the smallest k.
std::vector<std::size_t> frame_rows(std::size_t rows, std::size_t max_frames, std::size_t& stride) {
  max_frames = std::max<std::size_t>(2, max_frames);
  stride = rows <= max_frames ? 1 : (rows - 1 + max_frames - 2) / (max_frames - 1);
  std::vector<std::size_t> picked;
  for (std::size_t r = 0; r < rows; r += stride) picked.push_back(r);
  if (!picked.empty() && picked.back() != rows - 1) picked.push_back(rows - 1);
  return picked;
}

void append_frames(std::string& out, const RunFiles& files, const ReportLimits& limits) {
  const stl::Trace& trace = files.trace;
  std::size_t stride = 1;
  const std::vector<std::size_t> picked = frame_rows(trace.size(), limits.max_frames, stride);
  out += "\"frames\":{\"rows\":" + std::to_string(trace.size()) +
         ",\"stride\":" + std::to_string(stride) + ",";
  append_array(out, "time", pick(trace.times(), picked), kTime);
  out += ",\"robot\":";
  append_entity(out, trace, picked,
                {{"x", "robot.x"},
                 {"y", "robot.y"},
                 {"theta", "robot.theta"},
                 {"vx", "robot.vx"},
                 {"vy", "robot.vy"}},
                kMillimetre);
  out += ",\"user\":";
  append_entity(out, trace, picked,
                {{"x", "user.x"},
                 {"y", "user.y"},
                 {"vx", "user.vx"},
                 {"vy", "user.vy"},
                 {"heading", "user.heading"},
                 {"detected", "user.detected"}},
                kMillimetre);
  out.pop_back();  // reopen the user object to add the view flag
  out += ',';
  append_array(out, "in_view", in_view(trace, files.scene["fov"], picked), kSignificant);
  out += "}}";
}

void append_crowd(std::string& out, const RunFiles& files, const ReportLimits& limits) {
  const stl::Trace& people = files.people;
  const std::size_t count = files.scene["pedestrians"].size();
  std::size_t stride = 1;
  const std::vector<std::size_t> picked = frame_rows(
      people.size(), limits.max_pedestrian_samples / std::max<std::size_t>(1, count), stride);
  out += "\"crowd\":{\"stride\":" + std::to_string(stride) + ",";
  append_array(out, "time", pick(people.times(), picked), kTime);
  out += ",\"people\":[";
  bool first = true;
  for (const nlohmann::json& pedestrian : files.scene["pedestrians"]) {
    const std::string name = pedestrian.value("name", "");
    const Column present = *column_of(people, name + ".present");
    out += first ? "{" : ",{";
    first = false;
    // Velocities only draw arrows: 0.1 m/s is plenty and halves their size.
    const char* fields[] = {"x", "y", "vx", "vy"};
    for (std::size_t f = 0; f < 4; ++f) {
      std::vector<double> values = pick(*column_of(people, name + "." + fields[f]), picked);
      // An absent pedestrian is not drawn: null.
      for (std::size_t i = 0; i < picked.size(); ++i) {
        if (present[picked[i]] == 0.0) values[i] = std::nan("");
      }
      if (f > 0) out += ',';
      append_array(out, fields[f], values, f < 2 ? kCentimetre : kDecimetre);
    }
    out += '}';
  }
  out += "]}";
}

}  // namespace

std::string report_data_json(const RunFiles& files, const ReportLimits& limits) {
  std::string out;
  out.reserve(1 << 20);
  out += "{\"format\":\"cbfstl-report-data/1\",\"scene\":" + files.scene.dump() +
         ",\"summary\":" + files.summary.dump() + ",\"events\":" + files.events.dump() + ",";
  append_series(out, files.trace, limits);
  out += ',';
  append_frames(out, files, limits);
  out += ',';
  append_crowd(out, files, limits);
  out += '}';
  // '<' only occurs inside JSON strings, where \u003c means the same: the text can then never
  // close the <script> element it is placed in.
  std::string safe;
  safe.reserve(out.size());
  for (const char c : out) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  return safe;
}

}  // namespace cbfstl::report
