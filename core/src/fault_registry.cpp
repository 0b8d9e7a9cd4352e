#include "faults/builtin.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/core/scenario.hpp"

#include <stdexcept>

namespace platoon::core {

Registry<FaultModel>& fault_models() {
#define PLATOON_ADD_FAULT(n) r.add(make_##n##_fault());
  static Registry<FaultModel> registry(
      "fault model", [](Registry<FaultModel>& r) { PLATOON_BUILTIN_FAULTS(PLATOON_ADD_FAULT) });
#undef PLATOON_ADD_FAULT
  return registry;
}

std::size_t field_index(const FaultModel& m, std::string_view key) {
  const std::span<const FaultField> fields = m.fields();
  for (std::size_t k = 0; k < fields.size(); ++k)
    if (fields[k].parameter.key == key) return k;
  throw std::logic_error("fault model '" + std::string(m.name()) + "' has no field '" +
                         std::string(key) + "'");
}

FaultEntry& add_fault(Scenario& s, std::string_view model, std::initializer_list<FaultValue> values,
                      double start, double end) {
  const FaultModel* m = fault_models().find(model);
  if (m == nullptr)
    throw std::logic_error("no fault model '" + std::string(model) + "' is registered");
  FaultEntry e;
  const std::span<const FaultField> fields = m->fields();
  for (std::size_t k = 0; k < fields.size(); ++k) e.values[k] = fields[k].parameter.default_value;
  for (const FaultValue& v : values) e.values[field_index(*m, v.key)] = v.value;
  e.start = start;
  e.end = end;
  std::vector<FaultEntry>& list = s.faults.list(model);
  list.push_back(e);
  return list.back();
}

}  // namespace platoon::core
