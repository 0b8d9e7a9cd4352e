#pragma once
// Internal to io: the scenario schema, written once. V is the Writer (yaml_writer.hpp) or
// the Reader (yaml_reader.hpp); each offers field(key, ref), group(key, fn), list(key, vector,
// fn) and optional(key, ref, default), so reading, writing, unknown-key suggestions and `--set`
// paths cannot drift apart. docs/scenario-format.md documents every field.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "platoon/core/controller_family.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/scenario.hpp"
#include "platoon/core/trigger_policy.hpp"

namespace platoon::io {

// Whether a scenario uses a block: a block of its controller family, its plant or its policy.
inline bool block_in_use(const core::Scenario& s, const core::ParameterBlock* b) {
  const auto has = [&](const auto* plugin) {
    if (plugin == nullptr) return false;
    const auto blocks = plugin->parameter_blocks();
    return std::any_of(blocks.begin(), blocks.end(), [&](const auto& x) { return &x == b; });
  };
  return has(core::controller_families().find(s.controller.family)) ||
         has(core::plant_models().find(s.plant.kind)) ||
         has(core::trigger_policies().find(s.trigger.policy));
}

// The parameters the registered plug-ins declare in one section of the file
// (core/parameters.hpp): the keys directly in the section, then each group of keys, in
// registry order. Every declared key is optional; an absent one reads as its default. Written
// are the blocks the scenario uses and those it changed: a file written by a command with more
// plug-ins linked in still reads where they are not (unless it sets their values).
// One declared value (a plug-in's parameter, a fault entry's field) by its kind: a pair, an
// integer (read as an int, so "2.5" is refused by name), or a number. `required`: a field the
// file must give; otherwise absent reads as the declared default.
template <class V>
void visit_value(V& v, const core::Parameter& p, std::array<double, 2>& slot, bool required) {
  const std::string name(p.key);
  const char* key = name.c_str();
  const bool whole =
      std::isfinite(slot[0]) && std::fabs(slot[0]) < 1e9 && slot[0] == std::floor(slot[0]);
  const auto visit = [&](auto& value, const auto& fallback) {
    if (required)
      v.field(key, value);
    else
      v.optional(key, value, fallback);
  };
  if (p.kind == core::ParameterKind::pair) {
    visit(slot, p.default_value);
  } else if (p.kind == core::ParameterKind::integer && (whole || !V::writing)) {
    int n = whole ? static_cast<int>(slot[0]) : 0;
    visit(n, static_cast<int>(p.default_value[0]));
    slot[0] = n;
  } else {  // a number (or an integer set to a fraction in code: written as is)
    visit(slot[0], p.default_value[0]);
  }
}

template <class V>
void visit_parameters(V& v, core::Scenario& s, std::string_view section) {
  if constexpr (requires { V::collects_generic_paths; }) {
    return;  // the schema's own fields only (check_parameter_declarations)
  } else {
    const auto& all = core::declared_parameters();
    const auto one = [&](const core::DeclaredParameter& d) {
      if (d.parameter->kind != core::ParameterKind::matrix) {
        visit_value(v, *d.parameter, s.parameters.slot(d), /*required=*/false);
        return;
      }
      core::Matrix& m = s.parameters.matrix_slot(d);
      const std::string key(d.parameter->key);
      if (!V::writing || !m.empty()) v.optional(key.c_str(), m, core::Matrix{});
    };
    const auto written = [&](const core::ParameterBlock* b) {
      if (!V::writing || block_in_use(s, b)) return true;
      for (const core::DeclaredParameter& d : all)
        if (d.block == b && !s.parameters.is_default(d)) return true;
      return false;
    };
    for (const core::DeclaredParameter& d : all)
      if (d.block->section == section && d.block->group.empty() && written(d.block)) one(d);
    const core::ParameterBlock* last = nullptr;
    for (const core::DeclaredParameter& d : all) {
      if (d.block->section != section || d.block->group.empty() || d.block == last) continue;
      last = d.block;
      if (!written(last)) continue;
      const std::string group(d.block->group);
      v.optional_group(group.c_str(), [&] {
        for (const core::DeclaredParameter& e : all)
          if (e.block == last) one(e);
      });
    }
  }
}

template <class V>
void visit_reference(V& v, core::ReferenceAxisSpec& r) {
  v.field("p0", r.p0);
  v.field("v0", r.v0);
  v.list("segments", r.segments, [&](core::SpeedSegment& s) {
    v.field("kind", s.kind);
    v.field("duration", s.duration);
    if (s.kind == core::SpeedSegment::Kind::quintic || s.kind == core::SpeedSegment::Kind::ramp ||
        V::writing == false)
      v.optional("v_end", s.v_end, s.v_end);
    if (s.kind == core::SpeedSegment::Kind::sine || V::writing == false) {
      v.optional("amplitude", s.amplitude, s.amplitude);
      v.optional("omega", s.omega, s.omega);
    }
  });
}

template <class V>
void visit_scenario(V& v, core::Scenario& s) {
  v.field("name", s.name);
  v.field("duration", s.duration);
  v.field("seed", s.seed);
  v.group("reference", [&] {
    v.group("x", [&] { visit_reference(v, s.reference_x); });
    v.group("y", [&] { visit_reference(v, s.reference_y); });
  });
  v.list("vehicles", s.vehicles, [&](core::VehicleSpec& x) {
    v.field("mass", x.mass);
    v.optional("mass_actuator", x.mass_actuator, x.mass);
    v.field("c_r", x.c_r);
    v.field("cda", x.cda);
    v.field("p0", x.p0);
    v.field("v0", x.v0);
    v.field("p_hat0", x.p_hat0);
    v.field("v_hat0", x.v_hat0);
    v.field("delta", x.delta);
  });
  v.group("topology", [&] {
    v.field("kind", s.topology.kind);
    v.list("edges", s.topology.edges, [&](core::Edge& e) {
      v.field("from", e.from);
      v.field("to", e.to);
    });
    v.group("random", [&] {
      v.field("extra_edge_probability", s.topology.random.extra_edge_probability);
      v.field("pin_probability", s.topology.random.pin_probability);
      v.field("seed", s.topology.random.seed);
    });
  });
  v.group("plant", [&] {
    v.optional("kind", s.plant.kind, std::string("point-mass"));
    visit_parameters(v, s, "plant");
    v.field("g", s.plant.g);
    v.field("rho", s.plant.rho);
    v.field("k_y", s.plant.k_y);
    v.group("disturbance", [&] {
      auto& d = s.plant.disturbance;
      v.field("ax1", d.ax1);
      v.field("wx1", d.wx1);
      v.field("ax2", d.ax2);
      v.field("wx2", d.wx2);
      v.field("ay", d.ay);
      v.field("wy", d.wy);
      v.field("phase_step", d.phase_step);
    });
    v.field("saturate", s.plant.saturate);
    v.field("u_max", s.plant.u_max);
    v.optional("rate_limit", s.plant.rate_limit, false);
    v.optional("du_max", s.plant.du_max, core::Vec2{50.0, 50.0});
  });
  v.group("measurement", [&] {
    v.field("T", s.measurement.T);
    v.field("zeta_bar", s.measurement.zeta_bar);
  });
  v.group("observer", [&] {
    visit_parameters(v, s, "observer");
    v.optional("innovation", s.observer.innovation, core::Innovation::own);
  });
  v.group("controller", [&] {
    auto& c = s.controller;
    v.optional("family", c.family, std::string("paper"));
    v.field("udot_step", c.udot_step);
    visit_parameters(v, s, "controller");
  });
  v.group("trigger", [&] {
    auto& t = s.trigger;
    v.field("policy", t.policy);
    v.field("timing", t.timing);
    v.field("s_sigma", t.s_sigma);
    v.field("s_D", t.s_D);
    v.field("s_Lambda", t.s_Lambda);
    v.field("T_max", t.T_max);
    v.field("T_p", t.T_p);
    visit_parameters(v, s, "trigger");
  });
  v.group("channel", [&] {
    auto& c = s.channel;
    v.field("delay", c.delay);
    v.field("jitter", c.jitter);
    v.field("loss", c.loss);
    v.field("loss_probability", c.loss_probability);
    v.field("p_good_to_bad", c.p_good_to_bad);
    v.field("p_bad_to_good", c.p_bad_to_good);
    v.field("loss_good", c.loss_good);
    v.field("loss_bad", c.loss_bad);
  });
  v.group("integrator", [&] {
    auto& i = s.integrator;
    v.field("kind", i.kind);
    v.field("h_max", i.h_max);
    v.field("method", i.method);
    v.field("rtol", i.rtol);
    v.field("atol", i.atol);
  });
  v.group("metrics", [&] {
    auto& m = s.metrics;
    v.optional("t_settle", m.t_settle, std::optional<double>{});  // written when set
    v.optional("settle_fraction", m.settle_fraction, 0.3);
    v.field("record_interval", m.record_interval);
    v.field("spacing_uub", m.spacing_uub);
    v.field("lateral_uub", m.lateral_uub);
    v.field("min_distance", m.min_distance);
    v.optional("divergence_bound", m.divergence_bound, 1000.0);
    if (!V::writing || !m.bounds.empty())  // written when there are any
      v.optional_list("bounds", m.bounds, [&](core::OutputBound& b) {
        v.field("name", b.name);
        v.list("terms", b.terms, [&](core::OutputTerm& t) {
          v.field("signal", t.signal);
          v.field("vehicle", t.vehicle);
          v.optional("gain", t.gain, 1.0);
        });
        v.optional("lo", b.lo, -core::kInfinity);
        v.optional("hi", b.hi, core::kInfinity);
        v.optional("start", b.start, 0.0);
        v.optional("end", b.end, core::kInfinity);
      });
  });
  // Each registered fault model's list (core/fault_model.hpp): entries of its declared fields,
  // then the window [start, end). Written are the lists with entries: a file written by a
  // command with more fault models linked in still reads where they are not.
  v.optional_group("faults", [&] {
    for (const core::FaultModel* m : core::fault_models().all()) {
      if (V::writing && s.faults.list(m->name()).empty()) continue;
      const std::string key(m->name());
      const std::span<const core::FaultField> fields = m->fields();
      v.optional_list(key.c_str(), s.faults.list(m->name()), [&](core::FaultEntry& e) {
        for (std::size_t k = 0; k < fields.size(); ++k)
          visit_value(v, fields[k].parameter, e.values[k], /*required=*/true);
        v.field("start", e.start);
        v.field("end", e.end);
      });
    }
  });
}

}  // namespace platoon::io
