#pragma once
// Streaming metric accumulators (docs/architecture.md, point 4): everything `platoon run` reports,
// computed on the fly at sample instants and triggers, with no trajectory stored. Memory is
// O(N + triggers) (the inter-event intervals are kept for their median).
//
// Definitions (per vehicle i, in index order):
//   longitudinal error e_i: AV1: p_1x − (r_x + δ_1x); AVi (i ≥ 2): spacing error
//                           (p_{i−1,x} − p_{i,x}) − (δ_{i−1,x} − δ_{i,x})
//   lateral error:          p_iy − (r_y + δ_iy)
//   hold-error ratio ρ:     max_a |u_a(t_k) − ū_a(t)| / (s_σ|u_a(t_k)| + s_D)  (docs/claims.md C2)
//   min pairwise distance:  all pairs when N ≤ 64, else consecutive vehicles only (O(N))
#include <cstdint>
#include <limits>
#include <vector>

#include "platoon/rt_executor/sink.hpp"

namespace platoon::rt {

struct VehicleMetrics {
  // tracking (after t_settle)
  double rms_long_error = 0, max_long_error = 0;
  double max_lateral_error = 0;
  double lateral_settling_time = 0;   // last time |lateral error| > lateral_uub (0: always within)
  bool lateral_settled = true;        // within lateral_uub at the end
  double max_observer_error = 0;      // max |p − p̂| (Euclidean) after t_settle
  double max_observer_error_all = 0;  // ... over the whole run
  double min_spacing = std::numeric_limits<double>::infinity();  // p_{i−1,x} − p_{i,x} (i ≥ 2)
  double peak_u[2] = {0, 0};                                     // max |u_a| applied
  // hold error (C2)
  double max_rho = 0, max_rho_time = 0;
  std::uint64_t rho_violations = 0, samples = 0;
  // triggering
  std::uint64_t triggers = 0, t_max_caps = 0;
  double min_interval = std::numeric_limits<double>::infinity(), max_interval = 0,
         median_interval = 0;
  double min_interval_time = 0;
  std::vector<double> intervals;  // consecutive trigger gaps
  // internal
  double sum_sq = 0;
  std::uint64_t settled_samples = 0;
};

struct PlatoonMetrics {
  std::vector<VehicleMetrics> vehicles;
  double min_pairwise_distance = std::numeric_limits<double>::infinity();
  double min_pairwise_time = 0;
  int min_pair[2] = {0, 0};
  bool spacing_reversed = false;  // some p_{i−1,x} ≤ p_{i,x} (C6)
};

class MetricsSink final : public Sink {
 public:
  // hold_error false: the hold-error ratio ρ (max_rho, rho_violations) is not measured — it
  // needs ū of every vehicle at every sample instant, ~17 % of a `linear` run — for a sweep's
  // `mode: metrics`, which does not report it.
  explicit MetricsSink(bool hold_error = true) : hold_error_(hold_error) {}
  bool wants_samples() const override { return true; }
  void on_start(const RunView& v) override;
  void on_sample(const RunView& v) override;
  void on_trigger(const TriggerRecord& r, const RunView& v) override;
  void on_finish(const RunView& v) override;
  const PlatoonMetrics& metrics() const noexcept { return m_; }

 private:
  PlatoonMetrics m_;
  double t_settle_ = 0, lateral_uub_ = 0;
  bool hold_error_ = true;
};

}  // namespace platoon::rt
