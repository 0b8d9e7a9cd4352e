#include "platoon/io/scenario_io.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "platoon/core/error.hpp"
#include "platoon/io/yaml_document.hpp"
#include "platoon/rt_executor/integrator.hpp"
#include "scenario_merge.hpp"
#include "yaml_reader.hpp"
#include "yaml_schema.hpp"
#include "yaml_setter.hpp"
#include "yaml_writer.hpp"

namespace platoon::io {

using core::InputError;

namespace {

// Every path of the schema's own fields and groups (visit_parameters skips itself for it).
struct PathCollector {
  static constexpr bool writing = false;
  static constexpr bool collects_generic_paths = true;
  std::vector<std::string> prefix;
  std::set<std::string> paths;
  std::string here(const char* key) const {
    std::string p;
    for (const auto& k : prefix) (p += k) += '.';
    return p + key;
  }
  template <class T>
  void field(const char* key, T&) {
    paths.insert(here(key));
  }
  template <class T>
  void optional(const char* key, T&, const T&) {
    paths.insert(here(key));
  }
  template <class F>
  void group(const char* key, F&& fn) {
    paths.insert(here(key));
    prefix.emplace_back(key);
    fn();
    prefix.pop_back();
  }
  template <class F>
  void optional_group(const char* key, F&& fn) {
    group(key, std::forward<F>(fn));
  }
  template <class T, class F>
  void list(const char* key, std::vector<T>&, F&&) {
    paths.insert(here(key));
  }
  template <class T, class F>
  void optional_list(const char* key, std::vector<T>& items, F&& fn) {
    list(key, items, std::forward<F>(fn));
  }
};

// A declared parameter may not take a key or group the schema has (plant.g, a group
// `disturbance`), nor sit in a section the schema does not visit: either would be read or
// written as something else. Checked once per set of registered plug-ins.
void check_parameter_declarations() {
  static std::mutex mutex;
  static const std::vector<core::DeclaredParameter>* checked = nullptr;
  const auto& all = core::declared_parameters();
  const std::lock_guard<std::mutex> lock(mutex);
  if (checked == &all) return;
  PathCollector c;
  core::Scenario s;
  visit_scenario(c, s);
  for (const core::DeclaredParameter& d : all) {
    const std::string section(d.block->section);
    if (section != "controller" && section != "plant" && section != "observer" &&
        section != "trigger")
      throw std::logic_error(d.owners + " declares " + d.path + " in section '" + section +
                             "', which the scenario schema does not read (controller, plant, "
                             "observer, trigger)");
    const std::string group =
        d.block->group.empty() ? std::string() : section + "." + std::string(d.block->group);
    if (c.paths.count(d.path) || (!group.empty() && c.paths.count(group)))
      throw std::logic_error(d.owners + " declares " + d.path +
                             ", a field or group the scenario already has");
  }
  checked = &all;
}

YAML::Node to_node(core::Scenario s) {
  check_parameter_declarations();
  Writer w;
  visit_scenario(w, s);
  return w.stack.front();
}

core::Scenario from_node(const YAML::Node& n) {
  check_parameter_declarations();
  core::Scenario s;
  Reader r(n);
  visit_scenario(r, s);
  r.finish_frame();
  return s;
}

// A built-in scenario as a YAML tree (a copy: merging must not touch the cached one). Writing
// one costs ~0.4 ms of yaml-cpp node building, a quarter of loading a file; the fuzzers and
// sweeps load thousands, so each is written once.
YAML::Node builtin_node(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, YAML::Node> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, to_node(core::builtin_scenario(name))).first;
  return YAML::Clone(it->second);
}

core::Scenario finish(YAML::Node merged, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_override(merged, o);
  core::Scenario s = from_node(merged);
  core::validate(s);
  // Integrators are registered in rt_executor, which core's validation cannot see.
  rt::integrator_type(s.integrator.kind);
  return s;
}

}  // namespace

void check_key_path(const std::string& path) {
  (void)split_key_path(path);
}

core::Scenario with_overrides(const core::Scenario& s, const std::vector<std::string>& overrides) {
  // Fields outside lists are set on a copy of the struct (yaml_setter.hpp); the first
  // assignment it cannot place sends them all through the YAML tree, which gives the errors.
  core::Scenario out = s;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) return finish(to_node(s), overrides);
    const std::vector<std::string> parts = split_key_path(o.substr(0, eq));
    const YAML::Node value = override_value(o.substr(eq + 1));
    Setter setter{parts, value};
    try {
      visit_scenario(setter, out);
    } catch (const InputError&) {
      setter.done = false;  // a bad value: the tree route reports it, in its order
    }
    if (!setter.done) return finish(to_node(s), overrides);
  }
  core::validate(out);
  rt::integrator_type(out.integrator.kind);  // as finish() does
  return out;
}

std::string to_yaml_string(const core::Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << to_node(s);
  return std::string(out.c_str()) + "\n";
}

core::Scenario parse_scenario(const std::string& text, const std::string& origin,
                              const std::vector<std::string>& overrides) {
  YAML::Node doc = load_one_document(text, origin, "a scenario file");
  if (doc.IsNull()) doc = YAML::Node(YAML::NodeType::Map);
  if (!doc.IsMap())
    throw InputError(origin, "a scenario file must be a YAML mapping at the top level");
  std::string base = "linear";
  if (doc["base"]) {
    if (!doc["base"].IsScalar())
      throw InputError("base", "expected the name of a built-in scenario");
    base = doc["base"].Scalar();
    doc.remove("base");
  }
  YAML::Node base_node;
  try {
    base_node = builtin_node(base);
  } catch (const InputError& e) {  // named as the file's field: the user wrote `base:`
    const std::string m = e.what(), prefix = e.field() + ": ";
    throw InputError("base", m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m);
  }
  return finish(merge(base_node, doc), overrides);
}

core::Scenario load_scenario(const std::string& name_or_path,
                             const std::vector<std::string>& overrides) {
  const auto names = core::builtin_scenario_names();
  if (core::is_builtin_scenario(name_or_path)) return finish(builtin_node(name_or_path), overrides);
  // Only a regular file of reasonable size: a directory, a device (/dev/zero) or a huge file
  // is refused before it is read.
  constexpr std::uintmax_t kMaxScenarioBytes = 1 << 20;
  std::error_code ec;
  const auto st = std::filesystem::status(name_or_path, ec);
  if (!ec && std::filesystem::is_directory(st))
    throw InputError("scenario", "'" + name_or_path + "' is a directory, not a scenario file");
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw InputError("scenario", "'" + name_or_path + "' is not a regular file");
  if (!ec && std::filesystem::exists(st)) {
    const std::uintmax_t size = std::filesystem::file_size(name_or_path, ec);
    if (!ec && size > kMaxScenarioBytes)
      throw InputError("scenario", "'" + name_or_path + "' has " + std::to_string(size) +
                                       " bytes; a scenario file has at most 1 MiB");
  }
  std::ifstream in(name_or_path, std::ios::binary);
  if (!in) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    all += ", cacc-string-<N> for N in [2, 1000] (e.g. cacc-string-16)";
    if (name_or_path.rfind("cacc-string-", 0) == 0 &&  // `cacc-string-N` taken literally
        name_or_path.find_first_of("/.") == std::string::npos)
      throw InputError("scenario", "'" + name_or_path +
                                       "': cacc-string-<N> takes the vehicle count N as a "
                                       "number in [2, 1000], e.g. cacc-string-16");
    throw InputError("scenario", "cannot open file '" + name_or_path +
                                     "' (and it is not a built-in scenario: " + all + ")");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), name_or_path, overrides);
}

}  // namespace platoon::io
