#include <gtest/gtest.h>

#include "platoon/rt_executor/channel.hpp"

using namespace platoon;

// Bernoulli(0.2) over 10^5 independent packets: the dropped fraction has standard deviation
// sqrt(0.2·0.8/10^5) ≈ 0.13 %, so [19 %, 21 %] is a ±7.9σ band.
TEST(Channel, BernoulliLossRate) {
  core::ChannelSpec spec;
  spec.loss = core::LossModel::bernoulli;
  spec.loss_probability = 0.2;
  rt::Channel ch(spec, 1, 1);
  for (std::uint64_t s = 1; s <= 100000; ++s) ch.transmit(0, s);
  const double frac = static_cast<double>(ch.counters().dropped) / 1e5;
  EXPECT_GE(frac, 0.19);
  EXPECT_LE(frac, 0.21);
  EXPECT_EQ(ch.counters().sent, 100000u);
}

// The fate of (link, seq) is a pure function of its key: other links' traffic cannot change it.
TEST(Channel, KeyedByLinkAndSequence) {
  core::ChannelSpec spec;
  spec.loss = core::LossModel::bernoulli;
  spec.loss_probability = 0.5;
  spec.jitter = 0.01;
  rt::Channel a(spec, 3, 2), b(spec, 3, 2);
  for (std::uint64_t s = 1; s <= 1000; ++s) b.transmit(1, s);
  for (std::uint64_t s = 1; s <= 1000; ++s) {
    const auto x = a.transmit(0, s), y = b.transmit(0, s);
    ASSERT_EQ(x.dropped, y.dropped);
    ASSERT_EQ(x.delay_ticks, y.delay_ticks);
  }
}

// Constant delay + uniform jitter: every delay within [d, d + j] (ns ticks).
TEST(Channel, DelayWithJitter) {
  core::ChannelSpec spec;
  spec.delay = 0.002;
  spec.jitter = 0.001;
  rt::Channel ch(spec, 1, 1);
  for (std::uint64_t s = 1; s <= 10000; ++s) {
    const auto t = ch.transmit(0, s);
    ASSERT_FALSE(t.dropped);
    ASSERT_GE(t.delay_ticks, 2000000);
    ASSERT_LE(t.delay_ticks, 3000000);
  }
}

// Gilbert–Elliott with loss only in the bad state: the long-run loss equals the stationary
// probability of the bad state, p_gb/(p_gb + p_bg) = 0.05/0.25 = 20 %, and losses come in bursts
// of mean length 1/p_bg = 5.
TEST(Channel, GilbertElliottBursts) {
  core::ChannelSpec spec;
  spec.loss = core::LossModel::gilbert_elliott;
  spec.p_good_to_bad = 0.05;
  spec.p_bad_to_good = 0.2;
  spec.loss_good = 0.0;
  spec.loss_bad = 1.0;
  rt::Channel ch(spec, 9, 1);
  int bursts = 0;
  bool prev = false;
  for (std::uint64_t s = 1; s <= 200000; ++s) {
    const bool d = ch.transmit(0, s).dropped;
    if (d && !prev) ++bursts;
    prev = d;
  }
  const double frac = static_cast<double>(ch.counters().dropped) / 2e5;
  EXPECT_NEAR(frac, 0.2, 0.02);
  EXPECT_NEAR(static_cast<double>(ch.counters().dropped) / bursts, 5.0, 0.5);
}
