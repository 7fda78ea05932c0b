#include "common.hpp"

#include <cstring>

namespace cbfstl::python {
namespace {

std::string type_name(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

// numpy.asarray, looked up once (leaked: it must outlive the interpreter's teardown order).
const py::object& numpy_asarray() {
  static const py::object* asarray = new py::object(py::module_::import("numpy").attr("asarray"));
  return *asarray;
}

std::string join_key(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

template <class Json>
py::object json_to_python(const Json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(json.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(json.template get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(json.template get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(json.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(json.template get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : json) list.append(json_to_python(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (auto it = json.begin(); it != json.end(); ++it) {
        dict[py::str(it.key())] = json_to_python(it.value());
      }
      return dict;
    }
    default:
      return py::none();
  }
}

}  // namespace

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) {
    text += (i == 0 ? "" : ", ") + std::to_string(array.shape(i));
  }
  return text + (array.ndim() == 1 ? ",)" : ")");
}

DoubleArray as_doubles(py::handle value, const char* name, bool finite) {
  DoubleArray result;
  if (DoubleArray::check_(value)) {
    result = py::reinterpret_borrow<DoubleArray>(value);
  } else {
    if (value.is_none()) throw py::value_error(std::string(name) + ": expected numbers, got None");
    py::array array;
    try {
      array = numpy_asarray()(value);
    } catch (py::error_already_set&) {
      throw py::value_error(std::string(name) + ": expected an array of numbers, got " +
                            type_name(value));
    }
    const char kind = array.dtype().kind();
    if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f') {
      throw py::value_error(std::string(name) + ": expected numbers, got " + type_name(value) +
                            " of dtype " + py::str(array.dtype()).cast<std::string>());
    }
    result = DoubleArray::ensure(array);
    if (!result) {
      PyErr_Clear();
      throw py::value_error(std::string(name) + ": cannot convert to float64");
    }
  }
  if (finite) {
    const double* data = result.data();
    for (py::ssize_t i = 0, n = result.size(); i < n; ++i) {
      if (!std::isfinite(data[i])) {
        throw py::value_error(std::string(name) + ": element " + std::to_string(i) + " is " +
                              (std::isnan(data[i]) ? "NaN" : "infinite") +
                              ", expected a finite number");
      }
    }
  }
  return result;
}

namespace {

/// Nesting levels of a settings value (deeper is refused: a dict holding itself would recurse
/// until the stack overflows).
constexpr int kMaxSettingsDepth = 64;

YAML::Node to_yaml_at(py::handle value, const std::string& path, int depth) {
  if (depth > kMaxSettingsDepth) {
    throw py::value_error(path + ": nested deeper than " + std::to_string(kMaxSettingsDepth) +
                          " levels");
  }
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (PyBool_Check(value.ptr())) return YAML::Node(value.ptr() == Py_True ? "true" : "false");
  if (PyLong_Check(value.ptr()) || PyFloat_Check(value.ptr())) {
    return YAML::Node(py::repr(value).cast<std::string>());
  }
  if (PyUnicode_Check(value.ptr())) {
    YAML::Node node(value.cast<std::string>());
    node.SetTag("!");  // a quoted string: never read as a number
    return node;
  }
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
      if (!PyUnicode_Check(key.ptr())) {
        throw py::value_error((path.empty() ? std::string("settings") : path) +
                              ": keys must be strings, got " + py::repr(key).cast<std::string>());
      }
      const std::string name = key.cast<std::string>();
      map[name] = to_yaml_at(item, join_key(path, name), depth + 1);
    }
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node sequence(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (const py::handle item : value) {
      sequence.push_back(to_yaml_at(item, path + "[" + std::to_string(i++) + "]", depth + 1));
    }
    return sequence;
  }
  // numpy arrays and scalars: their Python equivalents.
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) {
    return to_yaml_at(value.attr("tolist")(), path, depth + 1);
  }
  throw py::value_error(path + " = " + py::repr(value).cast<std::string>() +
                        ": expected a number, bool, string, list or dict, got " + type_name(value));
}

}  // namespace

YAML::Node to_yaml(py::handle value, const std::string& path) { return to_yaml_at(value, path, 0); }

py::object from_json(const nlohmann::json& json) { return json_to_python(json); }
py::object from_json(const nlohmann::ordered_json& json) { return json_to_python(json); }
py::object settings_dict(const nlohmann::json& json) { return json_to_python(json); }

py::array_t<double> copy_array(const double* data, std::size_t n) {
  py::array_t<double> array(static_cast<py::ssize_t>(n));
  if (n > 0) std::memcpy(array.mutable_data(), data, n * sizeof(double));
  return array;
}

}  // namespace cbfstl::python
