#pragma once
// Reference trajectory of node 0 (docs/model.md §2): per axis a speed profile made of segments,
// integrated in closed form so that r, ṙ and r̈ are exact (no numerical quadrature).
#include <array>
#include <vector>

#include "platoon/core/names.hpp"

namespace platoon::core {

struct SpeedSegment {
  // hold: constant speed; quintic: an S-curve ramp to v_end; sine: v0 + amplitude·sin(omega·τ)
  // (a leader perturbation for string stability, docs/model.md §2); ramp: the speed linear to
  // v_end, a constant acceleration (v_end − v0)/duration (ARCH-COMP Platoon's leader input).
  enum class Kind { hold, quintic, sine, ramp };
  Kind kind = Kind::hold;
  double duration = 0.0;   // s
  double v_end = 0.0;      // m/s; the speed at the end of the segment (quintic and ramp only)
  double amplitude = 0.0;  // m/s (sine only)
  double omega = 0.0;      // rad/s (sine only)
  bool operator==(const SpeedSegment&) const = default;
};
template <>
struct EnumNames<SpeedSegment::Kind> {
  static constexpr std::pair<SpeedSegment::Kind, std::string_view> values[] = {
      {SpeedSegment::Kind::hold, "hold"},
      {SpeedSegment::Kind::quintic, "quintic"},
      {SpeedSegment::Kind::sine, "sine"},
      {SpeedSegment::Kind::ramp, "ramp"}};
};

// One axis: initial position and speed, then segments; after the last segment the speed holds.
struct ReferenceAxisSpec {
  double p0 = 0.0;
  double v0 = 0.0;
  std::vector<SpeedSegment> segments;
  bool operator==(const ReferenceAxisSpec&) const = default;
};

struct ReferenceSample {
  double p = 0.0;  // r
  double v = 0.0;  // ṙ
  double a = 0.0;  // r̈
};

class ReferenceAxis {
 public:
  ReferenceAxis() = default;
  explicit ReferenceAxis(const ReferenceAxisSpec& spec);
  ReferenceSample at(double t) const noexcept;

 private:
  struct Piece {
    double t0, t1, p0, v0, v1;
    SpeedSegment::Kind kind;
    double amplitude, omega;  // sine
  };
  std::vector<Piece> pieces_;  // the last piece extends to +infinity as a hold
};

class ReferenceTrajectory {
 public:
  ReferenceTrajectory() = default;
  ReferenceTrajectory(const ReferenceAxisSpec& x, const ReferenceAxisSpec& y)
      : axes_{ReferenceAxis(x), ReferenceAxis(y)} {}
  ReferenceSample at(double t, int axis) const noexcept { return axes_[axis].at(t); }

 private:
  std::array<ReferenceAxis, 2> axes_;
};

// Quintic S-curve s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (docs/model.md §2) and its integral and derivative.
constexpr double quintic_s(double tau) {
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}
constexpr double quintic_s_integral(double tau) {
  return tau * tau * tau * tau * (2.5 + tau * (-3.0 + tau));
}
constexpr double quintic_s_derivative(double tau) {
  return tau * tau * (30.0 + tau * (-60.0 + 30.0 * tau));
}

}  // namespace platoon::core
