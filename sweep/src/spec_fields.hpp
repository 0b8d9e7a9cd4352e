#pragma once
// Internal to sweep: reading a spec's fields (a sweep's, a falsification's) with errors that
// name the field, as a scenario's do.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "platoon/core/error.hpp"
#include "platoon/core/names.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::sweep::detail {

// Refuses keys of `node` that are not in `known`, with the closest one suggested.
inline void only_known(const YAML::Node& node, const std::string& where,
                       const std::vector<std::string_view>& known) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    const std::string best = core::closest_name(k, known);
    throw core::InputError(where.empty() ? k : where + "." + k,
                           "unknown field" +
                               (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                               "; known fields here: " + core::join_names(known));
  }
}

template <class T>
T scalar(const YAML::Node& n, const std::string& field, const char* what) {
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw core::InputError(field, std::string("expected ") + what);
  }
}

inline double finite(const YAML::Node& n, const std::string& field) {
  const double v = scalar<double>(n, field, "a number");
  if (!std::isfinite(v)) throw core::InputError(field, "must be a finite number");
  return v;
}

// A spec's `name`: it names files and the default output folder out/<name>, so `.` and `..`
// (the current folder or its parent) are refused.
inline std::string spec_name(const YAML::Node& n) {
  const std::string name = scalar<std::string>(n, "name", "a name");
  if (name.empty() || name.size() > 80 || name == "." || name == ".." ||
      name.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._+-") !=
          std::string::npos)
    throw core::InputError("name",
                           "must be 1 to 80 of A-Z a-z 0-9 . _ + -, not '.' or '..' (it names the "
                           "cases' files and the default output folder), got '" +
                               name + "'");
  return name;
}

// A spec file's text, refused before it is read when it is not a file or over 1 MiB (as a
// scenario file).
std::string read_spec_file(const std::string& path);

// The scenario `base` names: a built-in, or a file relative to the spec's folder.
// @throws core::InputError("base", ...).
core::Scenario load_base(const std::string& base, const std::string& folder);

}  // namespace platoon::sweep::detail
