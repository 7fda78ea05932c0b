#include "cbfstl/sim/spec_barrier.hpp"

#include <algorithm>
#include <cmath>

namespace cbfstl::sim {

void SpecBarrier::start(double t0) noexcept {
  barrier_->reset();
  started_ = true;
  t0_ = t0;
  last_update_ = kNaN;
  hard_time_ = kNaN;
}

void SpecBarrier::stop() noexcept {
  barrier_->reset();
  started_ = false;
  last_update_ = kNaN;
  hard_time_ = kNaN;
}

stl::BarrierInput SpecBarrier::to_input(double t, const model::State& x,
                                        const cbf::User* user) const noexcept {
  stl::BarrierInput in;
  in.t = t - t0_;
  in.robot = x;
  if (user != nullptr) {
    in.user_position = user->position;
    in.user_velocity = user->velocity;
  }
  return in;
}

void SpecBarrier::update_once(const stl::BarrierInput& in, double t) noexcept {
  // One task update per control step: the controller may evaluate the rows more than once.
  if (!(t == last_update_)) {
    barrier_->update(in);
    last_update_ = t;
  }
}

bool SpecBarrier::evaluate(const cbf::TermInput& input, cbf::BarrierSample& out) noexcept {
  if (!started_ || input.t < t0_) return false;
  if (input.user == nullptr && barrier_->uses_user()) return false;
  const stl::BarrierInput in = to_input(input.t, input.x, input.user);
  update_once(in, input.t);
  const int left_out = input.t == hard_time_ ? hard_taken_ : 0;
  stl::BarrierValue value;
  if (!barrier_->evaluate(in, value, left_out)) return false;
  out.h = value.value;
  out.dh_dx = value.d_dx;
  out.dh_dt = value.d_dt;
  return true;
}

int SpecBarrier::hard_rows(const cbf::TermInput& input, std::span<cbf::BarrierSample> out,
                           std::span<int> tasks) noexcept {
  if (!started_ || input.t < t0_) return 0;
  // Hard tasks read the robot's position only, so their rows are written without the user
  // too; but the task switches read every task, so they wait for the user as evaluate() does.
  const stl::BarrierInput in = to_input(input.t, input.x, input.user);
  if (input.user != nullptr || !barrier_->uses_user()) update_once(in, input.t);
  const std::span<const int> hard = barrier_->hard_tasks();
  hard_time_ = input.t;
  hard_taken_ = static_cast<int>(std::min({hard.size(), out.size(), tasks.size()}));
  int written = 0;
  for (int k = 0; k < hard_taken_; ++k) {
    stl::BarrierValue value;
    const int task = hard[static_cast<std::size_t>(k)];
    if (!barrier_->evaluate_task(task, in, value)) continue;
    cbf::BarrierSample& sample = out[static_cast<std::size_t>(written)];
    sample.h = value.value;
    sample.dh_dx = value.d_dx;
    sample.dh_dt = value.d_dt;
    tasks[static_cast<std::size_t>(written++)] = task;
  }
  return written;
}

}  // namespace cbfstl::sim
