#pragma once
// Exact text of a trace for comparing runs byte for byte.

#include <string>

#include "cbfstl/sim/trace.hpp"

namespace cbfstl::test {

/// Every field of every record, doubles in hexadecimal floating point (exact), one line per
/// record. The wall-clock step time is left out: it is the one non-deterministic field.
std::string trace_text(const sim::Trace& trace);

}  // namespace cbfstl::test
