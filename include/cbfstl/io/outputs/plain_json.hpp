#pragma once
/// \file
/// A run file's JSON document (summary_document, events_document, scene_document) as the values
/// a reader of the file gets: for a consumer that embeds them (the report), without writing the
/// text and parsing it back.

#include <nlohmann/json.hpp>

namespace cbfstl::io {

/// The document as nlohmann::json (keys sorted), equal to what parsing the file's text gives:
/// the same values (numbers compare equal whatever their integer kind) with invalid UTF-8 in a
/// string (a name from a scenario file) replaced by U+FFFD as in the text.
[[nodiscard]] nlohmann::json plain_json(const nlohmann::ordered_json& document);

}  // namespace cbfstl::io
