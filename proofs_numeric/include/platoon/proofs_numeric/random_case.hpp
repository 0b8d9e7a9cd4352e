#pragma once
// Random verification cases (docs/claims.md "Property-based tests"): admissible digraphs (a random
// spanning tree rooted at node 0 plus random extra edges and pinning), initial states near the
// formation, trigger constants in documented ranges, random seeds. A RandomCase is plain data,
// so a property-test framework can generate and shrink it; draw_case() draws one from a seed for
// `platoon verify --random`. Both use the ranges below.
#include <array>
#include <cstdint>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::proofs {

// The documented stable region the random cases are drawn from.
struct RandomRanges {
  static constexpr double extra_edge_probability = 0.15, pin_probability = 0.2;
  static constexpr double mass_lo = 1500, mass_hi = 2200;  // kg
  static constexpr double spacing = 10.0;                  // δ_i = (−10 (i−1), 0) m
  static constexpr double dp = 0.5, dpy = 0.3, dv = 0.5;   // truth offsets from the formation
  static constexpr double dp_hat = 0.3, dv_hat = 0.2;      // estimate offsets from the truth
  static constexpr double s_sigma_lo = 0.05, s_sigma_hi = 0.2;
  static constexpr double s_D_lo = 0.03, s_D_hi = 0.1;           // m/s²
  static constexpr double s_Lambda_lo = 0.5, s_Lambda_hi = 2.0;  // m/s³
  static constexpr double T_max_lo = 0.1, T_max_hi = 0.3;        // s
};

struct RandomVehicle {
  double mass = 1800;
  std::array<double, 6>
      offset{};  // (p_x, p_y, v_x) truth offsets, (p̂_x, p̂_y, v̂_x) estimate offsets
};

struct RandomCase {
  std::vector<RandomVehicle> vehicles;  // N = size
  std::vector<core::Edge> edges;        // admissible by construction (validated again on use)
  double s_sigma = 0.1, s_D = 0.05, s_Lambda = 1.0, T_max = 0.2;
  std::uint64_t seed = 1;
  double duration = 10.0;
};

// Draws a case from `seed` with N uniform in [n_lo, n_hi] and the random digraph's extra-edge
// and pinning probabilities (RandomRanges' by default).
RandomCase draw_case(std::uint64_t seed, int n_lo, int n_hi, double duration,
                     double extra_edge_probability = RandomRanges::extra_edge_probability,
                     double pin_probability = RandomRanges::pin_probability);

// Replaces the vehicles and the topology of `s` with the case's: masses, offsets from the
// formation δ_i = (−10 (i−1), 0) around s's reference at t = 0, and the case's edges.
void apply_random_platoon(core::Scenario& s, const RandomCase& c);

// The scenario of a case: the paper's plant, controller and reference, topology `explicit`,
// t_settle = duration / 2.
core::Scenario random_case(const RandomCase& c);

}  // namespace platoon::proofs
