#include "scenario_merge.hpp"

#include <algorithm>
#include <functional>
#include <sstream>
#include <vector>

#include "platoon/core/error.hpp"

namespace platoon::io {

using core::InputError;

YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string k = it->first.Scalar();
    out[k] = out[k] ? merge(out[k], it->second) : YAML::Clone(it->second);
  }
  return out;
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "expected key.path=value, got '" + assignment + "'");
  std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::replace(path.begin(), path.end(), '[', '.');
  path.erase(std::remove(path.begin(), path.end(), ']'), path.end());
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');)
    if (!p.empty()) parts.push_back(p);
  YAML::Node value_node;
  try {
    value_node = YAML::Load(value);
  } catch (const YAML::Exception&) {
    value_node = YAML::Node(value);
  }
  if (value.empty()) value_node = YAML::Node("");
  std::function<void(YAML::Node, std::size_t, const std::string&)> set =
      [&](YAML::Node node, std::size_t k, const std::string& shown_path) {
        const std::string& key = parts[k];
        const std::string here = shown_path.empty() ? key : shown_path + "." + key;
        if (node.IsSequence()) {
          std::size_t idx = 0;
          try {
            idx = std::stoul(key);
          } catch (...) {
            throw InputError(shown_path, "is a list: index it with a number, got '" + key + "'");
          }
          if (idx >= node.size())
            throw InputError(shown_path, "index " + key + " out of range (the list has " +
                                             std::to_string(node.size()) + " entries)");
          if (k + 1 == parts.size())
            node[idx] = value_node;
          else
            set(node[idx], k + 1, shown_path + "[" + key + "]");
          return;
        }
        if (k + 1 == parts.size()) {
          node[key] = value_node;  // unknown keys are caught by the strict reader, with suggestions
          return;
        }
        if (!node[key]) node[key] = YAML::Node(YAML::NodeType::Map);
        set(node[key], k + 1, here);
      };
  if (parts.empty()) throw InputError("--set", "empty key in '" + assignment + "'");
  set(root, 0, "");
}

}  // namespace platoon::io
