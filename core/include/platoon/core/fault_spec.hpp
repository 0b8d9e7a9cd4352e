#pragma once
// A scenario's faults (`faults:` in a scenario file): for each registered fault model
// (fault_model.hpp) the list of its entries, `faults.<model>[k]`, each the values of the
// fields the model declares and a window [start, end) in seconds (`end` may be .inf). Plain
// values: the model gives them meaning.
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace platoon::core {

// Fields of one entry besides its window, at most.
inline constexpr std::size_t kMaxFaultFields = 8;

struct FaultEntry {
  // Field k's value (FaultModel::fields()[k]): a pair's [x, y], a number's or a vehicle id's
  // in [0].
  std::array<std::array<double, 2>, kMaxFaultFields> values{};
  double start = 0.0, end = 0.0;  // s

  double number(std::size_t field) const noexcept { return values[field][0]; }
  // A vehicle id; 0 (no vehicle) for a value that is not a whole number an int holds
  // (validation refuses those, but a model's own checks may see them first).
  int vehicle(std::size_t field) const noexcept {
    const double v = values[field][0];
    return v >= -2147483648.0 && v <= 2147483647.0 && v == std::floor(v) ? static_cast<int>(v) : 0;
  }
  const std::array<double, 2>& pair(std::size_t field) const noexcept { return values[field]; }
  bool operator==(const FaultEntry&) const = default;
};

class FaultSpec {
 public:
  // The entries of model `name`: `faults.<name>` (created empty).
  std::vector<FaultEntry>& list(std::string_view name);
  // The entries of model `name`, empty when it has none.
  const std::vector<FaultEntry>& list(std::string_view name) const;
  bool empty() const noexcept;
  // Two specs are equal when every model has equal entries (an empty list equals an absent one).
  bool operator==(const FaultSpec& o) const;

 private:
  std::map<std::string, std::vector<FaultEntry>, std::less<>> lists_;
};

}  // namespace platoon::core
