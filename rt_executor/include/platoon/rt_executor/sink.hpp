#pragma once
// Everything observable leaves the executor through a Sink (docs/architecture.md, point 4).
#include <cmath>
#include <cstdint>
#include <vector>

#include "platoon/core/platoon.hpp"
#include "platoon/rt_executor/vehicle_runtime.hpp"

namespace platoon::rt {

// One trigger t_k of one vehicle.
struct TriggerRecord {
  double t = 0;
  int vehicle = 1;
  double since_last = NAN;  // t_k − t_{k−1}; NaN for the first trigger
  core::TriggerTerm ended_by = core::TriggerTerm::start;  // the term that set since_last
  double next_interval = NAN;  // interval scheduled at t_k; NaN when none (event policy, end)
  core::TriggerTerm next_term = core::TriggerTerm::event;  // the term that set next_interval
  double u[2] = {0, 0};                                    // u(t_k) applied
  double u_dot[2] = {NAN, NAN};                            // u̇̂(t_k) (self policies)
};

struct RunView {
  double t;
  const core::PlatoonModel& model;
  const std::vector<VehicleRuntime>& vehicles;
  const core::Scenario& scenario;

  // ū and the shared terms of vehicle index i on both axes, at this view's time, from its
  // controller family.
  void terms(std::size_t i, core::AxisTerms out[2]) const {
    const core::VehicleModel& m = model.vehicles[i];
    const VehicleRuntime& v = vehicles[i];
    core::family_of(m).control(m, model.reference, v.held, t, v.x.data(), out);
  }
  double state(std::size_t i, int axis, int slot) const {
    return vehicles[i].x[static_cast<std::size_t>(axis * model.vehicles[i].axis_stride() + slot)];
  }
  // The family's estimate p̂ (which 0) or v̂ (which 1) of vehicle i on one axis (the truth for a
  // family without an observer).
  double estimate(std::size_t i, int axis, int which) const {
    return state(i, axis, core::family_of(model.vehicles[i]).estimate_slot(which));
  }
};

class Sink {
 public:
  virtual ~Sink() = default;
  virtual bool wants_samples() const {
    return false;
  }                                                     // on_sample at every sample instant,
                                                        // after its packets and triggers
  virtual bool wants_records() const { return false; }  // on_record every record_interval
  virtual void on_start(const RunView&) {}
  virtual void on_sample(const RunView&) {}
  virtual void on_record(const RunView&) {}
  virtual void on_trigger(const TriggerRecord&, const RunView&) {}
  // A packet reached `receiver` at time t: kept (newer than the one held) or stale.
  virtual void on_packet(int /*receiver*/, const core::Packet&, double /*t*/, bool /*kept*/) {}
  virtual void on_finish(const RunView&) {}
};

// Fans one run out to several sinks.
class SinkList final : public Sink {
 public:
  void add(Sink& s) { sinks_.push_back(&s); }
  bool wants_samples() const override {
    for (auto* s : sinks_)
      if (s->wants_samples()) return true;
    return false;
  }
  bool wants_records() const override {
    for (auto* s : sinks_)
      if (s->wants_records()) return true;
    return false;
  }
  void on_start(const RunView& v) override {
    for (auto* s : sinks_) s->on_start(v);
  }
  void on_sample(const RunView& v) override {
    for (auto* s : sinks_)
      if (s->wants_samples()) s->on_sample(v);
  }
  void on_record(const RunView& v) override {
    for (auto* s : sinks_)
      if (s->wants_records()) s->on_record(v);
  }
  void on_trigger(const TriggerRecord& r, const RunView& v) override {
    for (auto* s : sinks_) s->on_trigger(r, v);
  }
  void on_packet(int r, const core::Packet& p, double t, bool kept) override {
    for (auto* s : sinks_) s->on_packet(r, p, t, kept);
  }
  void on_finish(const RunView& v) override {
    for (auto* s : sinks_) s->on_finish(v);
  }

 private:
  std::vector<Sink*> sinks_;
};

}  // namespace platoon::rt
