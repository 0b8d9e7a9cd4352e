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

std::vector<std::string> split_key_path(const std::string& path) {
  // `a.b[2].c` and `a.b.2.c`: names separated by dots, each optionally followed by [index]
  // groups; an index is digits only. Anything else (`[0.mass`, `a..b`, `x]`) is refused.
  std::vector<std::string> parts;
  std::string cur;
  auto bad = [&](const std::string& why) {
    return InputError("--set", "malformed key path '" + path + "': " + why);
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      if (cur.empty() && (parts.empty() || path[i - 1] != ']')) throw bad("empty name");
      if (!cur.empty()) parts.push_back(cur);
      cur.clear();
    } else if (c == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("'[' without ']'");
      const std::string idx = path.substr(i + 1, close - i - 1);
      if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos)
        throw bad("an index must be digits, got '[" + idx + "]'");
      if (cur.empty() && (parts.empty() || path[i - 1] != ']')) throw bad("'[' after nothing");
      if (!cur.empty()) parts.push_back(cur);
      cur.clear();
      parts.push_back(idx);
      i = close;
      if (i + 1 < path.size() && path[i + 1] != '.' && path[i + 1] != '[')
        throw bad("expected '.' or '[' after ']'");
    } else if (c == ']') {
      throw bad("']' without '['");
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) parts.push_back(cur);
  if (parts.empty() || (!path.empty() && path.back() == '.')) throw bad("empty name");
  return parts;
}

YAML::Node override_value(const std::string& value) {
  if (value.empty()) return YAML::Node("");
  try {
    return YAML::Load(value);
  } catch (const YAML::Exception&) {
    return YAML::Node(value);
  }
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "expected key.path=value, got '" + assignment + "'");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const std::vector<std::string> parts = split_key_path(path);
  const YAML::Node value_node = override_value(value);
  std::function<void(YAML::Node, std::size_t, const std::string&)> set =
      [&](YAML::Node node, std::size_t k, const std::string& shown_path) {
        const std::string& key = parts[k];
        const std::string here = shown_path.empty() ? key : shown_path + "." + key;
        if (node.IsSequence()) {
          if (key.empty() || key.size() > 9 ||
              key.find_first_not_of("0123456789") != std::string::npos)
            throw InputError(shown_path, "is a list: index it with a number, got '" + key + "'");
          const std::size_t idx = std::stoul(key);
          if (idx >= node.size())
            throw InputError(shown_path, "index " + key + " out of range (the list has " +
                                             std::to_string(node.size()) + " entries)");
          if (k + 1 == parts.size())
            node[idx] = value_node;
          else
            set(node[idx], k + 1, shown_path + "[" + key + "]");
          return;
        }
        if (node.IsScalar())
          throw InputError("--set", "'" + shown_path +
                                        "' is a value, not a group: it has no field '" + key + "'");
        if (k + 1 == parts.size()) {
          node[key] = value_node;  // unknown keys are caught by the strict reader, with suggestions
          return;
        }
        if (!node[key]) {
          // An index into a list the scenario does not have (a written scenario leaves out the
          // fault lists without entries): the list is empty, not a group to create.
          const std::string& next = parts[k + 1];
          if (!next.empty() && next.size() <= 9 &&
              next.find_first_not_of("0123456789") == std::string::npos)
            throw InputError(here, "index " + next + " out of range (the list has 0 entries)");
          node[key] = YAML::Node(YAML::NodeType::Map);
        }
        set(node[key], k + 1, here);
      };
  set(root, 0, "");
}

}  // namespace platoon::io
