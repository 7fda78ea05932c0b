#pragma once
/// \file
/// Reading a trace from CSV: a header row with a `time` column [s] and one column per
/// signal (`req`, `robot.x`, ...), then one row per sample. (Lives in stl until the io
/// module takes it over.)

#include <string>

#include "cbfstl/stl/trace.hpp"

namespace cbfstl::stl {

/// Throws cbfstl::Error naming `path:LINE:COLUMN` and the bad value on any malformed input:
/// missing `time` column, wrong field count, a value that is not a number (`nan` included),
/// times not strictly increasing.
[[nodiscard]] Trace read_trace_csv(const std::string& path);

/// The same from text; `name` is used in messages.
[[nodiscard]] Trace parse_trace_csv(const std::string& text, const std::string& name);

}  // namespace cbfstl::stl
