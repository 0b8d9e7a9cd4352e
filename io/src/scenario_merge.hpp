#pragma once
// Internal to io: building the effective YAML tree: a file merged onto its base, and
// `--set key.path=value` overrides applied to the tree before it is read.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace platoon::io {

// Maps merge key by key; anything else (scalars, lists) replaces.
YAML::Node merge(const YAML::Node& base, const YAML::Node& over);

// `a.b[2].c` → {a, b, 2, c}. @throws InputError("--set", ...) for a malformed path.
std::vector<std::string> split_key_path(const std::string& path);

// The right-hand side of `key=value` as the node it sets: YAML when it parses, else the text.
YAML::Node override_value(const std::string& value);

// `a.b[2].c=value` or `a.b.2.c=value`: sets one node in the tree. Unknown keys are left for the
// strict reader, which names them with suggestions. @throws InputError("--set", ...).
void apply_override(YAML::Node& root, const std::string& assignment);

}  // namespace platoon::io
