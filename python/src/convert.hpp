#pragma once
// Values between Python and platoon's text forms: a Python value as `--set` text, JSON and
// scenario YAML as Python objects.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace platoon::python {

// A `--set` right-hand side: bool → true/false, int and float → their shortest round-trip text
// (repr), str as is, list/tuple/dict → JSON flow text (valid YAML); a NumPy scalar or 0-d array
// as its Python value, a NumPy array as its list.
// @throws core::InputError naming `key` for other types.
std::string override_text(const std::string& key, const pybind11::handle& value);

// `text` itself, or InputError(field) when it holds a NUL: a Python str may, a file name, a key
// path or a YAML value cannot (C++ would cut it there: 'a\0b' read as 'a').
const std::string& without_nul(const std::string& text, const std::string& field);

// The largest NumPy array or list an override may be (a scenario value is a handful of
// numbers; a vehicle list a few thousand entries).
inline constexpr long kMaxOverrideElements = 100000;

// nlohmann JSON → dict/list/float/int/str/bool/None.
pybind11::object to_python(const nlohmann::json& j);

// Scenario YAML text → nested dicts: scalars become bool, int, float or str as they read.
pybind11::object yaml_to_python(const std::string& yaml_text);

}  // namespace platoon::python
