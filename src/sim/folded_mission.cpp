#include "cbfstl/sim/folded_mission.hpp"

#include <utility>

namespace cbfstl::sim {

FoldedMission::FoldedMission(Mission* inner, cbf::StaticObstacles obstacles,
                             const cbf::FoldedSafetySettings& settings)
    : inner_(inner), barrier_(nullptr, std::move(obstacles), settings) {}

cbf::BarrierProvider* FoldedMission::barrier() {
  // Asked once per run after reset(): the wrapped mission may hand out a new provider.
  barrier_.set_tasks(inner_ != nullptr ? inner_->barrier() : nullptr);
  return &barrier_;
}

void FoldedMission::reset() {
  if (inner_ != nullptr) inner_->reset();
}

void FoldedMission::on_detection(double t) {
  if (inner_ != nullptr) inner_->on_detection(t);
}

void FoldedMission::on_step(double t, const model::State& x, const cbf::User& user,
                            TraceRecord& record) {
  if (inner_ != nullptr) inner_->on_step(t, x, user, record);
}

std::span<const std::string> FoldedMission::task_names() const {
  return inner_ != nullptr ? inner_->task_names() : std::span<const std::string>{};
}

}  // namespace cbfstl::sim
