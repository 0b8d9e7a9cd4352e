#include "platoon/core/reference.hpp"

#include <algorithm>
#include <cmath>

namespace platoon::core {

ReferenceAxis::ReferenceAxis(const ReferenceAxisSpec& spec) {
  double t = 0.0, p = spec.p0, v = spec.v0;
  using Kind = SpeedSegment::Kind;
  for (const auto& s : spec.segments) {
    const double D = s.duration;
    if (s.kind == Kind::sine) {
      // v = v0 + A sin ωτ, r = p0 + v0 τ + A (1 − cos ωτ)/ω; the speed at its end then holds.
      pieces_.push_back({t, t + D, p, v, v, Kind::sine, s.amplitude, s.omega});
      p += v * D + s.amplitude * (1.0 - std::cos(s.omega * D)) / s.omega;
      v += s.amplitude * std::sin(s.omega * D);
      t += D;
      continue;
    }
    const bool q = s.kind == Kind::quintic;
    if (s.kind == Kind::ramp) {  // p = p0 + v0 τ + a τ²/2, a = (v1 − v0)/D
      pieces_.push_back({t, t + D, p, v, s.v_end, Kind::ramp, 0.0, 0.0});
      p += 0.5 * (v + s.v_end) * D;
      v = s.v_end;
      t += D;
      continue;
    }
    const double v1 = q ? s.v_end : v;
    pieces_.push_back({t, t + D, p, v, v1, s.kind, 0.0, 0.0});
    // Exact end position: ∫ v0 + (v1 − v0) s(τ) dt = v0 D + (v1 − v0) D ∫₀¹ s = (v0 + v1) D / 2.
    p += q ? v * D + (v1 - v) * D * quintic_s_integral(1.0) : v * D;
    t += D;
    v = v1;
  }
  pieces_.push_back({t, t, p, v, v, Kind::hold, 0.0, 0.0});  // final hold to +∞
}

ReferenceSample ReferenceAxis::at(double t) const noexcept {
  // The last piece that starts at or before t (the first when none does). A handful of pieces
  // (a scenario's own): a linear scan from the back is cheapest; many (a falsifier's profile of
  // 40 or more): a binary search. Both find the same piece.
  std::size_t k = pieces_.size() - 1;
  if (pieces_.size() <= 8) {
    while (k > 0 && t < pieces_[k].t0) --k;
  } else {
    const auto after = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                        [](double x, const Piece& p) { return x < p.t0; });
    k = after == pieces_.begin() ? 0 : static_cast<std::size_t>(after - pieces_.begin()) - 1;
  }
  const Piece& pc = pieces_[k];
  const double dt = t - pc.t0;
  if (pc.kind == SpeedSegment::Kind::hold) return {pc.p0 + pc.v0 * dt, pc.v0, 0.0};
  if (pc.kind == SpeedSegment::Kind::sine) {
    const double s = std::sin(pc.omega * dt), c = std::cos(pc.omega * dt);
    return {pc.p0 + pc.v0 * dt + pc.amplitude * (1.0 - c) / pc.omega, pc.v0 + pc.amplitude * s,
            pc.amplitude * pc.omega * c};
  }
  const double D = pc.t1 - pc.t0;
  if (pc.kind == SpeedSegment::Kind::ramp) {
    const double a = (pc.v1 - pc.v0) / D;
    return {pc.p0 + pc.v0 * dt + 0.5 * a * dt * dt, pc.v0 + a * dt, a};
  }
  const double tau = dt / D;
  const double dv = pc.v1 - pc.v0;
  return {pc.p0 + pc.v0 * dt + dv * D * quintic_s_integral(tau), pc.v0 + dv * quintic_s(tau),
          dv / D * quintic_s_derivative(tau)};
}

}  // namespace platoon::core
