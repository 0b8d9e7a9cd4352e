#include "platoon/rt_executor/csv_sink.hpp"

#include <fmt/format.h>

#include <cmath>

#include "platoon/rt_executor/rows.hpp"

namespace platoon::rt {

void CsvSink::on_start(const RunView&) {
  if (traj_) {
    *traj_ << "t,vehicle";
    for (const char* f : kTrajectoryFields) *traj_ << ',' << f;
    *traj_ << '\n';
  }
  if (events_)
    *events_
        << "t,vehicle,interval,term,next_interval,next_term,u_x,u_y,abs_u,udot_x,udot_y,abs_udot\n";
}

void CsvSink::on_record(const RunView& v) {
  fmt::memory_buffer b;
  double row[kTrajectoryFields.size()];
  for (std::size_t i = 0; i < v.vehicles.size(); ++i) {
    trajectory_row(v, i, row);
    fmt::format_to(std::back_inserter(b), "{:.6f},{}", v.t, i + 1);
    for (double x : row) fmt::format_to(std::back_inserter(b), ",{:.9g}", x);
    b.push_back('\n');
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
