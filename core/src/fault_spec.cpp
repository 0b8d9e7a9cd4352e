#include "platoon/core/fault_spec.hpp"

#include <algorithm>

namespace platoon::core {

std::vector<FaultEntry>& FaultSpec::list(std::string_view name) {
  const auto it = lists_.find(name);
  if (it != lists_.end()) return it->second;
  return lists_.emplace(std::string(name), std::vector<FaultEntry>{}).first->second;
}

const std::vector<FaultEntry>& FaultSpec::list(std::string_view name) const {
  static const std::vector<FaultEntry> none;
  const auto it = lists_.find(name);
  return it == lists_.end() ? none : it->second;
}

bool FaultSpec::empty() const noexcept {
  return std::all_of(lists_.begin(), lists_.end(), [](const auto& l) { return l.second.empty(); });
}

bool FaultSpec::operator==(const FaultSpec& o) const {
  const auto covered = [](const FaultSpec& a, const FaultSpec& b) {
    return std::all_of(a.lists_.begin(), a.lists_.end(),
                       [&](const auto& l) { return l.second == b.list(l.first); });
  };
  return covered(*this, o) && covered(o, *this);
}

}  // namespace platoon::core
