#pragma once
// Real-time pacing (docs/realtime.md; docs/architecture.md "Real time"): the executor's loop is
// a template over a pacer, so the as-fast-as-possible path (NoPacer, empty inline hooks) pays
// nothing for it. RealtimePacer sleeps until each event's wall-clock deadline (CLOCK_MONOTONIC,
// absolute; optionally sleeping only until spin_us before it and spinning the rest), and
// measures wake-up lateness per event kind and the control handlers' compute time into
// histograms allocated up front, so the loop never allocates. It can run under SCHED_FIFO,
// with memory locked and pinned to one CPU. Pacing never changes what is computed: a paced run
// has the same fingerprint.
#include <cstdint>
#include <string>
#include <vector>

namespace platoon::rt {

// CLOCK_MONOTONIC in ns.
std::int64_t monotonic_ns() noexcept;

// What `--realtime`, `--rt-priority`, `--mlock`, `--cpu`, `--spin-us` ask for.
struct RealtimeOptions {
  double speed = 0.0;        // simulated s per wall s; ≤ 0: not paced
  int priority = 0;          // SCHED_FIFO priority in [1, 99]; 0: the scheduler is left alone
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE)
  int cpu = -1;              // pin the process to this CPU; −1: no affinity
  double spin_us = 0.0;      // sleep until this long before each deadline, then spin [µs]
};

struct LatencySummary {
  double p50 = 0, p99 = 0, max = 0, mean = 0;  // ns
  std::uint64_t count = 0;
};

// A fixed-bin histogram of nanosecond values: `bins` bins of `width_ns`, plus one overflow bin;
// the exact maximum and mean are kept beside it. Percentiles are bin upper edges.
class Histogram {
 public:
  Histogram() : Histogram(1, 0) {}  // empty: only the overflow bin
  Histogram(std::int64_t width_ns, std::size_t bins);
  LatencySummary summary() const noexcept;
  void add(std::int64_t ns) noexcept;
  std::uint64_t count() const noexcept { return count_; }
  double percentile(double q) const noexcept;  // ns; the overflow bin reports the maximum
  double max() const noexcept { return static_cast<double>(max_); }
  double mean() const noexcept;
  std::int64_t width_ns() const noexcept { return width_; }
  const std::vector<std::uint64_t>& bins() const noexcept { return bins_; }  // last: overflow

 private:
  std::int64_t width_;
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  std::int64_t max_ = 0;
  double sum_ = 0;
};

struct RealtimeReport {
  bool enabled = false;
  RealtimeOptions options;
  std::vector<std::string> warnings;  // what the OS refused (priority, locking, affinity)
  std::uint64_t deadline_misses = 0;  // handler finished after the next sample instant
  // Handler start − deadline: every event (1 µs bins up to 10 ms), and per event kind (names as
  // given to the pacer).
  Histogram lateness;
  std::vector<std::string> kinds;
  std::vector<Histogram> lateness_by_kind;
  // Trigger and check handler duration (100 ns bins up to 1 ms); of a trigger handler, the
  // part spent integrating the vehicle up to the trigger instant and the part spent in the
  // sinks' on_trigger (CSV rows, metrics); the rest is the control law, u̇̂ and the broadcast.
  Histogram compute, integration, sinks;
};

struct NoPacer {
  void before(std::int64_t /*tick*/, std::uint32_t /*kind*/) noexcept {}
  void after(std::int64_t /*tick*/, bool /*computes_control*/) noexcept {}
  RealtimeReport report() { return {}; }
};

class RealtimePacer {
 public:
  // T_ticks: the sample period [ns]; kinds: a name per event kind the executor dispatches.
  // Applies the priority, memory locking and affinity; what the OS refuses becomes a warning
  // in the report and the run continues without it.
  RealtimePacer(const RealtimeOptions& options, std::int64_t T_ticks,
                std::vector<std::string> kinds);
  // Sleeps (and spins) until the deadline of an event at `tick` of the given kind.
  void before(std::int64_t tick, std::uint32_t kind);
  // After the handler of the event at `tick`; computes_control: it was a trigger or a check.
  void after(std::int64_t tick, bool computes_control);
  RealtimeReport report();
  // Where the executor adds the integration time of each trigger handler.
  Histogram& trigger_integration() noexcept { return integration_; }
  Histogram& trigger_sinks() noexcept { return sinks_; }

 private:
  std::int64_t deadline(std::int64_t tick) const noexcept;
  RealtimeOptions options_;
  std::int64_t T_ticks_;
  std::int64_t spin_ns_;
  std::int64_t wall0_;
  std::int64_t started_ = 0;
  std::uint64_t misses_ = 0;
  std::vector<std::string> warnings_;
  std::vector<std::string> kinds_;
  std::vector<Histogram> lateness_;  // per kind
  Histogram all_lateness_, compute_, integration_, sinks_;
};

// Runs f and adds its duration to *h; just runs f when h is null (not a real-time run).
template <class F>
void timed(Histogram* h, F&& f) {
  if (!h) {
    f();
    return;
  }
  const std::int64_t t0 = monotonic_ns();
  f();
  h->add(monotonic_ns() - t0);
}

}  // namespace platoon::rt
