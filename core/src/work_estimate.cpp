#include "platoon/core/work_estimate.hpp"

#include <cstdio>

#include "platoon/core/scenario.hpp"

namespace platoon::core {

std::string WorkEstimate::text() const {
  char time[64], all[192];
  if (seconds < 120)
    std::snprintf(time, sizeof time, "%.0f s", seconds);
  else if (seconds < 7200)
    std::snprintf(time, sizeof time, "%.0f min", seconds / 60);
  else
    std::snprintf(time, sizeof time, "%.1f h", seconds / 3600);
  std::snprintf(all, sizeof all, "%.2g vehicle-samples and %.2g link-samples, about %s",
                vehicle_samples, link_samples, time);
  return all;
}

WorkEstimate estimate_work(const Scenario& s) {
  const double n = static_cast<double>(s.vehicles.size());
  double links = n;  // predecessor: one each
  switch (s.topology.kind) {
    case TopologyKind::predecessor:
      break;
    case TopologyKind::leader_predecessor:
    case TopologyKind::bidirectional:
      links = 2 * n - 1;
      break;
    case TopologyKind::explicit_edges:
      links = static_cast<double>(s.topology.edges.size());
      break;
    case TopologyKind::random:  // the tree, the pins, the extra edges
      links = n * (1 + s.topology.random.pin_probability) +
              n * (n - 1) * s.topology.random.extra_edge_probability;
      break;
  }
  WorkEstimate w;
  const double periods = s.measurement.T > 0 ? s.duration / s.measurement.T : 0;
  w.vehicle_samples = periods * n;
  w.link_samples = periods * links;
  w.seconds = w.vehicle_samples * kSecondsPerVehicleSample + w.link_samples * kSecondsPerLinkSample;
  return w;
}

}  // namespace platoon::core
