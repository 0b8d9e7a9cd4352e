#pragma once
// Per-link channel (docs/model.md §5): delay (constant + uniform jitter) and loss (Bernoulli or
// Gilbert–Elliott bursts). Every draw is keyed by (seed, link, packet sequence), so a link's
// fate never depends on other links or on event order. Gilbert–Elliott keeps one state per
// link, advanced once per packet on that link (packets on a link are sent in time order).
#include <cmath>
#include <cstdint>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::rt {

struct ChannelCounters {
  std::uint64_t sent = 0, delivered = 0, dropped = 0, stale = 0;
  std::uint64_t faulted = 0;  // not sent or not received: a link or radio outage (faults)
};

struct Transmission {
  bool dropped = false;
  std::int64_t delay_ticks = 0;
};

class Channel {
 public:
  Channel(const core::ChannelSpec& spec, std::uint64_t seed, std::size_t links);
  // The fate of packet `seq` on `link`. Counts sent and dropped.
  Transmission transmit(std::size_t link, std::uint64_t seq) noexcept;
  // Every packet arrives at the instant it is sent: no loss model, no delay, no jitter.
  bool immediate() const noexcept {
    return spec_.loss == core::LossModel::none && spec_.jitter == 0.0 &&
           std::llround(spec_.delay * 1e9) == 0;
  }
  void count_delivered() noexcept { ++counters_.delivered; }
  void count_stale() noexcept { ++counters_.stale; }
  void count_faulted() noexcept { ++counters_.faulted; }
  const ChannelCounters& counters() const noexcept { return counters_; }

 private:
  core::ChannelSpec spec_;
  std::uint64_t seed_;
  std::vector<std::uint8_t> bad_;  // Gilbert–Elliott state per link
  ChannelCounters counters_;
};

}  // namespace platoon::rt
