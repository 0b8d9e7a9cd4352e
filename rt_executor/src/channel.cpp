#include "platoon/rt_executor/channel.hpp"

#include <cmath>

#include "platoon/core/noise.hpp"

namespace platoon::rt {

Channel::Channel(const core::ChannelSpec& spec, std::uint64_t seed, std::size_t links)
    : spec_(spec), seed_(seed), bad_(links, 0) {}

Transmission Channel::transmit(std::size_t link, std::uint64_t seq) noexcept {
  using core::counter_hash;
  using core::Stream;
  using core::unit_uniform;
  ++counters_.sent;
  auto draw = [&](std::uint64_t what) {
    return unit_uniform(counter_hash(seed_, Stream::channel, link, seq, what));
  };
  bool lost = false;
  switch (spec_.loss) {
    case core::LossModel::none:
      break;
    case core::LossModel::bernoulli:
      lost = draw(0) < spec_.loss_probability;
      break;
    case core::LossModel::gilbert_elliott: {
      std::uint8_t& bad = bad_[link];
      if (bad ? draw(1) < spec_.p_bad_to_good : draw(1) < spec_.p_good_to_bad) bad = !bad;
      lost = draw(0) < (bad ? spec_.loss_bad : spec_.loss_good);
      break;
    }
  }
  if (lost) {
    ++counters_.dropped;
    return {true, 0};
  }
  double d = spec_.delay;
  if (spec_.jitter > 0.0) d += spec_.jitter * draw(2);
  return {false, static_cast<std::int64_t>(std::llround(d * 1e9))};
}

}  // namespace platoon::rt
