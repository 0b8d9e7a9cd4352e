#include "platoon/sweep/case.hpp"

#include <cmath>

#include "platoon/core/names.hpp"
#include "platoon/core/noise.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/random_case.hpp"

namespace platoon::sweep {

Case make_case(const SweepSpec& spec, std::uint64_t index) {
  Case c;
  c.index = index;
  // Counter-based: case k's draws depend on (seed, k) alone (docs/sweeps.md).
  c.seed = core::counter_hash(spec.seed, core::Stream::sweep, index, 0, 0);
  std::uint64_t draw = 0;
  auto u01 = [&] {
    return core::unit_uniform(core::counter_hash(spec.seed, core::Stream::sweep, index, 1, draw++));
  };
  core::Scenario s = spec.base_scenario;
  s.name = spec.name + "-" + std::to_string(index);
  s.seed = c.seed;
  if (spec.vehicles.enabled) {
    const proofs::RandomCase rc =
        proofs::draw_case(c.seed, spec.vehicles.lo, spec.vehicles.hi, s.duration,
                          spec.vehicles.extra_edge_probability, spec.vehicles.pin_probability);
    proofs::apply_random_platoon(s, rc);
    c.drawn.emplace_back("vehicles", std::to_string(rc.vehicles.size()));
  }
  std::vector<std::string> overrides;
  std::uint64_t rest = index;  // a grid's mixed-radix digits, the first dimension fastest
  for (const Dimension& d : spec.vary) {
    std::string value;
    if (d.range) {
      value = core::number_text(d.lo + (d.hi - d.lo) * u01());
      if (d.lo == d.hi) value = core::number_text(d.lo);
    } else if (spec.grid) {
      value = d.values[rest % d.values.size()];
      rest /= d.values.size();
    } else {
      const auto k = static_cast<std::size_t>(u01() * static_cast<double>(d.values.size()));
      value = d.values[std::min(k, d.values.size() - 1)];
    }
    c.drawn.emplace_back(d.key, value);
    overrides.push_back(d.key + "=" + value);
  }
  if (overrides.empty()) {
    core::validate(s);
    c.scenario = std::move(s);
  } else {
    c.scenario = io::with_overrides(s, overrides);
  }
  return c;
}

}  // namespace platoon::sweep
