#pragma once
// Scenario files (YAML) ⇄ core::Scenario. The schema is written once (a visitor over the
// struct, src/yaml_schema.hpp), so reading, writing, unknown-key suggestions and `--set` paths
// can never drift apart. docs/scenario-format.md documents every field.
#include <string>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::io {

// Loads a built-in name or a YAML file, then applies `key.path=value` overrides in order,
// then validates. Every problem throws core::InputError naming the field (or file:line:col).
core::Scenario load_scenario(const std::string& name_or_path,
                             const std::vector<std::string>& overrides = {});

// Whether `path` is a well-formed key path (`a.b[2].c`), as --set and a sweep's vary: keys need
// it, without a scenario: a sweep spec checks its keys so before building any case.
// @throws InputError("--set", ...) naming what is malformed.
void check_key_path(const std::string& path);

// `s` with `key.path=value` overrides applied in order (as `--set`), then validated; the same
// as parsing to_yaml_string(s) with them, without the YAML text (a sweep builds every case so:
// the text round trip was 92 % of a short case's cost).
core::Scenario with_overrides(const core::Scenario& s, const std::vector<std::string>& overrides);

// The effective scenario as YAML; parsing it back gives an equal Scenario.
std::string to_yaml_string(const core::Scenario& s);

// Parses YAML text (`origin` names it in messages). A top-level `base: <built-in>` picks the
// defaults the file overrides (default `linear`); lists replace the base's lists.
core::Scenario parse_scenario(const std::string& yaml_text, const std::string& origin,
                              const std::vector<std::string>& overrides = {});

}  // namespace platoon::io
