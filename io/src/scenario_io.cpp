#include "platoon/io/scenario_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include "platoon/core/error.hpp"

namespace platoon::io {

using core::InputError;

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

namespace {

// Enumerations as the YAML spells them.
template <class E>
struct EnumNames;
template <>
struct EnumNames<core::TriggerPolicy> {
  static constexpr std::pair<core::TriggerPolicy, const char*> values[] = {
      {core::TriggerPolicy::self, "self"},
      {core::TriggerPolicy::periodic, "periodic"},
      {core::TriggerPolicy::event, "event"},
      {core::TriggerPolicy::self_guard, "self+guard"}};
};
template <>
struct EnumNames<core::TriggerTiming> {
  static constexpr std::pair<core::TriggerTiming, const char*> values[] = {
      {core::TriggerTiming::continuous, "continuous"}, {core::TriggerTiming::sampled, "sampled"}};
};
template <>
struct EnumNames<core::TopologyKind> {
  static constexpr std::pair<core::TopologyKind, const char*> values[] = {
      {core::TopologyKind::predecessor, "predecessor"},
      {core::TopologyKind::leader_predecessor, "leader-predecessor"},
      {core::TopologyKind::bidirectional, "bidirectional"},
      {core::TopologyKind::explicit_edges, "explicit"},
      {core::TopologyKind::random, "random"}};
};
template <>
struct EnumNames<core::LossModel> {
  static constexpr std::pair<core::LossModel, const char*> values[] = {
      {core::LossModel::none, "none"},
      {core::LossModel::bernoulli, "bernoulli"},
      {core::LossModel::gilbert_elliott, "gilbert-elliott"}};
};
template <>
struct EnumNames<core::IntegratorKind> {
  static constexpr std::pair<core::IntegratorKind, const char*> values[] = {
      {core::IntegratorKind::rk4, "rk4"}, {core::IntegratorKind::cvode, "cvode"}};
};
template <>
struct EnumNames<core::CvodeMethod> {
  static constexpr std::pair<core::CvodeMethod, const char*> values[] = {
      {core::CvodeMethod::adams, "adams"}, {core::CvodeMethod::bdf, "bdf"}};
};
template <>
struct EnumNames<core::SpeedSegment::Kind> {
  static constexpr std::pair<core::SpeedSegment::Kind, const char*> values[] = {
      {core::SpeedSegment::Kind::hold, "hold"}, {core::SpeedSegment::Kind::quintic, "quintic"}};
};

template <class E>
concept Enum = requires {
  EnumNames<E>::values;
};

// The schema, once. V is Writer or Reader; each offers field(key, ref), group(key, fn),
// list(key, vector, fn) and optional(key, ref, default).
template <class V>
void visit_reference(V& v, core::ReferenceAxisSpec& r) {
  v.field("p0", r.p0);
  v.field("v0", r.v0);
  v.list("segments", r.segments, [&](core::SpeedSegment& s) {
    v.field("kind", s.kind);
    v.field("duration", s.duration);
    if (s.kind == core::SpeedSegment::Kind::quintic || V::writing == false)
      v.optional("v_end", s.v_end, s.v_end);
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
  });
  v.group("measurement", [&] {
    v.field("T", s.measurement.T);
    v.field("zeta_bar", s.measurement.zeta_bar);
  });
  v.group("observer", [&] {
    v.field("L1", s.observer.L1);
    v.field("L2", s.observer.L2);
  });
  v.group("controller", [&] {
    auto& c = s.controller;
    v.field("K1", c.K1);
    v.field("K2", c.K2);
    v.field("C1", c.C1);
    v.field("C2", c.C2);
    v.field("Gamma", c.Gamma);
    v.field("sigma_W", c.sigma_W);
    v.field("gamma_Theta", c.gamma_Theta);
    v.field("sigma_Theta", c.sigma_Theta);
    v.field("epsilon", c.epsilon);
    v.field("udot_step", c.udot_step);
    v.group("rbf", [&] {
      v.field("count", c.rbf.count);
      v.field("lo", c.rbf.lo);
      v.field("hi", c.rbf.hi);
      v.field("width", c.rbf.width);
    });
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
    v.field("t_settle", m.t_settle);
    v.field("record_interval", m.record_interval);
    v.field("spacing_uub", m.spacing_uub);
    v.field("lateral_uub", m.lateral_uub);
    v.field("min_distance", m.min_distance);
  });
}

// ------------------------------------------------------------------ Writer
struct Writer {
  static constexpr bool writing = true;
  // The shortest text that reads back as the same double (0.2, not 0.20000000000000001).
  static std::string shortest(double v) {
    if (std::isnan(v)) return ".nan";
    if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
    return fmt::format("{}", v);
  }
  std::vector<YAML::Node> stack{YAML::Node(YAML::NodeType::Map)};
  YAML::Node& top() { return stack.back(); }

  template <class T>
  void field(const char* key, T& value) {
    if constexpr (Enum<T>) {
      for (auto [e, n] : EnumNames<T>::values)
        if (e == value) top()[key] = n;
    } else if constexpr (std::is_same_v<T, core::Vec2>) {
      YAML::Node seq(YAML::NodeType::Sequence);
      seq.SetStyle(YAML::EmitterStyle::Flow);
      seq.push_back(shortest(value[0]));
      seq.push_back(shortest(value[1]));
      top()[key] = seq;
    } else if constexpr (std::is_floating_point_v<T>) {
      top()[key] = shortest(value);
    } else {
      top()[key] = value;
    }
  }
  template <class T>
  void optional(const char* key, T& value, const T&) {
    field(key, value);
  }
  template <class F>
  void group(const char* key, F&& fn) {
    stack.emplace_back(YAML::NodeType::Map);
    fn();
    YAML::Node n = stack.back();
    stack.pop_back();
    top()[key] = n;
  }
  template <class T, class F>
  void list(const char* key, std::vector<T>& items, F&& fn) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (T& item : items) {
      stack.emplace_back(YAML::NodeType::Map);
      fn(item);
      YAML::Node n = stack.back();
      n.SetStyle(YAML::EmitterStyle::Flow);
      stack.pop_back();
      seq.push_back(n);
    }
    top()[key] = seq;
  }
};

// ------------------------------------------------------------------ Reader
struct Reader {
  static constexpr bool writing = false;
  struct Frame {
    YAML::Node node;
    std::string path;
    std::vector<std::string> known;
  };
  std::vector<Frame> stack;

  explicit Reader(const YAML::Node& root) { stack.push_back({root, "", {}}); }
  Frame& top() { return stack.back(); }
  std::string path_of(const std::string& key) const {
    return stack.back().path.empty() ? key : stack.back().path + "." + key;
  }

  static std::string shown(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a mapping";
    return "nothing";
  }

  template <class T>
  void convert(const YAML::Node& n, const std::string& path, T& out) {
    if constexpr (Enum<T>) {
      std::string allowed;
      if (n.IsScalar())
        for (auto [e, name] : EnumNames<T>::values)
          if (n.Scalar() == name) {
            out = e;
            return;
          }
      for (auto [e, name] : EnumNames<T>::values)
        allowed += (allowed.empty() ? "" : ", ") + std::string(name);
      throw InputError(path, "must be one of " + allowed + ", got " + shown(n));
    } else if constexpr (std::is_same_v<T, core::Vec2>) {
      if (!n.IsSequence() || n.size() != 2)
        throw InputError(path, "expected a list of 2 numbers [x, y], got " + shown(n));
      convert(n[0], path + "[0]", out[0]);
      convert(n[1], path + "[1]", out[1]);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!n.IsScalar()) throw InputError(path, "expected a string, got " + shown(n));
      out = n.Scalar();
    } else if constexpr (std::is_same_v<T, bool>) {
      bool b;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
        throw InputError(path, "expected true or false, got " + shown(n));
      out = b;
    } else if constexpr (std::is_integral_v<T>) {
      T v{};
      if (!n.IsScalar() || !YAML::convert<T>::decode(n, v))
        throw InputError(path, std::string("expected ") +
                                   (std::is_signed_v<T> ? "an integer" : "a non-negative integer") +
                                   ", got " + shown(n));
      out = v;
    } else {
      double v;
      if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
        throw InputError(path, "expected a number, got " + shown(n));
      out = v;
    }
  }

  YAML::Node lookup(const char* key, bool required) {
    top().known.emplace_back(key);
    if (!top().node.IsMap())
      throw InputError(top().path, "expected a mapping, got " + shown(top().node));
    YAML::Node n = top().node[key];
    if (!n && required) throw InputError(path_of(key), "missing field");
    return n;
  }
  template <class T>
  void field(const char* key, T& value) {
    convert(lookup(key, true), path_of(key), value);
  }
  template <class T>
  void optional(const char* key, T& value, const T& fallback) {
    YAML::Node n = lookup(key, false);
    if (n)
      convert(n, path_of(key), value);
    else
      value = fallback;
  }
  void finish_frame() {
    const Frame& f = top();
    if (!f.node.IsMap()) return;
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(f.known.begin(), f.known.end(), k) != f.known.end()) continue;
      std::string best;
      std::size_t best_d = 99;
      for (const auto& c : f.known) {
        const std::size_t d = edit_distance(k, c);
        if (d < best_d) best_d = d, best = c;
      }
      std::string hint =
          best_d <= std::max<std::size_t>(2, k.size() / 3) ? " (did you mean '" + best + "'?)" : "";
      std::string all;
      for (const auto& c : f.known) all += (all.empty() ? "" : ", ") + c;
      throw InputError(f.path.empty() ? k : f.path + "." + k,
                       "unknown field" + hint + "; known fields here: " + all);
    }
  }
  template <class F>
  void group(const char* key, F&& fn) {
    YAML::Node n = lookup(key, true);
    if (!n.IsMap()) throw InputError(path_of(key), "expected a mapping, got " + shown(n));
    stack.push_back({n, path_of(key), {}});
    fn();
    finish_frame();
    stack.pop_back();
  }
  template <class T, class F>
  void list(const char* key, std::vector<T>& items, F&& fn) {
    YAML::Node n = lookup(key, true);
    if (!n.IsSequence()) throw InputError(path_of(key), "expected a list, got " + shown(n));
    items.assign(n.size(), T{});
    for (std::size_t i = 0; i < n.size(); ++i) {
      stack.push_back({n[i], path_of(key) + "[" + std::to_string(i) + "]", {}});
      if (!n[i].IsMap()) throw InputError(top().path, "expected a mapping, got " + shown(n[i]));
      fn(items[i]);
      finish_frame();
      stack.pop_back();
    }
  }
};

YAML::Node to_node(core::Scenario s) {
  Writer w;
  visit_scenario(w, s);
  return w.stack.front();
}

// Maps merge key by key; anything else (scalars, lists) replaces.
YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string k = it->first.Scalar();
    out[k] = out[k] ? merge(out[k], it->second) : YAML::Clone(it->second);
  }
  return out;
}

// `a.b[2].c=value` or `a.b.2.c=value`: set one node in the tree.
void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "expected key.path=value, got '" + assignment + "'");
  std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::replace(path.begin(), path.end(), '[', '.');
  path.erase(std::remove(path.begin(), path.end(), ']'), path.end());
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');)
    if (!p.empty()) parts.push_back(p);
  YAML::Node value_node;
  try {
    value_node = YAML::Load(value);
  } catch (const YAML::Exception&) {
    value_node = YAML::Node(value);
  }
  if (value.empty()) value_node = YAML::Node("");
  std::function<void(YAML::Node, std::size_t, const std::string&)> set =
      [&](YAML::Node node, std::size_t k, const std::string& shown_path) {
        const std::string& key = parts[k];
        const std::string here = shown_path.empty() ? key : shown_path + "." + key;
        if (node.IsSequence()) {
          std::size_t idx = 0;
          try {
            idx = std::stoul(key);
          } catch (...) {
            throw InputError(shown_path, "is a list: index it with a number, got '" + key + "'");
          }
          if (idx >= node.size())
            throw InputError(shown_path, "index " + key + " out of range (the list has " +
                                             std::to_string(node.size()) + " entries)");
          if (k + 1 == parts.size())
            node[idx] = value_node;
          else
            set(node[idx], k + 1, shown_path + "[" + key + "]");
          return;
        }
        if (k + 1 == parts.size()) {
          node[key] = value_node;  // unknown keys are caught by the strict reader, with suggestions
          return;
        }
        if (!node[key]) node[key] = YAML::Node(YAML::NodeType::Map);
        set(node[key], k + 1, here);
      };
  if (parts.empty()) throw InputError("--set", "empty key in '" + assignment + "'");
  set(root, 0, "");
}

core::Scenario from_node(const YAML::Node& n) {
  core::Scenario s;
  Reader r(n);
  visit_scenario(r, s);
  r.finish_frame();
  return s;
}

core::Scenario finish(YAML::Node merged, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_override(merged, o);
  core::Scenario s = from_node(merged);
  core::validate(s);
  return s;
}

}  // namespace

std::string to_yaml_string(const core::Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << to_node(s);
  return std::string(out.c_str()) + "\n";
}

core::Scenario parse_scenario(const std::string& text, const std::string& origin,
                              const std::vector<std::string>& overrides) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(
        origin + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
        "malformed YAML: " + e.msg);
  }
  if (doc.IsNull()) doc = YAML::Node(YAML::NodeType::Map);
  if (!doc.IsMap())
    throw InputError(origin, "a scenario file must be a YAML mapping at the top level");
  std::string base = "linear";
  if (doc["base"]) {
    if (!doc["base"].IsScalar())
      throw InputError("base", "expected the name of a built-in scenario");
    base = doc["base"].Scalar();
    doc.remove("base");
  }
  return finish(merge(to_node(core::builtin_scenario(base)), doc), overrides);
}

core::Scenario load_scenario(const std::string& name_or_path,
                             const std::vector<std::string>& overrides) {
  const auto names = core::builtin_scenario_names();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end())
    return finish(to_node(core::builtin_scenario(name_or_path)), overrides);
  std::ifstream in(name_or_path, std::ios::binary);
  if (!in) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    throw InputError("scenario", "cannot open file '" + name_or_path +
                                     "' (and it is not a built-in scenario: " + all + ")");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), name_or_path, overrides);
}

}  // namespace platoon::io
