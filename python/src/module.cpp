// cbfstl._core: the Python binding of cbfstl (docs/python.md). The package cbfstl
// (python/cbfstl/__init__.py) re-exports it with the pandas helpers.

#include <string>

#include "cbfstl/error.hpp"
#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/parser.hpp"
#include "cbfstl/version.hpp"
#include "common.hpp"

namespace cbfstl::python {
namespace {

// The exception classes, created once and owned by the module (leaked on purpose: a
// translator may run during interpreter teardown).
PyObject* g_error = nullptr;
PyObject* g_spec_error = nullptr;
PyObject* g_compile_error = nullptr;

PyObject* new_exception(py::module_& m, const char* name, const char* doc, PyObject* base) {
  const std::string qualified = std::string("cbfstl.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  Py_INCREF(type);
  m.add_object(name, py::handle(type));
  return type;
}

// Raises `type` with the message unchanged and, for a SpecError, the position and the
// excerpt (the lines after the first: the source line and the caret underline).
void raise_spec_error(PyObject* type, const stl::SpecError& e) {
  const std::string message = e.what();
  const std::size_t newline = message.find('\n');
  py::object instance = py::reinterpret_borrow<py::object>(type)(message);
  instance.attr("line") = e.line();
  instance.attr("column") = e.column();
  instance.attr("excerpt") = newline == std::string::npos ? "" : message.substr(newline + 1);
  PyErr_SetObject(type, instance.ptr());
}

}  // namespace
}  // namespace cbfstl::python

PYBIND11_MODULE(_core, m) {
  using namespace cbfstl;
  using namespace cbfstl::python;
  m.doc() = "cbfstl's C++ core: controller, STL tools, scenarios and suites (docs/python.md).";
  m.attr("__version__") = std::string(kVersion);

  g_error = new_exception(
      m, "Error",
      "A setup error of cbfstl (settings, scenario, specification, trace): the message names "
      "the field or source position and the bad value, unchanged from the C++ library, e.g. "
      "'controller.max_speed = -1: must be > 0'. A subclass of ValueError.",
      PyExc_ValueError);
  g_spec_error = new_exception(
      m, "SpecError",
      "A specification parse error: str(e) is 'NAME:LINE:COL: message' followed by the source "
      "line and a caret underline. Attributes: line, column (1-based), excerpt (the source line "
      "and the underline).",
      g_error);
  g_compile_error = new_exception(
      m, "BarrierCompileError",
      "A specification that parses but cannot be compiled into a barrier (a SpecError).",
      g_spec_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const stl::BarrierCompileError& e) {
      raise_spec_error(g_compile_error, e);
    } catch (const stl::SpecError& e) {
      raise_spec_error(g_spec_error, e);
    } catch (const Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });

  bind_models(m);
  bind_controller(m);
  bind_stl(m);
  bind_scenarios(m);
}
