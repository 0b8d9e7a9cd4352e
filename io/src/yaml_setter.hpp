#pragma once
// Internal to io: one `--set` assignment applied to a Scenario struct directly, driven by the
// schema (yaml_schema.hpp) like the reader, and converting the value with the reader's own
// conversion, so the field and its messages are the ones `--set` on the YAML tree gives. Only
// fields outside lists are reached (a sweep varies those); anything else is left to the tree
// route (with_overrides falls back). A sweep builds every case so: the YAML tree was ~2 ms of
// each case (docs/sweeps.md "Throughput").
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "yaml_reader.hpp"

namespace platoon::io {

struct Setter {
  static constexpr bool writing = false;
  const std::vector<std::string>& parts;  // the key path, split
  const YAML::Node& value;
  std::size_t depth = 0;
  bool done = false;

  bool leaf(const char* key) const { return depth + 1 == parts.size() && parts[depth] == key; }
  std::string path() const {
    std::string p;
    for (const auto& k : parts) p += (p.empty() ? "" : ".") + k;
    return p;
  }
  template <class T>
  void field(const char* key, T& ref) {
    if (!leaf(key)) return;
    Reader::convert(value, path(), ref);
    done = true;
  }
  template <class T>
  void optional(const char* key, T& ref, const T&) {
    field(key, ref);
  }
  template <class T>
  void optional(const char* key, std::optional<T>& ref, const std::optional<T>&) {
    if (!leaf(key)) return;
    T v{};
    Reader::convert(value, path(), v);
    ref = v;
    done = true;
  }
  template <class F>
  void group(const char* key, F&& fn) {
    if (depth + 1 >= parts.size() || parts[depth] != key) return;
    ++depth;
    fn();
    --depth;
  }
  template <class F>
  void optional_group(const char* key, F&& fn) {
    group(key, std::forward<F>(fn));
  }
  template <class T, class F>
  void list(const char*, std::vector<T>&, F&&) {}
  template <class T, class F>
  void optional_list(const char*, std::vector<T>&, F&&) {}
};

}  // namespace platoon::io
