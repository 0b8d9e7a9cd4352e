#include "convert.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>

#include "platoon/core/error.hpp"

namespace platoon::python {

namespace py = pybind11;

const std::string& without_nul(const std::string& text, const std::string& field) {
  if (const auto at = text.find('\0'); at != std::string::npos)
    throw core::InputError(field, "contains a NUL character (at byte " + std::to_string(at) +
                                      "); names, key paths and values cannot");
  return text;
}

std::string override_text(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  // Through the exact Python type: a subclass's repr (NumPy 2's `np.float64(0.2)`) is not
  // YAML.
  if (py::isinstance<py::int_>(value))
    return py::repr(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::isinstance<py::float_>(value))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::isinstance<py::str>(value)) return without_nul(value.cast<std::string>(), key);
  const auto too_many = [&](long n) {
    if (n > kMaxOverrideElements)
      throw core::InputError(key, "a value of " + std::to_string(n) +
                                      " elements; a scenario value holds at most 10^5");
  };
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::dict>(value)) {
    too_many(static_cast<long>(py::len(value)));
    try {
      // json writes a NUL inside a string as \u0000, which YAML reads back as a NUL.
      const std::string text = py::module_::import("json").attr("dumps")(value).cast<std::string>();
      if (text.find("\\u0000") != std::string::npos)
        throw core::InputError(key,
                               "contains a NUL character; names, key paths and values "
                               "cannot");
      return text;
    } catch (const py::error_already_set& e) {  // a value json cannot write (NaN is fine)
      throw core::InputError(key, std::string("cannot write it as YAML: ") + e.what());
    }
  }
  // NumPy: a 0-d array or a scalar is its Python value (.item()), an array its nested list.
  if (py::hasattr(value, "ndim") && py::hasattr(value, "item") && py::hasattr(value, "tolist")) {
    if (py::int_(value.attr("ndim")).cast<long>() == 0)
      return override_text(key, value.attr("item")());
    too_many(py::int_(value.attr("size")).cast<long>());
    return override_text(key, value.attr("tolist")());
  }
  // Other numbers: integers through int() (an integer field must not get "3.0"), the rest
  // through float().
  if (py::hasattr(value, "__index__")) {
    if (PyObject* i = PyNumber_Index(value.ptr()))
      return py::repr(py::reinterpret_steal<py::object>(i)).cast<std::string>();
    PyErr_Clear();
  }
  if (py::hasattr(value, "__float__")) {
    if (PyObject* f = PyNumber_Float(value.ptr()))
      return py::repr(py::reinterpret_steal<py::object>(f)).cast<std::string>();
    PyErr_Clear();
  }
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
