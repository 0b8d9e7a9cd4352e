// faults.link_outages: packets sent on one link of the topology in the window are lost
// (docs/model.md §5).
#include <algorithm>

#include "builtin.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {
namespace {

constexpr FaultField kFields[] = {
    {{"from", ParameterKind::integer, {1}, 1, kMaxVehicles, false, false, "", "the sender"}, true},
    {{"to", ParameterKind::integer, {2}, 1, kMaxVehicles, false, false, "", "the receiver"}, true},
};
constexpr RobustnessCell kCells[] = {
    {"link", "AV1 → AV2 link out for 5 s (from 20 s)",
     "faults.link_outages=[{from: 1, to: 2, start: 20, end: 25}]"},
};

class LinkDown final : public ChannelFault {
 public:
  LinkDown(int from, int to, TickWindow w) : from_(from), to_(to), window_(w) {}
  bool blocks_send(int sender, int receiver, std::int64_t tick) const noexcept override {
    return sender == from_ && receiver == to_ && window_.open(tick);
  }

 private:
  int from_, to_;
  TickWindow window_;
};

class LinkOutages final : public FaultModel {
 public:
  std::string_view name() const noexcept override { return "link_outages"; }
  std::string_view summary() const noexcept override {
    return "packets sent on from → to (a link of the topology) in the window are lost (counted "
           "as `lost_to_faults` in summary.json `channel`)";
  }
  std::span<const FaultField> fields() const noexcept override { return kFields; }
  std::span<const RobustnessCell> robustness_cells() const noexcept override { return kCells; }
  std::vector<std::string> validation_errors(const FaultEntry& e, const std::string& path,
                                             const Scenario&, const Topology* t) const override {
    if (t == nullptr) return {};
    const Edge link{e.vehicle(0), e.vehicle(1)};
    if (std::find(t->edges().begin(), t->edges().end(), link) != t->edges().end()) return {};
    return {path + ": AV" + std::to_string(link.from) + " -> AV" + std::to_string(link.to) +
            " is not a link of the topology"};
  }
  std::optional<std::vector<Edge>> links_taken_down(const FaultEntry& e,
                                                    const Topology&) const override {
    return std::vector<Edge>{{e.vehicle(0), e.vehicle(1)}};
  }
  void install(const FaultEntry& e, std::size_t, FaultHooks& hooks) const override {
    hooks.add_channel(std::make_unique<LinkDown>(e.vehicle(0), e.vehicle(1), hooks.window(e)));
  }
};

}  // namespace

std::unique_ptr<FaultModel> make_link_outages_fault() {
  return std::make_unique<LinkOutages>();
}

}  // namespace platoon::core
