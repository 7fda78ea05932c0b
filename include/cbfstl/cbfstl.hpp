#pragma once
/// \file
/// Umbrella header of cbfstl::cbfstl: the control core (model, qp, cbf, control), the
/// specification language (stl: parser, monitors, the barrier compiler) and the adapter that
/// puts a compiled specification into the controller (sim::SpecBarrier). All of it needs
/// Eigen only. The simulator (cbfstl/sim/), scenario files and run outputs (cbfstl/io/), the
/// report and the video have their own headers and link targets (cbfstl::sim, cbfstl::io,
/// cbfstl::report, cbfstl::video).

#include "cbfstl/cbf/barrier.hpp"
#include "cbfstl/cbf/field_of_view.hpp"
#include "cbfstl/cbf/folded_safety.hpp"
#include "cbfstl/cbf/obstacles.hpp"
#include "cbfstl/cbf/people.hpp"
#include "cbfstl/cbf/people_predictor.hpp"
#include "cbfstl/cbf/predicted_people.hpp"
#include "cbfstl/cbf/safety_tasks.hpp"
#include "cbfstl/cbf/speed_cap.hpp"
#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/cbf/walking_groups.hpp"
#include "cbfstl/control/controller.hpp"
#include "cbfstl/control/liveness.hpp"
#include "cbfstl/control/setting_warnings.hpp"
#include "cbfstl/control/settings.hpp"
#include "cbfstl/control/step_aside.hpp"
#include "cbfstl/control/step_result.hpp"
#include "cbfstl/error.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/model/single_integrator.hpp"
#include "cbfstl/qp/problem.hpp"
#include "cbfstl/qp/result.hpp"
#include "cbfstl/qp/solver.hpp"
#include "cbfstl/sim/spec_barrier.hpp"
#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/barrier_settings.hpp"
#include "cbfstl/stl/expression.hpp"
#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/monitor.hpp"
#include "cbfstl/stl/online_monitor.hpp"
#include "cbfstl/stl/parser.hpp"
#include "cbfstl/stl/preflight.hpp"
#include "cbfstl/stl/source_range.hpp"
#include "cbfstl/stl/trace.hpp"
#include "cbfstl/stl/vocabulary.hpp"
#include "cbfstl/version.hpp"
