// Fault models (scenario `faults`): each test's expected effect is obvious from the window.
#include <gtest/gtest.h>

#include <cmath>

#include "platoon/core/error.hpp"
#include "platoon/core/trigger_policy.hpp"
#include "platoon/rt_executor/executor.hpp"

using namespace platoon;

namespace {

// `linear` for 4 s under `periodic` (a broadcast every 1 ms from every vehicle, predecessor
// chain AV1 → AV2 → AV3 → AV4), noise-free.
core::Scenario base() {
  core::Scenario s = core::linear_scenario();
  s.duration = 4.0;
  s.metrics.t_settle = 1.0;
  s.trigger.policy = "periodic";
  return s;
}

// Arrival times of kept packets per receiver, and AV2's held measurement at every sample.
struct Watch final : rt::Sink {
  std::vector<double> at[5];
  std::vector<std::pair<double, double>> meas2;  // (t, p̃_x of AV2)
  bool wants_samples() const override { return true; }
  void on_packet(int receiver, const core::Packet&, double t, bool kept) override {
    if (kept) at[receiver].push_back(t);
  }
  void on_sample(const rt::RunView& v) override {
    meas2.emplace_back(v.t, v.vehicles[1].held.p_meas[0]);
  }
  std::size_t count(int receiver, double lo, double hi) const {
    std::size_t n = 0;
    for (double t : at[receiver]) n += t >= lo - 1e-12 && t < hi - 1e-12;
    return n;
  }
};

}  // namespace

// AV2 → AV3 out during [2, 3): AV3 hears nothing from AV2 there, 1000 packets a second before
// and after; AV4 (listening to AV3) is untouched.
TEST(Faults, LinkOutageSilencesExactlyItsWindow) {
  core::Scenario s = base();
  s.faults.link_outages.push_back({2, 3, 2.0, 3.0});
  rt::Executor ex(s);
  Watch w;
  const rt::RunResult r = ex.run(w);
  EXPECT_EQ(w.count(3, 2.0, 3.0), 0u);
  EXPECT_EQ(w.count(3, 1.0, 2.0), 1000u);
  EXPECT_EQ(w.count(3, 3.0, 4.0), 1000u);
  EXPECT_EQ(w.count(4, 2.0, 3.0), 1000u);
  EXPECT_EQ(r.channel.faulted, 1000u);
}

// AV2's radio out during [2, 3): it neither sends (AV3 hears nothing) nor receives (AV1's
// packets do not reach it); a radio that dies at 3.5 (end .inf) stays silent to the end.
TEST(Faults, RadioOutageStopsSendingAndReceiving) {
  core::Scenario s = base();
  s.faults.radio_outages.push_back({2, 2.0, 3.0});
  s.faults.radio_outages.push_back({4, 3.5, INFINITY});
  rt::Executor ex(s);
  Watch w;
  ex.run(w);
  EXPECT_EQ(w.count(3, 2.0, 3.0), 0u);
  EXPECT_EQ(w.count(2, 2.0, 3.0), 0u);
  EXPECT_EQ(w.count(2, 3.0, 4.0), 1000u);
  EXPECT_EQ(w.count(4, 3.5, 4.0), 0u);
  EXPECT_EQ(w.count(4, 3.0, 3.5), 500u);
}

// AV2's sensor out during [2, 2.5): its held measurement is frozen at the 1.999 s sample for
// exactly that window and moves again at 2.5 s (the vehicle drives at ~12 m/s).
TEST(Faults, SensorDropoutFreezesTheMeasurement) {
  core::Scenario s = base();
  s.faults.sensor_dropouts.push_back({2, 2.0, 2.5});
  rt::Executor ex(s);
  Watch w;
  ex.run(w);
  double frozen = NAN;
  std::size_t in_window = 0;
  for (const auto& [t, m] : w.meas2) {
    if (std::fabs(t - 1.999) < 1e-9) frozen = m;
    if (t >= 2.0 - 1e-12 && t < 2.5 - 1e-12) {
      ++in_window;
      EXPECT_EQ(m, frozen) << "t = " << t;
    }
    if (std::fabs(t - 2.5) < 1e-9) {
      EXPECT_GT(m, frozen + 5.0);
    }
  }
  EXPECT_EQ(in_window, 500u);
}

// Every registered policy runs with an outage and loses exactly the packets it sent into it.
TEST(Faults, WorkWithEveryPolicy) {
  for (const auto* p : core::trigger_policies().all()) {
    core::Scenario s = base();
    s.trigger.policy = std::string(p->name());
    s.faults.link_outages.push_back({1, 2, 1.0, 2.0});
    rt::Executor ex(s);
    Watch w;
    const rt::RunResult r = ex.run(w);
    EXPECT_GT(r.channel.faulted, 0u) << p->name();
    EXPECT_EQ(w.count(2, 1.0, 2.0), 0u) << p->name();
    EXPECT_FALSE(r.divergence.has_value()) << p->name();
  }
}

// Bad windows, unknown vehicles and links that are not in the topology are named.
TEST(Faults, ValidationNamesTheBadField) {
  core::Scenario s = base();
  s.faults.link_outages.push_back({1, 3, 1.0, 2.0});  // not a link of the chain
  s.faults.radio_outages.push_back({9, 1.0, 2.0});    // no AV9
  s.faults.sensor_dropouts.push_back({2, 2.0, 1.0});  // ends before it starts
  const auto e = core::validation_errors(s);
  auto has = [&](const std::string& part) {
    for (const auto& m : e)
      if (m.find(part) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("faults.link_outages[0]: AV1 -> AV3 is not a link of the topology"));
  EXPECT_TRUE(has("faults.radio_outages[0].vehicle: must be a vehicle id in [1, 4], got 9"));
  EXPECT_TRUE(has("faults.sensor_dropouts[0].end: must be greater than start"));
}
