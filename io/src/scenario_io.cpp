#include "platoon/io/scenario_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "platoon/core/error.hpp"
#include "platoon/rt_executor/integrator.hpp"
#include "scenario_merge.hpp"
#include "yaml_reader.hpp"
#include "yaml_schema.hpp"
#include "yaml_writer.hpp"

namespace platoon::io {

using core::InputError;

namespace {

YAML::Node to_node(core::Scenario s) {
  Writer w;
  visit_scenario(w, s);
  return w.stack.front();
}

core::Scenario from_node(const YAML::Node& n) {
  core::Scenario s;
  Reader r(n);
  visit_scenario(r, s);
  r.finish_frame();
  return s;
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

std::string to_yaml_string(const core::Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << to_node(s);
  return std::string(out.c_str()) + "\n";
}

core::Scenario parse_scenario(const std::string& text, const std::string& origin,
                              const std::vector<std::string>& overrides) {
  YAML::Node doc;
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1)
      throw InputError(origin, "holds " + std::to_string(docs.size()) +
                                   " YAML documents (separated by ---); a scenario file holds one");
    if (!docs.empty()) doc = docs.front();
  } catch (const YAML::ParserException& e) {
    throw InputError(
        origin + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
        "malformed YAML: " + e.msg);
  }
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
  return finish(merge(to_node(core::builtin_scenario(base)), doc), overrides);
}

core::Scenario load_scenario(const std::string& name_or_path,
                             const std::vector<std::string>& overrides) {
  const auto names = core::builtin_scenario_names();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end())
    return finish(to_node(core::builtin_scenario(name_or_path)), overrides);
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
    throw InputError("scenario", "cannot open file '" + name_or_path +
                                     "' (and it is not a built-in scenario: " + all + ")");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), name_or_path, overrides);
}

}  // namespace platoon::io
