#include "platoon/rt_executor/recorder.hpp"

#include <cmath>

namespace platoon::rt {

void Recorder::on_start(const RunView& v) {
  rec_.samples.assign(v.vehicles.size(), {});
  rec_.triggers.assign(v.vehicles.size(), {});
  rec_.arrivals.assign(v.vehicles.size(), {});
  rec_.axis_stride = v.model.vehicles.front().axis_stride();
  const auto n =
      static_cast<std::size_t>(std::llround(v.scenario.duration / v.scenario.measurement.T)) /
          static_cast<std::size_t>(every_) +
      1;
  for (auto& s : rec_.samples) s.reserve(n);
}

void Recorder::on_sample(const RunView& v) {
  if (count_++ % every_ != 0) return;
  for (std::size_t i = 0; i < v.vehicles.size(); ++i) {
    SampleRow r;
    r.t = v.t;
    r.x = v.vehicles[i].x;
    core::AxisTerms terms[2];
    v.terms(i, terms);
    for (int a = 0; a < core::kAxes; ++a) {
      const core::AxisTerms& at = terms[a];
      r.u[a] = v.vehicles[i].held.u[a];
      r.u_bar[a] = at.u_bar;
      r.z1[a] = at.z1;
      r.z2[a] = at.z2;
      r.q[a] = at.d.q;
      r.qdot[a] = at.d.qdot;
    }
    rec_.samples[i].push_back(r);
  }
}

void Recorder::on_trigger(const TriggerRecord& r, const RunView&) {
  rec_.triggers[static_cast<std::size_t>(r.vehicle - 1)].push_back(r);
}

}  // namespace platoon::rt
