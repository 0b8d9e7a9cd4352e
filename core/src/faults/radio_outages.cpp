// faults.radio_outages: a vehicle neither sends nor receives in the window (docs/model.md §5).
#include "builtin.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {
namespace {

constexpr FaultField kFields[] = {
    {{"vehicle", ParameterKind::integer, {1}, 1, kMaxVehicles, false, false, "", "whose radio"},
     true},
};
constexpr RobustnessCell kCells[] = {
    {"radio", "AV2's radio out for 1 s (from 20 s)",
     "faults.radio_outages=[{vehicle: 2, start: 20, end: 21}]"},
    {"radio", "AV2's radio out for 2 s (from 20 s)",
     "faults.radio_outages=[{vehicle: 2, start: 20, end: 22}]"},
    {"radio", "AV2's radio out for 5 s (from 20 s)",
     "faults.radio_outages=[{vehicle: 2, start: 20, end: 25}]"},
    {"radio", "AV2's radio out for 10 s (from 20 s)",
     "faults.radio_outages=[{vehicle: 2, start: 20, end: 30}]"},
    {"radio", "AV2's radio dies at 20 s",
     "faults.radio_outages=[{vehicle: 2, start: 20, end: .inf}]"},
};

class RadioDown final : public ChannelFault {
 public:
  RadioDown(int vehicle, TickWindow w) : vehicle_(vehicle), window_(w) {}
  bool blocks_send(int sender, int receiver, std::int64_t tick) const noexcept override {
    return (sender == vehicle_ || receiver == vehicle_) && window_.open(tick);
  }
  // A delayed packet reaching a receiver whose radio is out.
  bool blocks_arrival(int, int receiver, std::int64_t tick) const noexcept override {
    return receiver == vehicle_ && window_.open(tick);
  }

 private:
  int vehicle_;
  TickWindow window_;
};

class RadioOutages final : public FaultModel {
 public:
  std::string_view name() const noexcept override { return "radio_outages"; }
  std::string_view summary() const noexcept override {
    return "the vehicle neither sends nor receives (a delayed packet arriving in the window is "
           "lost too); `end: .inf`: its radio dies";
  }
  std::span<const FaultField> fields() const noexcept override { return kFields; }
  std::span<const RobustnessCell> robustness_cells() const noexcept override { return kCells; }
  // Every link into and out of the vehicle (a delayed packet's arrival is moot: the
  // certifier's loop has no delay).
  std::optional<std::vector<Edge>> links_taken_down(const FaultEntry& e,
                                                    const Topology& t) const override {
    std::vector<Edge> down;
    for (const Edge& edge : t.edges())
      if (edge.from == e.vehicle(0) || edge.to == e.vehicle(0)) down.push_back(edge);
    return down;
  }
  void install(const FaultEntry& e, std::size_t, FaultHooks& hooks) const override {
    hooks.add_channel(std::make_unique<RadioDown>(e.vehicle(0), hooks.window(e)));
  }
};

}  // namespace

std::unique_ptr<FaultModel> make_radio_outages_fault() {
  return std::make_unique<RadioOutages>();
}

}  // namespace platoon::core
