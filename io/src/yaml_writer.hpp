#pragma once
// Internal to io: a Scenario as a YAML tree, driven by the schema (yaml_schema.hpp).
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::io {

struct Writer {
  static constexpr bool writing = true;
  // The shortest text that reads back as the same double (0.2, not 0.20000000000000001).
  static std::string shortest(double v) {
    if (std::isnan(v)) return ".nan";
    if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
    return fmt::format("{}", v);
  }
  std::vector<YAML::Node> stack{YAML::Node(YAML::NodeType::Map)};
  YAML::Node& top() { return stack.back(); }

  template <class T>
  void field(const char* key, T& value) {
    if constexpr (core::NamedEnum<T>) {
      top()[key] = std::string(core::to_string(value));
    } else if constexpr (std::is_same_v<T, core::Vec2>) {
      YAML::Node seq(YAML::NodeType::Sequence);
      seq.SetStyle(YAML::EmitterStyle::Flow);
      seq.push_back(shortest(value[0]));
      seq.push_back(shortest(value[1]));
      top()[key] = seq;
    } else if constexpr (std::is_same_v<T, core::Matrix>) {
      YAML::Node rows(YAML::NodeType::Sequence);
      for (int r = 0; r < value.rows; ++r) {
        YAML::Node row(YAML::NodeType::Sequence);
        row.SetStyle(YAML::EmitterStyle::Flow);
        for (int c = 0; c < value.cols; ++c) row.push_back(shortest(value(r, c)));
        rows.push_back(row);
      }
      top()[key] = rows;
    } else if constexpr (std::is_floating_point_v<T>) {
      top()[key] = shortest(value);
    } else {
      top()[key] = value;
    }
  }
  template <class T>
  void optional(const char* key, T& value, const T&) {
    field(key, value);
  }
  // A value that may be unset: written when set.
  template <class T>
  void optional(const char* key, std::optional<T>& value, const std::optional<T>&) {
    if (value) field(key, *value);
  }
  template <class F>
  void optional_group(const char* key, F&& fn) {
    group(key, std::forward<F>(fn));
  }
  template <class T, class F>
  void optional_list(const char* key, std::vector<T>& items, F&& fn) {
    list(key, items, std::forward<F>(fn));
  }
  template <class F>
  void group(const char* key, F&& fn) {
    stack.emplace_back(YAML::NodeType::Map);
    fn();
    YAML::Node n = stack.back();
    stack.pop_back();
    top()[key] = n;
  }
  template <class T, class F>
  void list(const char* key, std::vector<T>& items, F&& fn) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (T& item : items) {
      stack.emplace_back(YAML::NodeType::Map);
      fn(item);
      YAML::Node n = stack.back();
      n.SetStyle(YAML::EmitterStyle::Flow);
      stack.pop_back();
      seq.push_back(n);
    }
    top()[key] = seq;
  }
};

}  // namespace platoon::io
