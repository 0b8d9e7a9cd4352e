#pragma once
// Internal to io: a YAML tree into a Scenario, driven by the schema (yaml_schema.hpp):
// strict (every unknown key is an error with a did-you-mean hint), and every message names the
// field's path.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "platoon/core/error.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::io {

using core::InputError;

struct Reader {
  static constexpr bool writing = false;
  struct Frame {
    YAML::Node node;
    std::string path;
    std::vector<std::string> known;
  };
  std::vector<Frame> stack;

  explicit Reader(const YAML::Node& root) { stack.push_back({root, "", {}}); }
  Frame& top() { return stack.back(); }
  std::string path_of(const std::string& key) const {
    return stack.back().path.empty() ? key : stack.back().path + "." + key;
  }

  static std::string shown(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a mapping";
    return "nothing";
  }

  template <class T>
  static void convert(const YAML::Node& n, const std::string& path, T& out) {
    if constexpr (core::NamedEnum<T>) {
      if (n.IsScalar())
        if (const auto e = core::from_string<T>(n.Scalar())) {
          out = *e;
          return;
        }
      if (n.IsScalar())
        throw InputError(path, core::one_of_message(n.Scalar(), core::names_of<T>()));
      throw InputError(
          path, "must be one of " + core::join_names(core::names_of<T>()) + ", got " + shown(n));
    } else if constexpr (std::is_same_v<T, core::Vec2>) {
      if (!n.IsSequence() || n.size() != 2)
        throw InputError(path, "expected a list of 2 numbers [x, y], got " + shown(n));
      convert(n[0], path + "[0]", out[0]);
      convert(n[1], path + "[1]", out[1]);
    } else if constexpr (std::is_same_v<T, core::Matrix>) {
      convert_matrix(n, path, out);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!n.IsScalar()) throw InputError(path, "expected a string, got " + shown(n));
      out = n.Scalar();
    } else if constexpr (std::is_same_v<T, bool>) {
      bool b;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
        throw InputError(path, "expected true or false, got " + shown(n));
      out = b;
    } else if constexpr (std::is_integral_v<T>) {
      T v{};
      if (!n.IsScalar() || !YAML::convert<T>::decode(n, v))
        throw InputError(path, std::string("expected ") +
                                   (std::is_signed_v<T> ? "an integer" : "a non-negative integer") +
                                   ", got " + shown(n));
      out = v;
    } else {
      double v;
      if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
        throw InputError(path, "expected a number, got " + shown(n));
      out = v;
    }
  }

  // A list of rows, each a list of numbers of one length: [[0, 1], [-2, 3]]; a single row may
  // be written [[1, -4]]. An empty list is the empty matrix (not given).
  static void convert_matrix(const YAML::Node& n, const std::string& path, core::Matrix& out) {
    const std::string form =
        "expected a matrix: a list of rows, each a list of numbers, such "
        "as [[0, 1], [-2, 3]], got ";
    if (!n.IsSequence()) throw InputError(path, form + shown(n));
    core::Matrix m;
    m.rows = static_cast<int>(std::min<std::size_t>(n.size(), core::Matrix::kMaxRows + 1));
    if (m.rows > core::Matrix::kMaxRows)
      throw InputError(path, "has more than " + std::to_string(core::Matrix::kMaxRows) + " rows");
    for (int r = 0; r < m.rows; ++r) {
      const YAML::Node row = n[static_cast<std::size_t>(r)];
      const std::string at = path + "[" + std::to_string(r) + "]";
      if (!row.IsSequence())
        throw InputError(at, "expected a row: a list of numbers, got " + shown(row));
      if (row.size() > core::Matrix::kMaxCols)
        throw InputError(at,
                         "has more than " + std::to_string(core::Matrix::kMaxCols) + " entries");
      if (r == 0) {
        if (row.size() == 0) throw InputError(at, "expected a row of at least one number, got []");
        m.cols = static_cast<int>(row.size());
      } else if (static_cast<int>(row.size()) != m.cols) {
        throw InputError(at, "has " + std::to_string(row.size()) + " entries, row 0 has " +
                                 std::to_string(m.cols) + " (every row of a matrix has as many)");
      }
      for (int c = 0; c < m.cols; ++c) {
        double v = 0;
        convert(row[static_cast<std::size_t>(c)], at + "[" + std::to_string(c) + "]", v);
        m.entries.push_back(v);
      }
    }
    out = std::move(m);
  }

  YAML::Node lookup(const char* key, bool required) {
    top().known.emplace_back(key);
    if (!top().node.IsMap())
      throw InputError(top().path, "expected a mapping, got " + shown(top().node));
    YAML::Node n = top().node[key];
    if (!n && required) throw InputError(path_of(key), "missing field");
    return n;
  }
  template <class T>
  void field(const char* key, T& value) {
    convert(lookup(key, true), path_of(key), value);
  }
  template <class T>
  void optional(const char* key, T& value, const T& fallback) {
    YAML::Node n = lookup(key, false);
    if (n)
      convert(n, path_of(key), value);
    else
      value = fallback;
  }
  // A value that may be unset: set when the key is there.
  template <class T>
  void optional(const char* key, std::optional<T>& value, const std::optional<T>& fallback) {
    YAML::Node n = lookup(key, false);
    if (!n) {
      value = fallback;
      return;
    }
    T v{};
    convert(n, path_of(key), v);
    value = v;
  }
  void finish_frame() {
    const Frame& f = top();
    if (!f.node.IsMap()) return;
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(f.known.begin(), f.known.end(), k) != f.known.end()) continue;
      const std::vector<std::string_view> known(f.known.begin(), f.known.end());
      const std::string best = core::closest_name(k, known);
      const std::string hint = best.empty() ? "" : " (did you mean '" + best + "'?)";
      std::string all;
      for (const auto& c : f.known) all += (all.empty() ? "" : ", ") + c;
      throw InputError(f.path.empty() ? k : f.path + "." + k,
                       "unknown field" + hint + "; known fields here: " + all);
    }
  }
  // Optional groups and lists keep their defaults when absent (files written before they
  // existed still read).
  template <class F>
  void optional_group(const char* key, F&& fn) {
    if (!top().node.IsMap() || !top().node[key]) {
      top().known.emplace_back(key);
      return;
    }
    group(key, std::forward<F>(fn));
  }
  template <class T, class F>
  void optional_list(const char* key, std::vector<T>& items, F&& fn) {
    if (!top().node.IsMap() || !top().node[key]) {
      top().known.emplace_back(key);
      items.clear();
      return;
    }
    list(key, items, std::forward<F>(fn));
  }
  template <class F>
  void group(const char* key, F&& fn) {
    YAML::Node n = lookup(key, true);
    if (!n.IsMap()) throw InputError(path_of(key), "expected a mapping, got " + shown(n));
    stack.push_back({n, path_of(key), {}});
    fn();
    finish_frame();
    stack.pop_back();
  }
  template <class T, class F>
  void list(const char* key, std::vector<T>& items, F&& fn) {
    YAML::Node n = lookup(key, true);
    if (!n.IsSequence()) throw InputError(path_of(key), "expected a list, got " + shown(n));
    items.assign(n.size(), T{});
    for (std::size_t i = 0; i < n.size(); ++i) {
      stack.push_back({n[i], path_of(key) + "[" + std::to_string(i) + "]", {}});
      if (!n[i].IsMap()) throw InputError(top().path, "expected a mapping, got " + shown(n[i]));
      fn(items[i]);
      finish_frame();
      stack.pop_back();
    }
  }
};

}  // namespace platoon::io
