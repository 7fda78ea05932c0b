// Links cbfstl::io_scenario alone and loads a scenario from text.
#include <cstdio>

#include "cbfstl/io/scenario/scenario.hpp"

int main() {
  const cbfstl::io::Scenario scenario =
      cbfstl::io::load_scenario_text("sim: {duration: 2.5}\n", "consumer.yaml");
  std::printf("scenario duration %g s\n", scenario.runner.duration);
  return scenario.runner.duration == 2.5 ? 0 : 1;
}
