#include "platoon/core/time_terms.hpp"

#include "time_terms_body.hpp"

namespace platoon::core {

void desired_trajectories(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, Desired d[2]) noexcept {
  const DesiredLanes l = desired_body(m, ref, in, t);
  d[0] = {l.q[0], l.qdot[0]};
  d[1] = {l.q[1], l.qdot[1]};
}

Desired desired_trajectory(const VehicleModel& m, const ReferenceTrajectory& ref,
                           const HeldInputs& in, double t, int axis) noexcept {
  Desired d[kAxes];
  desired_trajectories(m, ref, in, t, d);
  return d[axis];
}

void TimeTermsCache::set_disturbance(const PlantParams& p, double t) noexcept {
  TimeTermsUpdate::disturbance(*this, p, t);
}

// A family's hot path inlines this into its dispatched right-hand side (the paper's does); this
// entry is for a caller that keeps its own cache.
void TimeTermsCache::update(const VehicleModel& m, const ReferenceTrajectory& ref,
                            const HeldInputs& in, double t) noexcept {
  TimeTermsUpdate::update(*this, m, ref, in, t);
}

}  // namespace platoon::core
