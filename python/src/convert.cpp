#include "convert.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>

#include "platoon/core/error.hpp"

namespace platoon::python {

namespace py = pybind11;

std::string override_text(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  // Through the exact Python type: a subclass's repr (NumPy 2's `np.float64(0.2)`) is not
  // YAML.
  if (py::isinstance<py::int_>(value))
    return py::repr(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::isinstance<py::float_>(value))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::dict>(value))
    return py::module_::import("json").attr("dumps")(value).cast<std::string>();
  // NumPy scalars and other numbers: integers through int() (an integer field must not get
  // "3.0"), NumPy's bool_ as a bool, the rest through float().
  if (py::hasattr(value, "dtype") && py::str(value.attr("dtype")).cast<std::string>() == "bool")
    return value.cast<bool>() ? "true" : "false";
  if (py::hasattr(value, "__index__"))
    return py::repr(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())))
        .cast<std::string>();
  if (py::hasattr(value, "__float__"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  throw core::InputError(key, "cannot set a value of Python type '" +
                                  py::str(value.get_type().attr("__name__")).cast<std::string>() +
                                  "' (use a number, bool, str, list or dict)");
}

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    default:
      return py::none();
  }
}

namespace {

py::object scalar(const std::string& s) {
  if (s == "true") return py::bool_(true);
  if (s == "false") return py::bool_(false);
  std::int64_t i = 0;
  const char* end = s.data() + s.size();
  if (auto r = std::from_chars(s.data(), end, i); r.ec == std::errc() && r.ptr == end && !s.empty())
    return py::int_(i);
  double d = 0;
  if (auto r = std::from_chars(s.data(), end, d); r.ec == std::errc() && r.ptr == end && !s.empty())
    return py::float_(d);
  return py::str(s);
}

py::object node(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.as<std::string>())] = node(kv.second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& e : n) l.append(node(e));
    return l;
  }
  if (n.IsScalar()) return scalar(n.Scalar());
  return py::none();
}

}  // namespace

py::object yaml_to_python(const std::string& yaml_text) {
  return node(YAML::Load(yaml_text));
}

}  // namespace platoon::python
