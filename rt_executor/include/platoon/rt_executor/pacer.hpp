#pragma once
// Real-time pacing (docs/architecture.md "Real time"): the executor's loop is a template over a
// pacer, so the as-fast-as-possible path (NoPacer, empty inline hooks) pays nothing for it.
// RealtimePacer sleeps until each event's wall-clock deadline (CLOCK_MONOTONIC, absolute) and
// measures lateness, handler compute time and deadline misses. Pacing never changes what is
// computed, so a paced run has the same fingerprint.
#include <cstdint>
#include <vector>

namespace platoon::rt {

struct LatencySummary {
  double p50 = 0, p99 = 0, max = 0;  // ns
  std::uint64_t count = 0;
};

struct RealtimeReport {
  bool enabled = false;
  double speed = 0;
  LatencySummary lateness_ns;         // handler start − deadline, every event
  LatencySummary compute_ns;          // trigger handler duration
  std::uint64_t deadline_misses = 0;  // handler finished after the next sample instant
};

struct NoPacer {
  void before(std::int64_t /*tick*/) noexcept {}
  void after(std::int64_t /*tick*/, bool /*computes_control*/) noexcept {}
  RealtimeReport report() { return {}; }
};

class RealtimePacer {
 public:
  // speed: simulated seconds per wall second (1 = real time); T_ticks: the sample period [ns].
  RealtimePacer(double speed, std::int64_t T_ticks);
  // Sleeps until the deadline of an event at `tick`.
  void before(std::int64_t tick);
  // After the handler of the event at `tick`; computes_control: it was a trigger or a check.
  void after(std::int64_t tick, bool computes_control);
  RealtimeReport report();

 private:
  std::int64_t deadline(std::int64_t tick) const noexcept;
  double speed_;
  std::int64_t T_ticks_;
  std::int64_t wall0_;
  std::int64_t started_ = 0;
  std::uint64_t misses_ = 0;
  std::vector<double> lateness_, compute_;
};

}  // namespace platoon::rt
