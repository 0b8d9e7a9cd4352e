#pragma once
// The scenario of one case of a sweep, a pure function of (spec, index): `--case K` reproduces
// case K, and no case depends on the thread or rank count or on the order cases finish.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "platoon/sweep/spec.hpp"

namespace platoon::sweep {

struct Case {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;                                  // the case's own seed
  std::vector<std::pair<std::string, std::string>> drawn;  // (key, value) as applied
  core::Scenario scenario;
};

// @throws core::InputError when the drawn values make an invalid scenario (naming the field).
Case make_case(const SweepSpec& spec, std::uint64_t index);

}  // namespace platoon::sweep
