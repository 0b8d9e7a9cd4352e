#include "platoon/core/reference.hpp"

namespace platoon::core {

ReferenceAxis::ReferenceAxis(const ReferenceAxisSpec& spec) {
  double t = 0.0, p = spec.p0, v = spec.v0;
  for (const auto& s : spec.segments) {
    const bool q = s.kind == SpeedSegment::Kind::quintic;
    const double v1 = q ? s.v_end : v;
    pieces_.push_back({t, t + s.duration, p, v, v1, q});
    // Exact end position: ∫ v0 + (v1 − v0) s(τ) dt = v0 D + (v1 − v0) D ∫₀¹ s = (v0 + v1) D / 2.
    p += q ? v * s.duration + (v1 - v) * s.duration * quintic_s_integral(1.0) : v * s.duration;
    t += s.duration;
    v = v1;
  }
  pieces_.push_back({t, t, p, v, v, false});  // final hold to +∞
}

ReferenceSample ReferenceAxis::at(double t) const noexcept {
  // Few pieces (a scenario has a handful): a linear scan from the back is cheapest.
  std::size_t k = pieces_.size() - 1;
  while (k > 0 && t < pieces_[k].t0) --k;
  const Piece& pc = pieces_[k];
  const double dt = t - pc.t0;
  if (!pc.quintic) return {pc.p0 + pc.v0 * dt, pc.v0, 0.0};
  const double D = pc.t1 - pc.t0;
  const double tau = dt / D;
  const double dv = pc.v1 - pc.v0;
  return {pc.p0 + pc.v0 * dt + dv * D * quintic_s_integral(tau), pc.v0 + dv * quintic_s(tau),
          dv / D * quintic_s_derivative(tau)};
}

}  // namespace platoon::core
