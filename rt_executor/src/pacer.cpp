#include "platoon/rt_executor/pacer.hpp"

#include <time.h>

#include <algorithm>

namespace platoon::rt {

namespace {

std::int64_t monotonic_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t deadline) {
  timespec ts{static_cast<time_t>(deadline / 1000000000LL),
              static_cast<long>(deadline % 1000000000LL)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

LatencySummary summarise(std::vector<double>& v) {
  LatencySummary s;
  s.count = v.size();
  if (v.empty()) return s;
  auto pct = [&](double q) {
    const std::size_t k = std::min(
        v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  };
  s.p50 = pct(0.5);
  s.p99 = pct(0.99);
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

}  // namespace

RealtimePacer::RealtimePacer(double speed, std::int64_t T_ticks)
    : speed_(speed), T_ticks_(T_ticks), wall0_(monotonic_ns()) {}

std::int64_t RealtimePacer::deadline(std::int64_t tick) const noexcept {
  return wall0_ + static_cast<std::int64_t>(static_cast<double>(tick) / speed_);
}

void RealtimePacer::before(std::int64_t tick) {
  const std::int64_t d = deadline(tick);
  if (monotonic_ns() < d) sleep_until_ns(d);
  started_ = monotonic_ns();
  lateness_.push_back(static_cast<double>(started_ - d));
}

void RealtimePacer::after(std::int64_t tick, bool computes_control) {
  const std::int64_t finished = monotonic_ns();
  if (computes_control) compute_.push_back(static_cast<double>(finished - started_));
  const std::int64_t next_sample = (tick / T_ticks_ + 1) * T_ticks_;
  if (finished > deadline(next_sample)) ++misses_;
}

RealtimeReport RealtimePacer::report() {
  RealtimeReport r;
  r.enabled = true;
  r.speed = speed_;
  r.lateness_ns = summarise(lateness_);
  r.compute_ns = summarise(compute_);
  r.deadline_misses = misses_;
  return r;
}

}  // namespace platoon::rt
