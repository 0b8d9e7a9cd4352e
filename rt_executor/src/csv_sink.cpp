#include "platoon/rt_executor/csv_sink.hpp"

#include <fmt/format.h>

#include <cmath>

namespace platoon::rt {

using namespace core::slot;

void CsvSink::on_start(const RunView&) {
  if (traj_)
    *traj_ << "t,vehicle,p_x,p_y,v_x,v_y,p_hat_x,p_hat_y,v_hat_x,v_hat_y,u_x,u_y,u_bar_x,u_bar_y,"
              "z1_x,z1_y,z2_x,z2_y,q_x,q_y\n";
  if (events_)
    *events_
        << "t,vehicle,interval,term,next_interval,next_term,u_x,u_y,abs_u,udot_x,udot_y,abs_udot\n";
}

void CsvSink::on_record(const RunView& v) {
  fmt::memory_buffer b;
  for (std::size_t i = 0; i < v.vehicles.size(); ++i) {
    core::AxisTerms terms[2];
    v.terms(i, terms);
    const core::AxisTerms &ax = terms[0], &ay = terms[1];
    const auto& u = v.vehicles[i].held.u;
    fmt::format_to(std::back_inserter(b),
                   "{:.6f},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}"
                   ",{:.9g},{:.9g},"
                   "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n",
                   v.t, i + 1, v.state(i, 0, p), v.state(i, 1, p), v.state(i, 0, core::slot::v),
                   v.state(i, 1, core::slot::v), v.estimate(i, 0, 0), v.estimate(i, 1, 0),
                   v.estimate(i, 0, 1), v.estimate(i, 1, 1), u[0], u[1], ax.u_bar, ay.u_bar, ax.z1,
                   ay.z1, ax.z2, ay.z2, ax.d.q, ay.d.q);
  }
  traj_->write(b.data(), static_cast<std::streamsize>(b.size()));
}

void CsvSink::on_trigger(const TriggerRecord& r, const RunView&) {
  if (!events_) return;
  auto num = [](double x) { return std::isnan(x) ? std::string() : fmt::format("{:.9g}", x); };
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "{:.9f},{},{},{},{},{},{:.9g},{:.9g},{:.9g},{},{},{}\n",
                 r.t, r.vehicle, num(r.since_last), core::to_string(r.ended_by),
                 num(r.next_interval), core::to_string(r.next_term), r.u[0], r.u[1],
                 std::hypot(r.u[0], r.u[1]), num(r.u_dot[0]), num(r.u_dot[1]),
                 num(std::isnan(r.u_dot[0]) ? NAN : std::hypot(r.u_dot[0], r.u_dot[1])));
  events_->write(b.data(), static_cast<std::streamsize>(b.size()));
}

}  // namespace platoon::rt
