// Robot models and the controller (Controller.step: the safety filter).

#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cbfstl/cbf/stl_barrier.hpp"
#include "cbfstl/control/controller.hpp"
#include "cbfstl/io/scenario/settings_visitor_json.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/single_integrator.hpp"
#include "cbfstl/sim/spec_barrier.hpp"
#include "common.hpp"
#include "python_types.hpp"

namespace cbfstl::python {
namespace {

// A copy of the input vector (the model's size) as a numpy array.
py::array_t<double> input_array(const model::Input& u) {
  return copy_array(u.data(), static_cast<std::size_t>(u.size()));
}

model::Input as_input(const model::RobotModel& robot, py::handle value, const char* name) {
  const DoubleArray array = as_doubles(value, name);
  const int m = robot.num_inputs();
  if (array.ndim() != 1 || array.shape(0) != m) {
    throw py::value_error(std::string(name) + ": expected " + std::to_string(m) + " values (the " +
                          std::string(robot.name()) + " input), got shape " + shape_text(array));
  }
  return Eigen::Map<const model::Input>(array.data(), m);
}

// kwargs and an optional dict merged (kwargs win), as one dict.
py::dict merged(const py::object& settings, const py::kwargs& kwargs, const char* name) {
  py::dict all;
  if (!settings.is_none()) {
    if (!py::isinstance<py::dict>(settings)) {
      throw py::value_error(std::string(name) + ": expected a dict of settings, got " +
                            py::repr(settings).cast<std::string>());
    }
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(settings)) all[key] = value;
  }
  for (const auto& [key, value] : kwargs) all[key] = value;
  return all;
}

cbf::StaticObstacles read_obstacles(const py::object& obstacles) {
  cbf::StaticObstacles out;
  if (obstacles.is_none()) return out;
  if (!py::isinstance<py::dict>(obstacles)) {
    throw py::value_error("obstacles: expected a dict with keys discs, segments, polygons");
  }
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(obstacles)) {
    const std::string name = py::str(key).cast<std::string>();
    const std::string path = "obstacles." + name;
    if (name == "discs" || name == "segments") {
      const int width = name == "discs" ? 3 : 4;
      const DoubleArray a = as_doubles(value, path.c_str());
      if (a.size() == 0) continue;
      if (a.ndim() != 2 || a.shape(1) != width) {
        throw py::value_error(path + ": expected an (N, " + std::to_string(width) + ") array " +
                              (width == 3 ? "[x, y, radius]" : "[ax, ay, bx, by]") +
                              ", got shape " + shape_text(a));
      }
      const auto r = a.unchecked<2>();
      for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        if (width == 3) {
          out.discs.push_back({Eigen::Vector2d(r(i, 0), r(i, 1)), r(i, 2)});
        } else {
          out.segments.push_back(
              {Eigen::Vector2d(r(i, 0), r(i, 1)), Eigen::Vector2d(r(i, 2), r(i, 3))});
        }
      }
    } else if (name == "polygons") {
      std::size_t k = 0;
      for (const py::handle polygon : value) {
        const std::string item = path + "[" + std::to_string(k++) + "]";
        const DoubleArray a = as_doubles(polygon, item.c_str());
        if (a.ndim() != 2 || a.shape(1) != 2) {
          throw py::value_error(item + ": expected an (N, 2) array of vertices, got shape " +
                                shape_text(a));
        }
        cbf::ConvexPolygon p;
        const auto r = a.unchecked<2>();
        for (py::ssize_t i = 0; i < a.shape(0); ++i) p.vertices.emplace_back(r(i, 0), r(i, 1));
        out.polygons.push_back(std::move(p));
      }
    } else {
      throw py::value_error(path + ": unknown key (known keys: discs segments polygons)");
    }
  }
  return out;
}

// The Python Controller: the C++ controller, the model it refers to (kept alive), the barrier
// it enforces (kept alive by pybind11's keep_alive) and the people buffer the observation's
// span points into (reused from step to step).
class PyController {
 public:
  PyController(std::shared_ptr<model::RobotModel> robot, const cbf::StaticObstacles& obstacles,
               const control::ControllerSettings& settings)
      : model_(std::move(robot)), controller_(*model_, obstacles, settings) {
    people_.reserve(static_cast<std::size_t>(settings.people.max_people) + 1);
  }

  PyStepResult step(double time, ArrayLike state, ArrayLike user, ArrayLike people,
                    ArrayLike nominal) {
    if (!std::isfinite(time)) throw py::value_error("time: expected a finite number");
    control::Observation obs;
    obs.time = time;
    obs.state = as_vector<3>(state, "state", "[x, y, theta]");
    if (!user.is_none()) {
      const DoubleArray u = as_doubles(user, "user");
      if (u.ndim() != 1 || (u.shape(0) != 2 && u.shape(0) != 4 && u.shape(0) != 5)) {
        throw py::value_error(
            "user: expected [x, y], [x, y, vx, vy] or [x, y, vx, vy, radius], got shape " +
            shape_text(u));
      }
      cbf::User perceived;
      perceived.position = Eigen::Vector2d(u.data()[0], u.data()[1]);
      if (u.shape(0) >= 4) perceived.velocity = Eigen::Vector2d(u.data()[2], u.data()[3]);
      if (u.shape(0) == 5) perceived.radius = u.data()[4];
      obs.user = perceived;
    }
    people_.clear();
    if (!people.is_none()) {
      const DoubleArray p = as_doubles(people, "people");
      if (p.size() > 0) {
        if (p.ndim() != 2 || p.shape(1) != 5) {
          throw py::value_error(
              "people: expected an (N, 5) array [x, y, vx, vy, radius], got shape " +
              shape_text(p));
        }
        const auto r = p.unchecked<2>();
        for (py::ssize_t i = 0; i < p.shape(0); ++i) {
          if (!(r(i, 4) > 0.0)) {
            throw py::value_error("people: row " + std::to_string(i) + " has radius " +
                                  py::repr(py::float_(r(i, 4))).cast<std::string>() +
                                  ", expected > 0");
          }
          people_.push_back(cbf::Person{Eigen::Vector2d(r(i, 0), r(i, 1)),
                                        Eigen::Vector2d(r(i, 2), r(i, 3)), r(i, 4)});
        }
      }
    }
    obs.people = people_;
    if (!nominal.is_none()) obs.nominal = as_input(*model_, nominal, "nominal");
    PyStepResult out;
    controller_.step(obs, out.result);
    return out;
  }

  void set_barrier(const py::object& barrier) {
    if (barrier.is_none()) {
      controller_.set_stl_barrier(nullptr);
    } else {
      controller_.set_stl_barrier(barrier.cast<BarrierProviderHandle&>().provider());
    }
    barrier_ = barrier;
  }

  const control::Controller& controller() const { return controller_; }
  control::Controller& controller() { return controller_; }
  const std::shared_ptr<model::RobotModel>& robot() const { return model_; }
  const py::object& barrier() const { return barrier_; }

 private:
  std::shared_ptr<model::RobotModel> model_;
  control::Controller controller_;
  std::vector<cbf::Person> people_;
  py::object barrier_ = py::none();
};

py::dict term_dict(const control::StepResult& r, bool rows) {
  py::dict d;
  for (int k = 0; k < control::kNumTermKinds; ++k) {
    const auto kind = static_cast<control::TermKind>(k);
    const std::string name(control::to_string(kind));
    if (rows) {
      d[py::str(name)] = r.term(kind).rows;
    } else {
      d[py::str(name)] = r.term(kind).min_barrier;
    }
  }
  return d;
}

py::list active_list(const control::StepResult& r) {
  py::list list;
  for (int i = 0; i < r.num_active; ++i) {
    const control::ActiveRow& a = r.active[static_cast<std::size_t>(i)];
    switch (a.kind) {
      case control::ActiveRow::Kind::kTermRow:
        list.append(py::make_tuple(std::string(control::to_string(a.term)), a.index));
        break;
      case control::ActiveRow::Kind::kInputBound:
        list.append(py::make_tuple("input_bound", a.index));
        break;
      case control::ActiveRow::Kind::kSpeedCap:
        list.append(py::make_tuple("speed_cap", a.index));
        break;
      case control::ActiveRow::Kind::kSlackBound:
        list.append(py::make_tuple("slack_bound", a.index));
        break;
    }
  }
  return list;
}

py::array_t<double> matrix_array(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  py::array_t<double> array(
      {static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto out = array.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j);
  }
  return array;
}

// The last step's QP (min 1/2 u'Hu + f'u s.t. A u >= b, lower <= u <= upper,
// ||C_k u + c_k|| <= d_k) and the controller's answer, as numpy arrays.
py::dict last_qp(const control::Controller& c) {
  const qp::Problem& p = c.last_problem();
  const int n = p.num_variables();
  const int rows = p.num_rows();
  py::dict d;
  d["H"] = matrix_array(p.H);
  d["f"] = copy_array(p.f.data(), static_cast<std::size_t>(n));
  d["A"] = matrix_array(p.A.topRows(rows));
  d["b"] = copy_array(p.b.data(), static_cast<std::size_t>(rows));
  d["lower"] = copy_array(p.lower.data(), static_cast<std::size_t>(n));
  d["upper"] = copy_array(p.upper.data(), static_cast<std::size_t>(n));
  py::list cones;
  for (int k = 0; k < p.num_cones(); ++k) {
    const qp::Cone& cone = p.cones[static_cast<std::size_t>(k)];
    cones.append(py::make_tuple(matrix_array(cone.C),
                                copy_array(cone.c.data(), static_cast<std::size_t>(cone.c.size())),
                                cone.d));
  }
  d["cones"] = cones;
  const qp::Result& r = c.last_qp_result();
  d["u"] = copy_array(r.u.data(), static_cast<std::size_t>(r.u.size()));
  d["status"] = std::string(qp::to_string(r.status));
  d["objective"] = r.objective;
  return d;
}

template <class Model, class Settings>
py::class_<Model, model::RobotModel, std::shared_ptr<Model>> bind_model(py::module_& m,
                                                                        const char* name,
                                                                        const char* section,
                                                                        const char* doc) {
  py::class_<Model, model::RobotModel, std::shared_ptr<Model>> cls(m, name, doc);
  cls.def(py::init([section](const py::object& settings, const py::kwargs& kwargs) {
            return std::make_shared<Model>(
                read_settings<Settings>(merged(settings, kwargs, "settings"), section));
          }),
          py::arg("settings") = py::none(),
          "Builds the model from keyword arguments or a dict under the scenario's key names "
          "(docs/scenario.md, robot.<model>); unknown keys and invalid values raise "
          "cbfstl.Error with the scenario reader's message.")
      .def_property_readonly(
          "settings",
          [](const Model& model) { return settings_dict(io::settings_to_json(model.settings())); },
          "The effective settings as a dict (scenario key names, angles in radians).");
  return cls;
}

}  // namespace

void bind_models(py::module_& m) {
  py::class_<model::RobotModel, std::shared_ptr<model::RobotModel>> base(
      m, "RobotModel",
      "An input-affine planar robot xdot = f(x) + g(x) u with state [x, y, theta] [m, m, rad] "
      "and an input box.");
  base.def_property_readonly("num_inputs", &model::RobotModel::num_inputs, "Input size m.")
      .def_property_readonly(
          "name", [](const model::RobotModel& r) { return std::string(r.name()); },
          "'omni3' or 'single_integrator'.")
      .def_property_readonly(
          "input_lower", [](const model::RobotModel& r) { return input_array(r.input_lower()); },
          "Lower corner of the input box.")
      .def_property_readonly(
          "input_upper", [](const model::RobotModel& r) { return input_array(r.input_upper()); },
          "Upper corner of the input box.")
      .def_property_readonly(
          "max_planar_speed", [](const model::RobotModel& r) { return model::max_planar_speed(r); },
          "The largest planar speed the input box allows [m/s].")
      .def(
          "state_derivative",
          [](const model::RobotModel& r, ArrayLike state, ArrayLike u) {
            const model::State x = as_vector<3>(state, "state", "[x, y, theta]");
            const model::State d = r.state_derivative(x, as_input(r, u, "u"));
            return copy_array(d.data(), 3);
          },
          py::arg("state"), py::arg("u"), "f(x) + g(x) u [m/s, m/s, rad/s].")
      .def(
          "integrate",
          [](const model::RobotModel& r, ArrayLike state, ArrayLike u, double dt) {
            if (!std::isfinite(dt)) throw py::value_error("dt: expected a finite number");
            const model::State x = as_vector<3>(state, "state", "[x, y, theta]");
            const model::State next = r.integrate(x, as_input(r, u, "u"), dt);
            return copy_array(next.data(), 3);
          },
          py::arg("state"), py::arg("u"), py::arg("dt"),
          "The state after holding u for dt [s] (the model's exact zero-order-hold flow).")
      .def(
          "body_twist",
          [](const model::RobotModel& r, ArrayLike state, ArrayLike u) {
            const model::State x = as_vector<3>(state, "state", "[x, y, theta]");
            const model::Twist t = r.body_twist(x, as_input(r, u, "u"));
            return copy_array(t.data(), 3);
          },
          py::arg("state"), py::arg("u"), "Body twist [v_bx, v_by, omega] produced by u.");

  bind_model<model::Omni3, model::Omni3Settings>(
      m, "Omni3", "omni3",
      "Three-wheeled omnidirectional base; the input is the three wheel speeds [rad/s]. "
      "Settings: wheel_radius [m], wheel_distance [m], mount_angles [rad or '30 deg'], "
      "max_wheel_speed [rad/s].")
      .def(
          "inverse",
          [](const model::Omni3& r, ArrayLike twist) {
            const Eigen::Vector3d w =
                r.inverse(as_vector<3>(twist, "twist", "[v_bx, v_by, omega]"));
            return copy_array(w.data(), 3);
          },
          py::arg("twist"), "Wheel speeds [rad/s] for a body twist [m/s, m/s, rad/s].")
      .def(
          "forward",
          [](const model::Omni3& r, ArrayLike wheels) {
            const model::Twist t = r.forward(as_vector<3>(wheels, "wheel_speeds", "[rad/s]"));
            return copy_array(t.data(), 3);
          },
          py::arg("wheel_speeds"), "Body twist for wheel speeds (forward kinematics).");
  bind_model<model::SingleIntegrator, model::SingleIntegratorSettings>(
      m, "SingleIntegrator", "single_integrator",
      "Planar single integrator with yaw rate; the input is [vx, vy, omega] in the world frame. "
      "Settings: max_axis_speed [m/s], max_yaw_rate [rad/s].");
}

void bind_controller(py::module_& m) {
  py::class_<PyStepResult>(m, "StepResult",
                           "The report of one Controller.step: the command and how it was "
                           "obtained. Every status carries a finite command.")
      .def_property_readonly(
          "command", [](const PyStepResult& r) { return input_array(r.result.input); },
          "The command u (wheel speeds [rad/s] for Omni3, [vx, vy, omega] for "
          "SingleIntegrator).")
      .def_property_readonly(
          "status",
          [](const PyStepResult& r) { return std::string(control::to_string(r.result.status)); },
          "'solved', 'relaxed' (soft rows used slack), 'infeasible' (hard rows conflict: the "
          "fallback command), 'solver_failure' or 'invalid_input' (zero command).")
      .def_property_readonly(
          "twist", [](const PyStepResult& r) { return copy_array(r.result.twist.data(), 3); },
          "Body twist [v_bx, v_by, omega] of the command.")
      .def_property_readonly(
          "planar_speed", [](const PyStepResult& r) { return r.result.planar_speed; },
          "||v|| [m/s].")
      .def_property_readonly(
          "stl_slack", [](const PyStepResult& r) { return r.result.stl_slack; },
          "Slack of the STL row (0 = met).")
      .def_property_readonly(
          "fov_slack", [](const PyStepResult& r) { return r.result.fov_slack; },
          "Slack shared by the field-of-view rows (0 = met).")
      .def_property_readonly(
          "anticipation_slack", [](const PyStepResult& r) { return r.result.anticipation_slack; },
          "Slack shared by the anticipating people rows (0 = met; advice, not a requirement).")
      .def_property_readonly(
          "fallback",
          [](const PyStepResult& r) { return std::string(control::to_string(r.result.fallback)); },
          "What the fallback gave up when the hard rows conflicted: 'none', 'people_relaxed' "
          "(the people rows, by people_slack), 'stepped_aside' (as 'people_relaxed', then the "
          "command replaced by a step aside walked into later or not at all) or "
          "'least_violation'.")
      .def_property_readonly(
          "people_slack", [](const PyStepResult& r) { return r.result.people_slack; },
          "How far the fallback relaxed the people rows [m^2 of barrier]; 0 otherwise.")
      .def_property_readonly(
          "relaxed_safety_task", [](const PyStepResult& r) { return r.result.relaxed_safety_task; },
          "The hard safety task the least-violation command gave up (the barrier's task index, "
          "the most violated), -1 when every safety-task row held.")
      .def_property_readonly(
          "safety_task_violation",
          [](const PyStepResult& r) { return r.result.safety_task_violation; },
          "How far that task's row was missed [barrier unit/s]; 0 when none was.")
      .def_property_readonly(
          "escaping", [](const PyStepResult& r) { return r.result.escaping; },
          "The step followed a standstill escape (controller.liveness) instead of the nominal.")
      .def_property_readonly(
          "barriers", [](const PyStepResult& r) { return term_dict(r.result, false); },
          "Smallest barrier value per constraint term (+inf where it wrote no row), e.g. "
          "{'obstacles': 0.8, 'people': inf, 'fov': 0.2, 'stl': 1.5}.")
      .def_property_readonly(
          "rows", [](const PyStepResult& r) { return term_dict(r.result, true); },
          "Rows written per constraint term.")
      .def_property_readonly(
          "active", [](const PyStepResult& r) { return active_list(r.result); },
          "Active constraints of the solved QP as (what, index) tuples: (term name, row), "
          "('input_bound', input), ('speed_cap', 0), ('slack_bound', k).")
      .def_property_readonly(
          "iterations", [](const PyStepResult& r) { return r.result.iterations; }, "QP iterations.")
      .def_property_readonly(
          "people_dropped", [](const PyStepResult& r) { return r.result.people_dropped; },
          "People beyond the controller's capacity (the farthest are dropped).")
      .def_property_readonly(
          "qp_status",
          [](const PyStepResult& r) { return std::string(qp::to_string(r.result.qp_status)); },
          "The QP solver's status.")
      .def("__repr__", [](const PyStepResult& r) {
        std::string text = "StepResult(status='";
        text += control::to_string(r.result.status);
        text += "', command=" + py::repr(input_array(r.result.input)).cast<std::string>() + ")";
        return text;
      });

  py::class_<PyController>(
      m, "Controller",
      "The CBF-QP controller (safety filter). Each step solves one QP: the closest command to "
      "the nominal one (or the smallest) that keeps every hard barrier (obstacles, people, "
      "wheel box, speed cap) and, with slack, the STL and field-of-view rows.\n\n"
      "Controller(model, obstacles=None, settings=None, barrier=None, **kwargs): settings as "
      "a dict and/or keyword arguments under the scenario's controller keys "
      "(docs/scenario.md), e.g. Controller(Omni3(), max_speed=0.8, people={'max_people': 20}). "
      "obstacles: {'discs': (N, 3) [x, y, r], 'segments': (N, 4) [ax, ay, bx, by], "
      "'polygons': [(K, 2) vertices, ...]}.")
      .def(py::init([](std::shared_ptr<model::RobotModel> robot, const py::object& obstacles,
                       const py::object& settings, const py::object& barrier,
                       const py::kwargs& kwargs) {
             if (!robot) throw py::value_error("model: expected Omni3 or SingleIntegrator");
             auto c = std::make_unique<PyController>(
                 robot, read_obstacles(obstacles),
                 read_settings<control::ControllerSettings>(merged(settings, kwargs, "settings"),
                                                            "controller"));
             c->set_barrier(barrier);
             return c;
           }),
           py::arg("model"), py::arg("obstacles") = py::none(), py::arg("settings") = py::none(),
           py::arg("barrier") = py::none())
      .def("step", &PyController::step, py::arg("time"), py::arg("state"),
           py::arg("user") = py::none(), py::arg("people") = py::none(),
           py::arg("nominal") = py::none(),
           "One control step at time [s] from state [x, y, theta]. user: [x, y], "
           "[x, y, vx, vy] or [x, y, vx, vy, radius] of the guided person (radius default "
           "0.25 m; None: not perceived); people: (N, 5) array "
           "[x, y, vx, vy, radius]; nominal: the command to stay closest to (a planner's or a "
           "policy's). Returns a StepResult. Never raises for an infeasible problem (see "
           "StepResult.status); raises ValueError naming the argument for a bad shape, dtype, "
           "NaN or infinity.")
      .def(
          "reset", [](PyController& c) { c.controller().reset(); },
          "Makes the next solve start cold and forgets the previous command.")
      .def_property("barrier", &PyController::barrier, &PyController::set_barrier,
                    "The STL barrier enforced (a Barrier or ReachGoal), or None.")
      .def_property_readonly("model", &PyController::robot, "The robot model.")
      .def_property_readonly(
          "settings",
          [](const PyController& c) {
            return settings_dict(io::settings_to_json(c.controller().settings()));
          },
          "The effective controller settings as a dict (scenario key names).")
      .def_property_readonly(
          "reachable_speed", [](const PyController& c) { return c.controller().reachable_speed(); },
          "The planar speed the robot can reach: min(max_speed, what the wheels allow) [m/s].")
      .def(
          "last_qp", [](const PyController& c) { return last_qp(c.controller()); },
          "The last step's QP, min 1/2 u'Hu + f'u s.t. A u >= b, lower <= u <= upper, "
          "||C_k u + c_k|| <= d_k over u = [command, slacks], as a dict of numpy arrays (H, f, "
          "A, b, lower, upper, cones: [(C, c, d)]) with the solver's answer u, status and "
          "objective: to check it or solve it with another solver.")
      .def_property_readonly(
          "max_rows", [](const PyController& c) { return c.controller().max_rows(); },
          "Rows the QP may hold.");
}

}  // namespace cbfstl::python
