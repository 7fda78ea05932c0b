#include "cbfstl/cbf/spec_barrier.hpp"

#include <cmath>

namespace cbfstl::cbf {

void SpecBarrier::start(double t0) noexcept {
  barrier_->reset();
  started_ = true;
  t0_ = t0;
  last_update_ = kNaN;
}

void SpecBarrier::stop() noexcept {
  barrier_->reset();
  started_ = false;
  last_update_ = kNaN;
}

stl::BarrierInput SpecBarrier::to_input(double t, const model::State& x,
                                        const User* user) const noexcept {
  stl::BarrierInput in;
  in.t = t - t0_;
  in.robot = x;
  if (user != nullptr) {
    in.user_position = user->position;
    in.user_velocity = user->velocity;
  }
  return in;
}

bool SpecBarrier::evaluate(const TermInput& input, BarrierSample& out) noexcept {
  if (!started_ || input.t < t0_) return false;
  if (input.user == nullptr && barrier_->uses_user()) return false;
  const stl::BarrierInput in = to_input(input.t, input.x, input.user);
  // One task update per control step: the controller may evaluate the row more than once.
  if (!(input.t == last_update_)) {
    barrier_->update(in);
    last_update_ = input.t;
  }
  stl::BarrierValue value;
  if (!barrier_->evaluate(in, value)) return false;
  out.h = value.value;
  out.dh_dx = value.d_dx;
  out.dh_dt = value.d_dt;
  return true;
}

}  // namespace cbfstl::cbf
