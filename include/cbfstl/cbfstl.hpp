#pragma once
/// \file
/// Umbrella header: the whole public API of cbfstl.

#include "cbfstl/cbf/barrier.hpp"
#include "cbfstl/cbf/field_of_view.hpp"
#include "cbfstl/cbf/obstacles.hpp"
#include "cbfstl/cbf/people.hpp"
#include "cbfstl/cbf/speed_cap.hpp"
#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/control/controller.hpp"
#include "cbfstl/control/settings.hpp"
#include "cbfstl/control/step_result.hpp"
#include "cbfstl/error.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/model/single_integrator.hpp"
#include "cbfstl/qp/problem.hpp"
#include "cbfstl/qp/result.hpp"
#include "cbfstl/qp/solver.hpp"
#include "cbfstl/version.hpp"
