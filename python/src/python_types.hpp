#pragma once
// Types the binding's translation units share.

#include <pybind11/pybind11.h>

#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/control/step_result.hpp"

namespace cbfstl::python {

/// Arguments taken as any Python object and checked by the binding itself, which names the
/// argument in its ValueError. The types exist for the signatures help() shows (the
/// `numpy.typing.ArrayLike` of state: ..., not pybind11's `handle`); Kind picks the name.
template <int Kind>
struct LooseArgument {
  pybind11::handle value;
  operator pybind11::handle() const { return value; }  // NOLINT: the point is to be a handle
  [[nodiscard]] bool is_none() const { return value.is_none(); }
};
/// A list, tuple or numpy array (or None where the binding allows it).
using ArrayLike = LooseArgument<0>;
/// A dict of 1-D arrays, or a pandas DataFrame.
using TraceLike = LooseArgument<1>;
/// A column name, or an array of times.
using ColumnOrArray = LooseArgument<2>;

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

namespace pybind11::detail {

// Each accepts every object: the binding checks it (see LooseArgument).
#define CBFSTL_LOOSE_ARGUMENT_CASTER(KIND, NAME)                                 \
  template <>                                                                    \
  struct type_caster<cbfstl::python::LooseArgument<KIND>> {                      \
    PYBIND11_TYPE_CASTER(cbfstl::python::LooseArgument<KIND>, const_name(NAME)); \
    bool load(handle source, bool /*convert*/) {                                 \
      value.value = source;                                                      \
      return true;                                                               \
    }                                                                            \
  };
CBFSTL_LOOSE_ARGUMENT_CASTER(0, "numpy.typing.ArrayLike")
CBFSTL_LOOSE_ARGUMENT_CASTER(1, "Mapping[str, numpy.typing.ArrayLike]")
CBFSTL_LOOSE_ARGUMENT_CASTER(2, "str | numpy.typing.ArrayLike")
#undef CBFSTL_LOOSE_ARGUMENT_CASTER

}  // namespace pybind11::detail
