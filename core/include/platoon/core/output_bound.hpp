#pragma once
// An output bound (scenario `metrics.bounds`, checked by the claim `bounds`,
// proofs_numeric/src/claims/bounds.cpp): a linear combination of per-vehicle signals,
// y(t) = Σ gain_k · signal_k(vehicle_k, t), that must stay within [lo, hi] on [start, end) —
// ARCH-COMP's BNDd specs are e_i ≥ −d on [0, 20] s, one bound per follower.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "platoon/core/names.hpp"

namespace platoon::core {

// What a term reads of a vehicle at a sample instant (x: the longitudinal axis).
enum class OutputSignal : std::uint8_t {
  spacing_error,   // the longitudinal error of metrics and C3 (to the reference for AV1)
  lateral_error,   // p_y − (r_y + δ_y)
  gap,             // p_{i−1} − p_i (AV1: r − p), x
  relative_speed,  // v_{i−1} − v_i (AV1: ṙ − v), x
  p_x,
  p_y,
  v_x,
  v_y,
  u_x,  // the held input
  u_y,
};
template <>
struct EnumNames<OutputSignal> {
  static constexpr std::pair<OutputSignal, std::string_view> values[] = {
      {OutputSignal::spacing_error, "spacing_error"},
      {OutputSignal::lateral_error, "lateral_error"},
      {OutputSignal::gap, "gap"},
      {OutputSignal::relative_speed, "relative_speed"},
      {OutputSignal::p_x, "p_x"},
      {OutputSignal::p_y, "p_y"},
      {OutputSignal::v_x, "v_x"},
      {OutputSignal::v_y, "v_y"},
      {OutputSignal::u_x, "u_x"},
      {OutputSignal::u_y, "u_y"}};
};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct OutputTerm {
  OutputSignal signal = OutputSignal::spacing_error;
  int vehicle = 1;
  double gain = 1.0;
  bool operator==(const OutputTerm&) const = default;
};

struct OutputBound {
  std::string name = "bound";  // the verdict's quantity names it (BND30)
  std::vector<OutputTerm> terms;
  double lo = -kInfinity, hi = kInfinity;  // either may be ±.inf (one side only)
  double start = 0.0, end = kInfinity;     // s; end may be .inf (the whole run)
  bool operator==(const OutputBound&) const = default;
};

}  // namespace platoon::core
