#pragma once
// What a run will cost before it starts (docs/scenario-format.md "Long runs"): a scenario
// admitted by validation may still run for hours (duration = 10^6 s, T = 10^-6 s, a dense
// random topology of thousands of vehicles). The CLI shows the estimate and asks for --yes above
// 10 minutes (cli/run_support.hpp); the progress line then shows the time left.
#include <string>

namespace platoon::core {

struct Scenario;

struct WorkEstimate {
  double vehicle_samples = 0;  // duration/T × N: every vehicle integrated over every period
  double link_samples = 0;     // duration/T × links: what receiving packets adds
  double seconds = 0;          // on the reference machine (below)
  // "2e+08 vehicle-samples and 4e+08 link-samples, about 3.1 h"
  std::string text() const;
};

// Measured with `platoon run` on random topologies of 50-1000 vehicles and 10^3-10^4 links,
// 1-20 s (the 2-vCPU AMD EPYC VM, g++ 12 -O3, 2026-12-17; docs/scenario-format.md): a least-
// squares fit of the wall time to the two counts, within a factor of 2 of every run measured.
// The fixed scenarios' own fast paths (`linear`: 84 ms for 2·10^5 vehicle-samples) run faster.
inline constexpr double kSecondsPerVehicleSample = 750e-9;
inline constexpr double kSecondsPerLinkSample = 104e-9;

// One run of `s`, its links counted from the topology's kind (a random one's expected count,
// without drawing it).
WorkEstimate estimate_work(const Scenario& s);

}  // namespace platoon::core
