#include "cbfstl/sim/spec_mission.hpp"

#include <algorithm>
#include <string>

namespace cbfstl::sim {

SpecMission::SpecMission(const stl::Specification& spec, const stl::BarrierSettings& settings)
    : barrier_(spec, settings), provider_(barrier_) {
  provider_.stop();
  // Short names (task1, task2, ...) so they can head trace columns (task.task1.gamma); the
  // source text of each task stays available as barrier().task(i).text.
  for (int i = 0; i < barrier_.num_tasks(); ++i) names_.push_back("task" + std::to_string(i + 1));
}

void SpecMission::reset() { provider_.stop(); }

void SpecMission::on_detection(double t) { provider_.start(t); }

void SpecMission::on_step(double t, const model::State& x, const cbf::User& user,
                          TraceRecord& record) {
  const int n = std::min(barrier_.num_tasks(), kMaxTraceTasks);
  const bool started = provider_.started();
  const stl::BarrierInput in = provider_.to_input(t, x, &user);
  for (int i = 0; i < n; ++i) {
    TaskEntry& entry = record.tasks[i];
    const stl::TaskPhase phase = barrier_.status(i).phase;
    entry.name_index = i;
    entry.active = started && phase == stl::TaskPhase::kActive;
    entry.gamma = started ? barrier_.gamma(i, in.t) : kNaN;
    entry.robustness = barrier_.robustness(i, in);
    entry.done = phase == stl::TaskPhase::kSatisfied || phase == stl::TaskPhase::kFailed;
  }
  record.num_tasks = n;
}

}  // namespace cbfstl::sim
