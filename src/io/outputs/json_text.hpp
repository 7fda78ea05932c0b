#pragma once
// The JSON documents of a run's files (summary.json, events.json, scene.json) as the files'
// text; their values as a reader gets them are cbfstl/io/outputs/plain_json.hpp.

#include <nlohmann/json.hpp>
#include <string>

namespace cbfstl::io::internal {

/// The file's text: two-space indented, ending with a newline; invalid UTF-8 in a string (a
/// name from a scenario file) becomes U+FFFD instead of an exception.
[[nodiscard]] std::string json_file_text(const nlohmann::ordered_json& document);

/// `text` as a reader of the file gets it back: itself when it is valid UTF-8, else with each
/// invalid sequence replaced by U+FFFD as json_file_text() writes it. The typed outputs keep
/// their strings this way, so that they equal what read_run_data() reads.
[[nodiscard]] std::string as_written(const std::string& text);

}  // namespace cbfstl::io::internal
