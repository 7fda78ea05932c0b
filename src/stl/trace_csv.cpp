#include "cbfstl/stl/trace_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "cbfstl/error.hpp"

namespace cbfstl::stl {
namespace {

struct Field {
  std::string_view text;
  std::size_t column;  // 1-based byte column of the field's first character
};

std::string_view trim(std::string_view s, std::size_t& skipped) {
  skipped = 0;
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
    ++skipped;
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t skipped = 0;
    const std::string_view text = trim(line.substr(start, end - start), skipped);
    fields.push_back({text, start + skipped + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool parse_double(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && !std::isnan(value);
}

}  // namespace

Trace parse_trace_csv(const std::string& text, const std::string& name) {
  const auto where = [&](std::size_t line, std::size_t column) {
    return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  };
  std::vector<std::string> names;
  std::vector<double> times;
  std::vector<std::vector<double>> columns;
  std::size_t time_field = 0;
  bool have_header = false;
  std::size_t header_fields = 0;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    ++line_number;
    start = end + 1;
    std::size_t skipped = 0;
    if (trim(line, skipped).empty()) continue;
    const std::vector<Field> fields = split(line);
    if (!have_header) {
      have_header = true;
      header_fields = fields.size();
      bool found_time = false;
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const std::string field(fields[f].text);
        if (field.empty()) throw Error(where(line_number, fields[f].column) + "empty column name");
        if (field == "time") {
          if (found_time)
            throw Error(where(line_number, fields[f].column) + "column 'time' repeated");
          found_time = true;
          time_field = f;
          continue;
        }
        for (const auto& existing : names) {
          if (existing == field) {
            throw Error(where(line_number, fields[f].column) + "column '" + field + "' repeated");
          }
        }
        names.push_back(field);
      }
      if (!found_time) {
        throw Error(where(line_number, 1) + "the header has no 'time' column (found '" +
                    std::string(line) + "')");
      }
      columns.resize(names.size());
      continue;
    }
    if (fields.size() != header_fields) {
      throw Error(where(line_number, 1) + "expected " + std::to_string(header_fields) +
                  " fields as in the header, found " + std::to_string(fields.size()));
    }
    std::size_t c = 0;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      double value = 0.0;
      const std::string column_name = f == time_field ? "time" : names[c];
      if (!parse_double(fields[f].text, value)) {
        throw Error(where(line_number, fields[f].column) + "value '" + std::string(fields[f].text) +
                    "' in column '" + column_name + "' is not a number");
      }
      if (f == time_field) {
        if (!std::isfinite(value)) {
          throw Error(where(line_number, fields[f].column) + "time '" +
                      std::string(fields[f].text) + "' must be finite");
        }
        if (!times.empty() && !(value > times.back())) {
          throw Error(where(line_number, fields[f].column) + "time '" +
                      std::string(fields[f].text) +
                      "' must be greater than the previous sample's time");
        }
        times.push_back(value);
      } else {
        columns[c++].push_back(value);
      }
    }
  }
  if (!have_header) throw Error(name + ": empty file: expected a header with a 'time' column");
  return Trace(std::move(names), std::move(times), std::move(columns));
}

Trace read_trace_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open trace file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_trace_csv(buffer.str(), path);
}

}  // namespace cbfstl::stl
