#pragma once
// The x axis of a plant and of a law written as linear maps, where they are linear: what the
// certifier assembles a platoon's closed loop from (proofs_numeric/certified_loop.hpp,
// docs/certification.md). What each entry stands for, which the certifier widens it by:
//   a plant's: the real value of the scenario's decimals within 2⁻⁵¹ relative (at most three
//     roundings: a decimal read, a ratio of two);
//   a law's: the double of a decimal as read (±half an ulp; an integer exactly), as lti's gains
//     are — a law whose entries are computed must fold that into its own rows, or it is not
//     certified.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace platoon::core {

// ẋ_a = A x_a + b u on the plant's entries of the x axis block (slot::p, slot::v first).
struct LinearPlantAxis {
  Eigen::MatrixXd A;  // size() × size()
  Eigen::VectorXd b;  // size()
};

// One received source's gains: on (p_j − δ_j) − (p_i − δ_i), v_j − v_i and u_j.
struct LinearLink {
  int source = 0;  // AV<source>
  double gains[3] = {0, 0, 0};
};

// Vehicle i's law on the x axis, linear in what it reads at the same instant:
//   L_i = reference · (r, ṙ, r̈) + own · (p_i − δ_i, v_i, a_i) + gap · (p_{i−1} − p_i − d_r,
//         v_{i−1} − v_i) + xi ξ_i + Σ_links (its three terms),
// a_i the plant's acceleration state (acceleration_slot ≥ 0) or else the applied u_i;
// u_i = L_i (static) or u_i = ξ_i with ξ̇_i = L_i (rate). The links are those that are up.
struct LinearLaw {
  double reference[3] = {0, 0, 0};
  double own[3] = {0, 0, 0};
  double gap[2] = {0, 0};
  double d_r = 0.0;  // δ_{i−1} − δ_i
  double xi = 0.0;
  bool rate = false;
  std::vector<LinearLink> links;
  // How long a link taken down still counts, its last packet predicted (lti's timeout under
  // `continuous`): > 0 with faults that take links down, the loop is no longer switched linear.
  double link_hold = 0.0;     // s
  std::string link_hold_key;  // the parameter that sets it, for messages
  // Whether the law runs on the lateral axis too (its events are then not the x axis's alone):
  // true unless the family says its lateral ū is 0, which the `event` bound relies on.
  bool lateral = true;
};

}  // namespace platoon::core
