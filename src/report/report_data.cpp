#include "cbfstl/report/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <span>
#include <string_view>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/events_json.hpp"
#include "cbfstl/io/outputs/plain_json.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "report/number_text.hpp"

namespace cbfstl::report {
namespace {

using Column = std::span<const double>;

using internal::NumberQuantum;
// How each kind of number is shortened (see report_data.hpp).
constexpr NumberQuantum kSignificant = internal::kFourSignificantDigits;
constexpr NumberQuantum kMillimetre{3};
constexpr NumberQuantum kCentimetre{2};
constexpr NumberQuantum kTime{4};
constexpr NumberQuantum kDecimetre{1};

// Where the data's text goes: a string (report_data_json) or, in chunks, a stream
// (write_report_data), so a page of megabytes is never held whole in memory.
//
// '<' only occurs inside JSON strings, where \u003c means the same: the text can then never
// close the <script> element it is placed in. Numbers never contain it, so the text usually
// passes as it is.
class Sink {
 public:
  explicit Sink(std::ostream* stream) : stream_(stream) {
    if (stream_ != nullptr) text_.reserve(2 * kChunkBytes);
  }
  /// The text not yet handed on; append to it.
  std::string& text() noexcept { return text_; }
  /// Hands the text on once a chunk has gathered (nothing when writing to a string).
  void flush_if_full() {
    if (stream_ != nullptr && text_.size() >= kChunkBytes) flush();
  }
  void flush() {
    if (stream_ == nullptr) return;
    escape(text_, [this](std::string_view part) {
      stream_->write(part.data(), static_cast<std::streamsize>(part.size()));
    });
    text_.clear();  // keeps its capacity for the next chunk
  }
  /// The whole text (string mode).
  std::string take() {
    if (text_.find('<') == std::string::npos) return std::move(text_);
    std::string safe;
    safe.reserve(text_.size() + 64);
    escape(text_, [&safe](std::string_view part) { safe.append(part); });
    return safe;
  }

 private:
  static constexpr std::size_t kChunkBytes = std::size_t{1} << 16;

  // Hands `text` on in parts, each '<' replaced by \u003c.
  template <typename Emit>
  static void escape(std::string_view text, Emit&& emit) {
    std::size_t from = 0;
    for (std::size_t at = text.find('<'); at != std::string_view::npos;
         from = at + 1, at = text.find('<', from)) {
      emit(text.substr(from, at - from));
      emit(std::string_view("\\u003c"));
    }
    emit(text.substr(from));
  }

  std::ostream* stream_;
  std::string text_;
};

void append_number(std::string& out, double value, NumberQuantum q) {
  char buffer[internal::kMaxNumberText];
  out.append(buffer, internal::write_number(buffer, value, q));
}

void append_key(std::string& out, const std::string& key) {
  out += nlohmann::json(key).dump();
  out += ':';
}

// Appends `"key":[v0,v1,...]`.
void append_array(Sink& sink, const std::string& key, std::span<const double> values,
                  NumberQuantum q) {
  std::string& out = sink.text();
  append_key(out, key);
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    append_number(out, values[i], q);
  }
  out += ']';
  sink.flush_if_full();
}

// Appends `"key":[column[r0],column[r1],...]` over `rows`; a row where `hidden` (if given) is 0
// is null.
void append_rows(Sink& sink, const std::string& key, Column column,
                 std::span<const std::size_t> rows, NumberQuantum q,
                 std::optional<Column> shown = std::nullopt) {
  std::string& out = sink.text();
  append_key(out, key);
  out += '[';
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) out += ',';
    const std::size_t r = rows[i];
    append_number(out, shown && (*shown)[r] == 0.0 ? std::nan("") : column[r], q);
  }
  out += ']';
  sink.flush_if_full();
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

void append_series(Sink& sink, const stl::Trace& trace, const ReportLimits& limits) {
  const std::size_t rows = trace.size();
  const std::vector<std::string> names = chart_columns(trace);
  const std::size_t max_points = std::max<std::size_t>(limits.max_chart_points, 2);
  const bool envelope = rows > max_points;
  // Two points per bucket in envelope mode.
  const std::size_t bucket = envelope ? (rows + max_points / 2 - 1) / (max_points / 2) : 1;
  const Column times = trace.times();
  sink.text() += "\"series\":{\"rows\":" + std::to_string(rows) +
                 ",\"envelope\":" + (envelope ? "true" : "false") +
                 ",\"bucket\":" + std::to_string(bucket) + ",";
  if (!envelope) {
    // Every sample as it is: straight from the trace's columns.
    append_array(sink, "time", times, kTime);
    sink.text() += ",\"columns\":{";
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (c > 0) sink.text() += ',';
      append_array(sink, names[c], *column_of(trace, names[c]), kSignificant);
    }
    sink.text() += "}}";
    return;
  }
  // The bucket's minimum at its first time, its maximum at its middle time: drawn as a line,
  // the zig-zag fills the band the signal moved in.
  const auto middle_of = [&](std::size_t begin) {
    return std::min(std::min(rows, begin + bucket) - 1, begin + bucket / 2);
  };
  std::vector<double> values;
  values.reserve(2 * (rows / bucket + 1));
  for (std::size_t begin = 0; begin < rows; begin += bucket) {
    values.push_back(times[begin]);
    if (middle_of(begin) != begin) values.push_back(times[middle_of(begin)]);
  }
  append_array(sink, "time", values, kTime);
  sink.text() += ",\"columns\":{";
  for (std::size_t c = 0; c < names.size(); ++c) {
    const Column column = *column_of(trace, names[c]);
    values.clear();
    for (std::size_t begin = 0; begin < rows; begin += bucket) {
      const auto [lo, hi] = finite_range(column, begin, std::min(rows, begin + bucket));
      values.push_back(lo);
      if (middle_of(begin) != begin) values.push_back(hi);
    }
    if (c > 0) sink.text() += ',';
    append_array(sink, names[c], values, kSignificant);
  }
  sink.text() += "}}";
}

void append_entity(Sink& sink, const stl::Trace& trace, std::span<const std::size_t> rows,
                   const std::vector<std::pair<std::string, std::string>>& fields,
                   NumberQuantum q) {
  sink.text() += '{';
  bool first = true;
  for (const auto& [key, column] : fields) {
    const auto values = column_of(trace, column);
    if (!values) continue;
    if (!first) sink.text() += ',';
    first = false;
    append_rows(sink, key, *values, rows, key == "theta" || key == "heading" ? kMillimetre : q);
  }
  sink.text() += '}';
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

void append_frames(Sink& sink, const io::RunData& run, const ReportLimits& limits) {
  const stl::Trace& trace = run.trace;
  std::size_t stride = 1;
  const std::vector<std::size_t> picked = frame_rows(trace.size(), limits.max_frames, stride);
  sink.text() += "\"frames\":{\"rows\":" + std::to_string(trace.size()) +
                 ",\"stride\":" + std::to_string(stride) + ",";
  append_rows(sink, "time", trace.times(), picked, kTime);
  sink.text() += ",\"robot\":";
  append_entity(sink, trace, picked,
                {{"x", "robot.x"},
                 {"y", "robot.y"},
                 {"theta", "robot.theta"},
                 {"vx", "robot.vx"},
                 {"vy", "robot.vy"}},
                kMillimetre);
  sink.text() += ",\"user\":";
  append_entity(sink, trace, picked,
                {{"x", "user.x"},
                 {"y", "user.y"},
                 {"vx", "user.vx"},
                 {"vy", "user.vy"},
                 {"heading", "user.heading"},
                 {"detected", "user.detected"}},
                kMillimetre);
  sink.text().pop_back();  // reopen the user object to add the view flag
  sink.text() += ',';
  // The view the run recorded (trace.csv's user.in_view; read_run_data computes it for a run
  // directory older than the column).
  const auto in_view = column_of(trace, "user.in_view");
  if (!in_view) throw Error("report: the run's trace has no column 'user.in_view'");
  append_rows(sink, "in_view", *in_view, picked, kSignificant);
  sink.text() += "}}";
}

void append_crowd(Sink& sink, const io::RunData& run, const ReportLimits& limits) {
  const stl::Trace& people = run.people;
  const std::size_t count = run.scene.pedestrians.size();
  std::size_t stride = 1;
  const std::vector<std::size_t> picked = frame_rows(
      people.size(), limits.max_pedestrian_samples / std::max<std::size_t>(1, count), stride);
  sink.text() += "\"crowd\":{\"stride\":" + std::to_string(stride) + ",";
  append_rows(sink, "time", people.times(), picked, kTime);
  sink.text() += ",\"people\":[";
  bool first = true;
  for (const io::ScenePedestrian& pedestrian : run.scene.pedestrians) {
    const std::string& name = pedestrian.name;
    const Column present = *column_of(people, name + ".present");
    sink.text() += first ? "{" : ",{";
    first = false;
    // Velocities only draw arrows: 0.1 m/s is plenty and halves their size.
    const char* fields[] = {"x", "y", "vx", "vy"};
    for (std::size_t f = 0; f < 4; ++f) {
      if (f > 0) sink.text() += ',';
      // An absent pedestrian is not drawn: null.
      append_rows(sink, fields[f], *column_of(people, name + "." + fields[f]), picked,
                  f < 2 ? kCentimetre : kDecimetre, present);
    }
    sink.text() += '}';
  }
  sink.text() += "]}";
}

void write_data(Sink& sink, const io::RunData& run, const ReportLimits& limits) {
  std::string& out = sink.text();
  // The typed outputs as the files' values (keys sorted): the page reads them as it would the
  // files.
  out.append("{\"format\":\"cbfstl-report-data/1\",\"scene\":")
      .append(io::plain_json(io::scene_document(run.scene)).dump());
  out.append(",\"summary\":").append(io::plain_json(io::summary_document(run.summary)).dump());
  out.append(",\"events\":").append(io::plain_json(io::events_document(run.events)).dump());
  out.append(",");
  append_series(sink, run.trace, limits);
  sink.text() += ',';
  append_frames(sink, run, limits);
  sink.text() += ',';
  append_crowd(sink, run, limits);
  sink.text() += '}';
}

}  // namespace

std::string report_data_json(const io::RunData& run, const ReportLimits& limits) {
  Sink sink(nullptr);
  write_data(sink, run, limits);
  return sink.take();
}

void write_report_data(std::ostream& out, const io::RunData& run, const ReportLimits& limits) {
  Sink sink(&out);
  write_data(sink, run, limits);
  sink.flush();
}

}  // namespace cbfstl::report
