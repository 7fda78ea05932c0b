#pragma once
/// \file
/// A run's events (cbfstl/io/analysis/events.hpp) as events.json (docs/outputs.md): an array of
/// `{"time": .., "step": .., "kind": "..", "details": {..}}` in step order.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "cbfstl/io/analysis/events.hpp"

namespace cbfstl::io {

/// events.json: the array of events, two-space indented, ending with a newline.
[[nodiscard]] std::string events_json(std::span<const Event> events);
/// The same as a JSON document (events_json() is its text).
[[nodiscard]] nlohmann::ordered_json events_document(std::span<const Event> events);

/// events_json into `path`, atomically (write_file_atomically).
void write_events_json(const std::filesystem::path& path, std::span<const Event> events);

/// The events of a parsed events.json, in file order (a null number reads as NaN). Throws
/// cbfstl::Error naming the file (`name`), the field and the value, e.g.
/// `run/events.json: [3].kind = "teleported": expected an event kind (docs/outputs.md)`.
[[nodiscard]] std::vector<Event> events_from_json(const nlohmann::ordered_json& document,
                                                  const std::string& name);

}  // namespace cbfstl::io
