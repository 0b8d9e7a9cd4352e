#pragma once
// One YAML document of a scenario file or a sweep spec, parsed strictly: yaml-cpp keeps a key
// given twice in a mapping and answers lookups with one of them (the first), so
// `{mass: 1800, mass: -1}` silently read as 1800; and YAML::Load drops a second document.
#include <yaml-cpp/yaml.h>

#include <string>

namespace platoon::io {

// The one document of `text`. `what` says what the text is in messages ("a scenario file").
// @throws core::InputError("origin:line:col", ...) for malformed YAML, a second document, or a
// key that appears twice in one mapping (naming the key and its path).
YAML::Node load_one_document(const std::string& text, const std::string& origin,
                             const std::string& what);

}  // namespace platoon::io
