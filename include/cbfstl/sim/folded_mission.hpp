#pragma once
/// \file
/// A mission whose barrier carries the safety terms too (scenario `obstacle_mode: folded`):
/// it wraps another mission (or none) and hands the controller a cbf::FoldedSafetyBarrier
/// around that mission's barrier. Everything else (detection, task entries, names) is the
/// wrapped mission's. The controller must then leave out its separate obstacle and people
/// rows (Controller::set_separate_safety_rows(false)), or safety would be enforced twice.

#include "cbfstl/cbf/folded_safety.hpp"
#include "cbfstl/sim/mission.hpp"

namespace cbfstl::sim {

class FoldedMission final : public Mission {
 public:
  /// `inner` is not owned and may be null (no specification: the barrier is the safety
  /// terms alone). Throws cbfstl::Error for invalid obstacles or settings.
  FoldedMission(Mission* inner, cbf::StaticObstacles obstacles,
                const cbf::FoldedSafetySettings& settings);

  cbf::BarrierProvider* barrier() override;
  void reset() override;
  void on_detection(double t) override;
  void on_step(double t, const model::State& x, const cbf::User& user,
               TraceRecord& record) override;
  [[nodiscard]] std::span<const std::string> task_names() const override;

  [[nodiscard]] const cbf::FoldedSafetyBarrier& folded_barrier() const noexcept { return barrier_; }

 private:
  Mission* inner_;
  cbf::FoldedSafetyBarrier barrier_;
};

}  // namespace cbfstl::sim
