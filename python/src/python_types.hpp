#pragma once
// Types the binding's translation units share.

#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/control/step_result.hpp"

namespace cbfstl::python {

/// Controller.step's answer: a copy of the C++ report, read through properties.
struct PyStepResult {
  control::StepResult result;
};

/// A Python object that can serve as the controller's STL barrier (Barrier, ReachGoal).
class BarrierProviderHandle {
 public:
  virtual ~BarrierProviderHandle() = default;
  [[nodiscard]] virtual cbf::BarrierProvider* provider() noexcept = 0;
};

}  // namespace cbfstl::python
