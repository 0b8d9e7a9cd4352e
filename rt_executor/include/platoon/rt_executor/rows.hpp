#pragma once
// The numbers of platoon's tabular outputs — a trajectories.csv row per vehicle and a
// formation.csv row per record instant — computed here once, so the CSV files (csv_sink.hpp,
// io/plot.hpp) and the NumPy arrays of the Python module (docs/python.md) can never disagree.
#include <array>
#include <string>
#include <vector>

#include "platoon/rt_executor/sink.hpp"

namespace platoon::rt {

// trajectories.csv's columns after `t` and `vehicle`: the true state, the family's estimates,
// the held input u, and ū, z1, z2, q of both axes (docs/model.md eqs. (13)–(22)).
inline constexpr std::array<const char*, 18> kTrajectoryFields = {
    "p_x", "p_y",     "v_x",     "v_y",  "p_hat_x", "p_hat_y", "v_hat_x", "v_hat_y", "u_x",
    "u_y", "u_bar_x", "u_bar_y", "z1_x", "z1_y",    "z2_x",    "z2_y",    "q_x",     "q_y"};

// Vehicle index i's kTrajectoryFields at the view's time.
void trajectory_row(const RunView& v, std::size_t i, double out[kTrajectoryFields.size()]);

// formation.csv's columns: t, r_x, r_y, then per vehicle AV i: p_x_i, p_y_i, e_long_i, e_lat_i,
// dist_i (the Euclidean distance to the vehicle ahead; 0 for AV1).
inline constexpr int kFormationFieldsPerVehicle = 5;
std::vector<std::string> formation_columns(std::size_t vehicles);

// The formation row after `t` (r_x, r_y, then the vehicles' fields), appended to `out`.
void formation_row(const RunView& v, std::vector<double>& out);

}  // namespace platoon::rt
