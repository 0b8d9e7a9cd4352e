#include "platoon/rt_executor/rows.hpp"

#include <fmt/format.h>

#include <cmath>

namespace platoon::rt {

using core::slot::p;

void trajectory_row(const RunView& v, std::size_t i, double out[kTrajectoryFields.size()]) {
  core::AxisTerms terms[2];
  v.terms(i, terms);
  const core::AxisTerms &ax = terms[0], &ay = terms[1];
  const auto& u = v.vehicles[i].held.u;
  const double row[kTrajectoryFields.size()] = {v.state(i, 0, p),
                                                v.state(i, 1, p),
                                                v.state(i, 0, core::slot::v),
                                                v.state(i, 1, core::slot::v),
                                                v.estimate(i, 0, 0),
                                                v.estimate(i, 1, 0),
                                                v.estimate(i, 0, 1),
                                                v.estimate(i, 1, 1),
                                                u[0],
                                                u[1],
                                                ax.u_bar,
                                                ay.u_bar,
                                                ax.z1,
                                                ay.z1,
                                                ax.z2,
                                                ay.z2,
                                                ax.d.q,
                                                ay.d.q};
  std::copy(std::begin(row), std::end(row), out);
}

std::vector<std::string> formation_columns(std::size_t vehicles) {
  std::vector<std::string> c = {"t", "r_x", "r_y"};
  for (std::size_t i = 1; i <= vehicles; ++i)
    for (const char* f : {"p_x", "p_y", "e_long", "e_lat", "dist"})
      c.push_back(fmt::format("{}_{}", f, i));
  return c;
}

void formation_row(const RunView& v, std::vector<double>& out) {
  const double rx = v.model.reference.at(v.t, 0).p, ry = v.model.reference.at(v.t, 1).p;
  out.push_back(rx);
  out.push_back(ry);
  for (std::size_t i = 0; i < v.vehicles.size(); ++i) {
    const double px = v.state(i, 0, p), py = v.state(i, 1, p);
    const double qx = i > 0 ? v.state(i - 1, 0, p) : 0.0, qy = i > 0 ? v.state(i - 1, 1, p) : 0.0;
    out.push_back(px);
    out.push_back(py);
    out.push_back(core::longitudinal_error(v.model, i, px, qx, rx, v.state(i, 0, core::slot::v)));
    out.push_back(core::lateral_error(v.model, i, py, ry));
    out.push_back(i > 0 ? std::hypot(qx - px, qy - py) : 0.0);
  }
}

}  // namespace platoon::rt
