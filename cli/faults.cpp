// `platoon faults`: the registered fault models (core/fault_model.hpp) with their fields, as
// text, as the table of docs/scenario-format.md (--markdown) or as JSON (--json: what
// scripts/robustness.py builds its fault matrix from).
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/core/names.hpp"

namespace platoon::cli {

namespace {

std::string field_text(const core::FaultField& f) {
  const core::Parameter& p = f.parameter;
  std::string text = fmt::format("`{}`", p.key);
  if (f.vehicle) return text + " (a vehicle id)";
  const std::string range =
      fmt::format("{}{}, {}{}", p.lo_open ? "(" : "[", core::number_text(p.lo),
                  core::number_text(p.hi), p.hi_open ? ")" : "]");
  std::string unit;  // appended: GCC 12's -Wrestrict misfires on " " + std::string
  if (!p.unit.empty()) (unit = " ") += p.unit;
  if (p.kind == core::ParameterKind::pair)
    return text + fmt::format(" [x, y]{}, each in {}", unit, range);
  return text + fmt::format(" in {}{}", range, unit);
}

std::string fields_text(const core::FaultModel& m) {
  std::string text;
  for (const core::FaultField& f : m.fields()) text += field_text(f) + ", ";
  return text + "`start`, `end`";
}

const char* kind_name(core::ParameterKind k) {
  switch (k) {
    case core::ParameterKind::integer:
      return "integer";
    case core::ParameterKind::pair:
      return "pair";
    default:
      return "number";
  }
}

}  // namespace

int cmd_faults(FaultsFormat format) {
  const std::vector<const core::FaultModel*> models = core::fault_models().all();
  if (format == FaultsFormat::markdown) {
    std::cout << "| list | entry fields | effect |\n|---|---|---|\n";
    for (const core::FaultModel* m : models)
      std::cout << fmt::format("| `{}` | {} | {} |\n", m->name(), fields_text(*m), m->summary());
    return 0;
  }
  if (format == FaultsFormat::json) {
    nlohmann::json out = nlohmann::json::array();
    for (const core::FaultModel* m : models) {
      nlohmann::json fields = nlohmann::json::array(), cells = nlohmann::json::array();
      for (const core::FaultField& f : m->fields()) {
        const core::Parameter& p = f.parameter;
        fields.push_back({{"key", p.key},
                          {"kind", f.vehicle ? "vehicle" : kind_name(p.kind)},
                          {"lo", p.lo},
                          {"hi", p.hi},
                          {"unit", p.unit},
                          {"meaning", p.meaning}});
      }
      for (const core::RobustnessCell& c : m->robustness_cells())
        cells.push_back({{"group", c.group}, {"label", c.label}, {"set", c.set}});
      out.push_back({{"name", m->name()},
                     {"summary", m->summary()},
                     {"fields", fields},
                     {"robustness_cells", cells}});
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const core::FaultModel* m : models)
    std::cout << fmt::format("faults.{}: {}\n  fields: {}\n", m->name(), m->summary(),
                             fields_text(*m));
  return 0;
}

}  // namespace platoon::cli
