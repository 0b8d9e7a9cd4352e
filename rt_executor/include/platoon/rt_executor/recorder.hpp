#pragma once
// In-memory recorder for proofs_numeric: every vehicle's full state, held input and ū at every
// sample instant, and every trigger. Memory ≈ (state + 8) doubles per vehicle per sample
// (about 50 MB for `linear`); sweeps use MetricsSink instead.
#include <vector>

#include "platoon/rt_executor/sink.hpp"

namespace platoon::rt {

struct SampleRow {
  double t = 0;
  core::StateVector x{};
  double u[2] = {0, 0};      // held input
  double u_bar[2] = {0, 0};  // ideal control
  double z1[2] = {0, 0}, z2[2] = {0, 0};
  double q[2] = {0, 0}, qdot[2] = {0, 0};
};

struct Recording {
  std::vector<std::vector<SampleRow>> samples;       // [vehicle][sample]
  std::vector<std::vector<TriggerRecord>> triggers;  // [vehicle][trigger]
  std::vector<std::vector<double>> arrivals;  // [vehicle] packet arrival times (jumps of q_i)
  int axis_stride = 0;
};

class Recorder final : public Sink {
 public:
  // Keeps every `every`-th sample instant (1: all).
  explicit Recorder(int every = 1) : every_(every) {}
  bool wants_samples() const override { return true; }
  void on_start(const RunView& v) override;
  void on_sample(const RunView& v) override;
  void on_trigger(const TriggerRecord& r, const RunView& v) override;
  void on_packet(int receiver, const core::Packet&, double t, bool kept) override {
    if (kept) rec_.arrivals[static_cast<std::size_t>(receiver - 1)].push_back(t);
  }
  const Recording& recording() const noexcept { return rec_; }

 private:
  int every_;
  long count_ = 0;
  Recording rec_;
};

}  // namespace platoon::rt
