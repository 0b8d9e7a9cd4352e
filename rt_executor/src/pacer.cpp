#include "platoon/rt_executor/pacer.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace platoon::rt {

std::int64_t monotonic_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

namespace {

void sleep_until_ns(std::int64_t deadline) {
  timespec ts{static_cast<time_t>(deadline / 1000000000LL),
              static_cast<long>(deadline % 1000000000LL)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

std::string refused(const char* what, int err) {
  return std::string(what) + " refused (" + std::strerror(err) + "): continuing without it";
}

}  // namespace

Histogram::Histogram(std::int64_t width_ns, std::size_t bins)
    : width_(width_ns), bins_(bins + 1, 0) {}

LatencySummary Histogram::summary() const noexcept {
  LatencySummary s;
  s.count = count_;
  if (count_ == 0) return s;
  s.p50 = percentile(0.5);
  s.p99 = percentile(0.99);
  s.max = max();
  s.mean = mean();
  return s;
}

void Histogram::add(std::int64_t ns) noexcept {
  const std::int64_t v = std::max<std::int64_t>(ns, 0);  // early wake-ups count as on time
  const auto b = static_cast<std::size_t>(v / width_);
  ++bins_[std::min(b, bins_.size() - 1)];
  ++count_;
  max_ = std::max(max_, v);
  sum_ += static_cast<double>(v);
}

double Histogram::percentile(double q) const noexcept {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1)) + 1;
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b + 1 < bins_.size(); ++b) {
    seen += bins_[b];
    if (seen >= rank)
      return std::min(static_cast<double>((static_cast<std::int64_t>(b) + 1) * width_), max());
  }
  return max();
}

double Histogram::mean() const noexcept {
  return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_);
}

RealtimePacer::RealtimePacer(const RealtimeOptions& options, std::int64_t T_ticks,
                             std::vector<std::string> kinds)
    : options_(options),
      T_ticks_(T_ticks),
      spin_ns_(static_cast<std::int64_t>(options.spin_us * 1000.0)),
      kinds_(std::move(kinds)),
      lateness_(kinds_.size(), Histogram(1000, 10000)),  // 1 µs bins up to 10 ms
      all_lateness_(1000, 10000),
      compute_(100, 10000),  // 100 ns bins up to 1 ms
      integration_(100, 10000),
      sinks_(100, 10000) {
  if (options_.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(options_.cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0)
      warnings_.push_back(
          refused(("CPU affinity to CPU " + std::to_string(options_.cpu)).c_str(), errno));
  }
  if (options_.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    warnings_.push_back(refused("mlockall", errno));
  if (options_.priority > 0) {
    sched_param p{};
    p.sched_priority = options_.priority;
    if (sched_setscheduler(0, SCHED_FIFO, &p) != 0)
      warnings_.push_back(
          refused(("SCHED_FIFO priority " + std::to_string(options_.priority)).c_str(), errno));
  }
  wall0_ = monotonic_ns();
}

std::int64_t RealtimePacer::deadline(std::int64_t tick) const noexcept {
  return wall0_ + static_cast<std::int64_t>(static_cast<double>(tick) / options_.speed);
}

void RealtimePacer::before(std::int64_t tick, std::uint32_t kind) {
  const std::int64_t d = deadline(tick);
  if (monotonic_ns() < d - spin_ns_) sleep_until_ns(d - spin_ns_);
  if (spin_ns_ > 0)
    while (monotonic_ns() < d) {
    }
  started_ = monotonic_ns();
  all_lateness_.add(started_ - d);
  if (kind < lateness_.size()) lateness_[kind].add(started_ - d);
}

void RealtimePacer::after(std::int64_t tick, bool computes_control) {
  const std::int64_t finished = monotonic_ns();
  if (computes_control) compute_.add(finished - started_);
  const std::int64_t next_sample = (tick / T_ticks_ + 1) * T_ticks_;
  if (finished > deadline(next_sample)) ++misses_;
}

RealtimeReport RealtimePacer::report() {
  RealtimeReport r;
  r.enabled = true;
  r.options = options_;
  r.warnings = warnings_;
  r.lateness = all_lateness_;
  r.deadline_misses = misses_;
  r.kinds = kinds_;
  r.lateness_by_kind = lateness_;
  r.compute = compute_;
  r.integration = integration_;
  r.sinks = sinks_;
  return r;
}

}  // namespace platoon::rt
