#include "cbfstl/io/outputs/events_json.hpp"

#include <cmath>
#include <limits>
#include <variant>

#include "cbfstl/io/outputs/atomic_file.hpp"
#include "io/outputs/json_node.hpp"
#include "io/outputs/json_text.hpp"

namespace cbfstl::io {
namespace {

using Json = nlohmann::ordered_json;

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// A number the writer wrote with number(): null for a non-finite one, read as NaN.
double number_or_nan(const internal::JsonNode& node) {
  return node.optional_number().value_or(std::numeric_limits<double>::quiet_NaN());
}

Event read_event(const internal::JsonNode& node) {
  Event event;
  event.time = number_or_nan(node["time"]);
  event.step = static_cast<int>(node["step"].integer(0, std::numeric_limits<int>::max()));
  const internal::JsonNode kind = node["kind"];
  const std::optional<EventKind> known = event_kind_named(kind.text());
  if (!known) kind.fail(kind.value_text() + ": expected an event kind (docs/outputs.md)");
  event.kind = *known;
  for (const auto& [key, detail] : node["details"].members()) {
    if (detail.is_string()) {
      event.details.push_back({key, detail.text()});
    } else {
      event.details.push_back({key, number_or_nan(detail)});
    }
  }
  return event;
}

}  // namespace

std::string events_json(std::span<const Event> events) {
  // Replacement characters for invalid UTF-8 (a task name) rather than an exception.
  return internal::json_file_text(events_document(events));
}

nlohmann::ordered_json events_document(std::span<const Event> events) {
  Json array = Json::array();
  for (const Event& event : events) {
    Json details = Json::object();
    for (const EventDetail& detail : event.details) {
      if (const double* x = std::get_if<double>(&detail.value)) {
        details[detail.key] = number(*x);
      } else {
        details[detail.key] = std::get<std::string>(detail.value);
      }
    }
    Json object;
    object["time"] = number(event.time);
    object["step"] = event.step;
    object["kind"] = std::string(to_string(event.kind));
    object["details"] = std::move(details);
    array.push_back(std::move(object));
  }
  return array;
}

void write_events_json(const std::filesystem::path& path, std::span<const Event> events) {
  write_file_atomically(path, events_json(events));
}

std::vector<Event> events_from_json(const nlohmann::ordered_json& document,
                                    const std::string& name) {
  const internal::JsonNode root(document, name);
  std::vector<Event> events;
  for (const internal::JsonNode& node : root.items()) events.push_back(read_event(node));
  return events;
}

}  // namespace cbfstl::io
