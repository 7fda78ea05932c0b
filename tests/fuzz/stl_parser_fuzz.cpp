// libFuzzer target over the specification parser: any input must either parse or throw
// SpecError, never crash. A parsed formula must print to text that parses back to the same
// tree, and must be evaluable on a small trace.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/parser.hpp"

namespace {

const cbfstl::stl::Vocabulary& vocabulary() {
  static const cbfstl::stl::Vocabulary v = [] {
    cbfstl::stl::Vocabulary voc;
    voc.add_place("Home", cbfstl::stl::Place{Eigen::Vector2d(1.0, 2.0), 0.5});
    voc.add_region("Corridor", cbfstl::stl::Region{{{0, 0}, {4, 0}, {4, 2}, {0, 2}}});
    return voc;
  }();
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  cbfstl::stl::Formula formula;
  try {
    formula = cbfstl::stl::parse_formula(text, vocabulary());
  } catch (const cbfstl::stl::SpecError&) {
    return 0;
  }
  const std::string printed = cbfstl::stl::to_string(formula);
  try {
    const cbfstl::stl::Formula again = cbfstl::stl::parse_formula(printed, vocabulary());
    if (!cbfstl::stl::same_structure(formula, again)) std::abort();
  } catch (const cbfstl::stl::SpecError& e) {
    // The printed form is fully parenthesised, so it may be deeper than the input (a `let`
    // expanded many times, long chains); any other error is a bug.
    const std::string_view message = e.what();
    if (message.find("nested too deeply") == std::string_view::npos) std::abort();
  }
  try {
    const cbfstl::stl::Trace trace({"x", "y", "robot.x", "robot.y"}, {0.0, 0.5, 1.5},
                                   {{1, -2, 3}, {0, 1, 0}, {0, 1, 2}, {0, 0, 1}});
    (void)cbfstl::stl::robustness_signal(formula, trace);
  } catch (const cbfstl::Error&) {
    // unknown signal names are expected
  }
  return 0;
}
