#include "platoon/fuzz/checks.hpp"

#include <algorithm>
#include <exception>
#include <vector>

#include "platoon/core/error.hpp"
#include "platoon/io/scenario_io.hpp"

namespace platoon::fuzz {

namespace {

// Accepted scenarios must survive their own YAML: `show-config` output, scenario.yaml in every
// output folder and `--set` all rely on it.
std::string round_trip(const core::Scenario& s) {
  const std::string yaml = io::to_yaml_string(s);
  try {
    if (io::parse_scenario(yaml, "round trip") == s) return "";
    return "the accepted scenario reads back different from its own YAML:\n" + yaml;
  } catch (const core::InputError& e) {
    return std::string("the accepted scenario's own YAML is refused: ") + e.what() + "\n" + yaml;
  }
}

}  // namespace

std::string check_loading(const std::function<core::Scenario()>& load) {
  try {
    return round_trip(load());
  } catch (const core::InputError&) {
    return "";  // a clear refusal: exit 2
  } catch (const std::exception& e) {
    return std::string("not an InputError (exit 1, internal failure): ") + e.what();
  }
}

std::string check_scenario_text(std::string_view text) {
  return check_loading([&] { return io::parse_scenario(std::string(text), "fuzz"); });
}

std::string check_set_paths(std::string_view text) {
  std::vector<std::string> overrides;
  std::size_t from = 0;
  while (from <= text.size() && overrides.size() < 16) {
    const std::size_t nl = std::min(text.find('\n', from), text.size());
    overrides.emplace_back(text.substr(from, nl - from));
    from = nl + 1;
  }
  return check_loading([&] { return io::parse_scenario("{}", "fuzz", overrides); });
}

}  // namespace platoon::fuzz
