// A falsification spec (docs/falsify.md): read and validated like a sweep spec, every problem a
// core::InputError naming the field; and the scenario at a point of its search space.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "platoon/core/interrupt.hpp"
#include "platoon/core/names.hpp"
#include "platoon/core/output_bound.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/io/yaml_document.hpp"
#include "platoon/proofs_numeric/claim.hpp"
#include "platoon/sweep/falsify.hpp"
#include "spec_fields.hpp"

namespace platoon::sweep {

namespace {

using core::InputError;
using detail::finite;
using detail::only_known;
using detail::scalar;

int whole(const YAML::Node& n, const std::string& field, long long lo, long long hi) {
  const long long v = scalar<long long>(n, field, "a whole number");
  if (v < lo || v > hi)
    throw InputError(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                "], got " + std::to_string(v));
  return static_cast<int>(v);
}

LeaderProfile leader_profile(const YAML::Node& n, const core::Scenario& base) {
  if (!n.IsMap()) throw InputError("leader", "expected {axis, start, end, pieces, lo, hi}");
  only_known(n, "leader", {"axis", "start", "end", "pieces", "lo", "hi"});
  LeaderProfile l;
  l.enabled = true;
  if (n["axis"]) {
    const std::string a = scalar<std::string>(n["axis"], "leader.axis", "x or y");
    if (a != "x" && a != "y") throw InputError("leader.axis", "must be x or y, got '" + a + "'");
    l.axis = a == "x" ? 0 : 1;
  }
  l.start = n["start"] ? finite(n["start"], "leader.start") : 0.0;
  l.end = n["end"] ? finite(n["end"], "leader.end") : base.duration;
  if (!(l.start >= 0 && l.start < l.end && l.end <= base.duration))
    throw InputError("leader", "needs 0 <= start < end <= the base's duration (" +
                                   core::number_text(base.duration) + " s), got [" +
                                   core::number_text(l.start) + ", " + core::number_text(l.end) +
                                   "]");
  for (const char* f : {"pieces", "lo", "hi"})
    if (!n[f]) throw InputError(std::string("leader.") + f, "missing field");
  l.pieces = whole(n["pieces"], "leader.pieces", 1, 1000);
  l.lo = finite(n["lo"], "leader.lo");
  l.hi = finite(n["hi"], "leader.hi");
  if (!(l.lo < l.hi) || !std::isfinite(l.hi - l.lo))
    throw InputError("leader", "needs lo < hi [m/s^2] with a finite width, got [" +
                                   core::number_text(l.lo) + ", " + core::number_text(l.hi) + "]");
  return l;
}

LocalMethod local_method(const YAML::Node& n) {
  const std::string m = scalar<std::string>(n, "search.local", "a method name");
  for (const auto& [method, name] : {std::pair{LocalMethod::bobyqa, "bobyqa"},
                                     {LocalMethod::cobyla, "cobyla"},
                                     {LocalMethod::neldermead, "neldermead"},
                                     {LocalMethod::sbplx, "sbplx"}})
    if (m == name) return method;
  throw InputError("search.local",
                   "must be bobyqa, cobyla, neldermead or sbplx (NLopt's derivative-free local "
                   "methods), got '" +
                       m + "'");
}

}  // namespace

std::size_t FalsifySpec::dimension() const noexcept {
  return (leader.enabled ? static_cast<std::size_t>(leader.pieces) : 0) + vary.size() +
         2 * outages.size();
}

namespace {

// Coordinate d of `spec` as (block, index): 0 a leader's piece, 1 a field, 2 an outage's start,
// 3 its length.
std::pair<int, std::size_t> coordinate(const FalsifySpec& spec, std::size_t d) {
  const std::size_t p = spec.leader.enabled ? static_cast<std::size_t>(spec.leader.pieces) : 0;
  if (d < p) return {0, d};
  if (d < p + spec.vary.size()) return {1, d - p};
  const std::size_t o = d - p - spec.vary.size();
  if (o >= 2 * spec.outages.size()) throw std::out_of_range("FalsifySpec: no such coordinate");
  return {2 + static_cast<int>(o % 2), o / 2};
}

}  // namespace

double FalsifySpec::lower(std::size_t d) const {
  const auto [block, i] = coordinate(*this, d);
  return block == 0   ? leader.lo
         : block == 1 ? vary[i].lo
         : block == 2 ? outages[i].start_lo
                      : outages[i].length_lo;
}

double FalsifySpec::upper(std::size_t d) const {
  const auto [block, i] = coordinate(*this, d);
  return block == 0   ? leader.hi
         : block == 1 ? vary[i].hi
         : block == 2 ? outages[i].start_hi
                      : outages[i].length_hi;
}

std::string FalsifySpec::coordinate_name(std::size_t d) const {
  const auto [block, i] = coordinate(*this, d);
  if (block == 0) return std::string(leader.axis == 0 ? "a_x[" : "a_y[") + std::to_string(i) + "]";
  if (block == 1) return vary[i].key;
  return "outages[" + std::to_string(i) + (block == 2 ? "].start" : "].length");
}

int FalsifySpec::local_budget(int start) const {
  const int left = evaluations - global;
  return left / starts + (start < left % starts ? 1 : 0);
}

core::Scenario falsify_scenario(const FalsifySpec& spec, const std::vector<double>& x) {
  if (x.size() != spec.dimension())
    throw std::logic_error("falsify_scenario: a point of the wrong dimension");
  core::Scenario s = spec.base_scenario;
  std::size_t d = 0;
  if (spec.leader.enabled) {
    // The profile replaces the axis's segments: a hold to `start`, then one ramp per piece (a
    // constant acceleration), then the last speed holds.
    const LeaderProfile& l = spec.leader;
    core::ReferenceAxisSpec& axis = l.axis == 0 ? s.reference_x : s.reference_y;
    axis.segments.clear();
    if (l.start > 0) axis.segments.push_back({core::SpeedSegment::Kind::hold, l.start});
    const double dt = (l.end - l.start) / l.pieces;
    double v = axis.v0;
    for (; d < static_cast<std::size_t>(l.pieces); ++d) {
      v += x[d] * dt;
      core::SpeedSegment seg;
      seg.kind = core::SpeedSegment::Kind::ramp;
      seg.duration = dt;
      seg.v_end = v;
      axis.segments.push_back(seg);
    }
  }
  std::vector<std::string> overrides;
  // Every digit (a double's 17): the scenario run is at x exactly, as result.json reports it.
  const auto exact = [](double v) { return fmt::format("{:.17g}", v); };
  for (const FreeField& f : spec.vary) overrides.push_back(f.key + "=" + exact(x[d++]));
  for (const FreeOutage& o : spec.outages) {
    const double start = x[d], end = x[d] + x[d + 1];
    d += 2;
    for (const int k : o.entries) {
      const std::string e = "faults.link_outages[" + std::to_string(k) + "]";
      overrides.push_back(e + ".start=" + exact(start));
      overrides.push_back(e + ".end=" + exact(end));
    }
  }
  if (overrides.empty()) {
    core::validate(s);
    return s;
  }
  return io::with_overrides(s, overrides);
}

FalsifySpec parse_falsify_spec(const std::string& text, const std::string& origin,
                               const std::string& folder) {
  const YAML::Node doc = io::load_one_document(text, origin, "a falsification spec");
  if (!doc.IsMap()) throw InputError(origin, "a falsification spec must be a YAML mapping");
  only_known(doc, "",
             {"name", "base", "set", "claim", "target", "seed", "evaluations", "search", "leader",
              "vary", "outages"});
  FalsifySpec s;
  s.text = text;
  if (doc["name"]) s.name = detail::spec_name(doc["name"]);
  if (!doc["base"]) throw InputError("base", "missing field (a built-in scenario or a file)");
  s.base = scalar<std::string>(doc["base"], "base", "a scenario name or file");
  s.base_scenario = detail::load_base(s.base, folder);
  if (const YAML::Node n = doc["set"]) {  // fixed overrides of the base, as --set
    if (!n.IsSequence()) throw InputError("set", "expected a list of key.path=value overrides");
    for (std::size_t k = 0; k < n.size(); ++k) {
      const std::string o =
          scalar<std::string>(n[k], "set[" + std::to_string(k) + "]", "a key.path=value override");
      try {
        s.base_scenario = io::with_overrides(s.base_scenario, {o});
      } catch (const InputError& e) {
        throw InputError("set[" + std::to_string(k) + "]", e.what());
      }
    }
  }
  if (!doc["claim"]) throw InputError("claim", "missing field (the claim to falsify, e.g. bounds)");
  s.claim = scalar<std::string>(doc["claim"], "claim", "a claim id");
  proofs::claims().get(s.claim, "claim");
  if (doc["target"]) s.target = scalar<std::string>(doc["target"], "target", "a verdict's name");
  if (s.claim == "bounds" && !s.target.empty()) {
    std::vector<std::string_view> names;
    for (const core::OutputBound& b : s.base_scenario.metrics.bounds) names.push_back(b.name);
    if (std::find(names.begin(), names.end(), s.target) == names.end())
      throw InputError("target", "the base scenario has no output bound named '" + s.target +
                                     "'; its metrics.bounds are: " +
                                     (names.empty() ? "none" : core::join_names(names)));
  }
  if (doc["seed"]) s.seed = scalar<std::uint64_t>(doc["seed"], "seed", "a whole number >= 0");
  if (doc["evaluations"]) s.evaluations = whole(doc["evaluations"], "evaluations", 1, 10000000);
  s.global = std::max(1, s.evaluations / 10);
  if (const YAML::Node n = doc["search"]) {
    if (!n.IsMap()) throw InputError("search", "expected {global, corners, starts, local}");
    only_known(n, "search", {"global", "corners", "starts", "local"});
    if (n["global"]) s.global = whole(n["global"], "search.global", 1, s.evaluations);
    if (n["corners"]) s.corners = whole(n["corners"], "search.corners", 0, s.global);
    if (n["starts"]) s.starts = whole(n["starts"], "search.starts", 0, 1000);
    if (n["local"]) s.local = local_method(n["local"]);
  }
  if (s.starts > s.global)
    throw InputError("search.starts",
                     "local searches start from the best points of the global "
                     "phase: at most search.global (" +
                         std::to_string(s.global) + ")");
  if (s.starts == 0 && s.global != s.evaluations)
    throw InputError("search.global",
                     "with no local search (starts: 0) the global phase is the "
                     "whole budget: set it to evaluations or leave it out");
  if (s.starts > 0 && s.evaluations - s.global < s.starts)
    throw InputError("evaluations", "the budget after the global phase (" +
                                        std::to_string(s.evaluations - s.global) +
                                        ") must give each of the " + std::to_string(s.starts) +
                                        " local searches at least one evaluation");
  if (const YAML::Node n = doc["leader"]) s.leader = leader_profile(n, s.base_scenario);
  if (const YAML::Node v = doc["vary"]) {
    if (!v.IsMap())
      throw InputError("vary", "expected a mapping of scenario key paths to [lo, hi]");
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string key = it->first.Scalar(), f = "vary." + key;
      try {
        io::check_key_path(key);
      } catch (const InputError& e) {
        throw InputError(f, e.what());
      }
      const YAML::Node r = it->second;
      if (!r.IsSequence() || r.size() != 2)
        throw InputError(f, "a free field is a range [lo, hi] (two numbers)");
      FreeField ff{key, finite(r[0], f + "[0]"), finite(r[1], f + "[1]")};
      if (!(ff.lo < ff.hi) || !std::isfinite(ff.hi - ff.lo))
        throw InputError(f, "needs lo < hi with a finite width, got [" + core::number_text(ff.lo) +
                                ", " + core::number_text(ff.hi) + "]");
      // A field the leader's profile or a free outage also writes would be set twice, one
      // coordinate silently losing to the other.
      const std::string axis = s.leader.axis == 0 ? "reference.x" : "reference.y";
      if ((s.leader.enabled && key.rfind(axis, 0) == 0) ||
          (doc["outages"] && key.rfind("faults.link_outages", 0) == 0))
        throw InputError(f, "the leader's profile or `outages` sets this field already");
      s.vary.push_back(ff);
    }
  }
  if (const YAML::Node v = doc["outages"]) {
    if (!v.IsSequence()) throw InputError("outages", "expected a list of {entries, start, length}");
    const std::size_t have = s.base_scenario.faults.list("link_outages").size();
    if (have == 0)
      throw InputError("outages",
                       "the base scenario has no faults.link_outages to move; list "
                       "the links' outages there (any window) and name them here");
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::string f = "outages[" + std::to_string(k) + "]";
      const YAML::Node n = v[k];
      if (!n.IsMap())
        throw InputError(f, "expected {entries: [...], start: [lo, hi], length: [lo, hi]}");
      only_known(n, f, {"entries", "start", "length"});
      FreeOutage o;
      if (!n["entries"] || !n["entries"].IsSequence() || n["entries"].size() == 0)
        throw InputError(f + ".entries",
                         "expected a non-empty list of indices of the base's "
                         "faults.link_outages");
      for (std::size_t e = 0; e < n["entries"].size(); ++e) {
        const std::string ef = f + ".entries[" + std::to_string(e) + "]";
        const int entry = whole(n["entries"][e], ef, 0, static_cast<long long>(have) - 1);
        for (const FreeOutage& other : s.outages)
          if (std::find(other.entries.begin(), other.entries.end(), entry) != other.entries.end())
            throw InputError(ef, "faults.link_outages[" + std::to_string(entry) +
                                     "] is moved by an earlier outage already");
        if (std::find(o.entries.begin(), o.entries.end(), entry) != o.entries.end())
          throw InputError(ef, "listed twice");
        o.entries.push_back(entry);
      }
      for (const char* r : {"start", "length"}) {
        const YAML::Node range = n[r];
        if (!range || !range.IsSequence() || range.size() != 2)
          throw InputError(f + "." + r, "expected a range [lo, hi] [s]");
        const double lo = finite(range[0], f + "." + r + "[0]"),
                     hi = finite(range[1], f + "." + r + "[1]");
        if (!(lo < hi) || !std::isfinite(hi - lo) || (std::string(r) == "length" && !(lo > 0)))
          throw InputError(
              f + "." + r,
              std::string("needs ") + (std::string(r) == "length" ? "0 < lo < hi" : "lo < hi") +
                  ", got [" + core::number_text(lo) + ", " + core::number_text(hi) + "]");
        (std::string(r) == "start" ? o.start_lo : o.length_lo) = lo;
        (std::string(r) == "start" ? o.start_hi : o.length_hi) = hi;
      }
      s.outages.push_back(std::move(o));
    }
  }
  if (s.dimension() == 0)
    throw InputError("leader", "nothing is free: give the leader's profile, vary: or outages:");
  if (s.dimension() > 1000)
    throw InputError(
        s.leader.enabled && s.leader.pieces > 500 ? "leader.pieces" : "vary",
        "the search space has " + std::to_string(s.dimension()) + " dimensions; at most 1000");
  // Every evaluation's point is kept until the history is rewritten in order at the end.
  if (static_cast<double>(s.evaluations) * static_cast<double>(s.dimension()) > 5e7)
    throw InputError("evaluations",
                     "evaluations x dimensions may be at most 5*10^7 (the history holds every "
                     "point: 400 MB), got " +
                         std::to_string(s.evaluations) + " x " + std::to_string(s.dimension()));
  // BOBYQA builds its first quadratic model from 2n + 1 points before it takes a step: a search
  // with fewer evaluations only samples around its start (measured: 40 of 40 spent so on PLAD01).
  if (s.local == LocalMethod::bobyqa && s.starts > 0) {
    const long long need = 2 * static_cast<long long>(s.dimension()) + 2;
    if (s.local_budget(s.starts - 1) < need)
      throw InputError("evaluations",
                       "each BOBYQA search needs at least 2n + 2 = " + std::to_string(need) +
                           " evaluations for " + std::to_string(s.dimension()) +
                           " free coordinates (its first model takes 2n + 1), got " +
                           std::to_string(s.local_budget(s.starts - 1)) +
                           ": raise evaluations, lower search.starts, or use local: cobyla "
                           "(n + 1 to start)");
  }
  // The centre of the box, and each coordinate's two ends with the others at the centre, must
  // make valid scenarios: a misspelt key or an inadmissible range fails here, naming the
  // coordinate (a point elsewhere that the scenario refuses is an `invalid` evaluation).
  const auto field_of = [&](std::size_t d) {
    const std::string name = s.coordinate_name(d);
    if (s.leader.enabled && d < static_cast<std::size_t>(s.leader.pieces))
      return std::string("leader");
    return name.rfind("outages[", 0) == 0 ? name : "vary." + name;
  };
  std::vector<double> x(s.dimension());
  for (std::size_t d = 0; d < x.size(); ++d) x[d] = 0.5 * (s.lower(d) + s.upper(d));
  try {
    falsify_scenario(s, x);
  } catch (const InputError& e) {  // named by the free field the scenario refused, if one is
    std::string field = s.leader.enabled ? "leader" : s.vary.empty() ? "outages" : "vary";
    for (const FreeField& f : s.vary)
      if (e.field() == f.key) field = "vary." + f.key;
    if (!s.outages.empty() && e.field().rfind("faults.link_outages", 0) == 0) field = "outages";
    throw InputError(field, std::string("at the centre of the search space: ") + e.what());
  }
  for (std::size_t d = 0; d < x.size(); ++d) {
    const double centre = x[d];
    for (const double end : {s.lower(d), s.upper(d)}) {
      core::throw_if_interrupted();
      x[d] = end;
      try {
        falsify_scenario(s, x);
      } catch (const InputError& e) {
        throw InputError(field_of(d), "with " + s.coordinate_name(d) + " = " +
                                          core::number_text(end) + ": " + e.what());
      }
    }
    x[d] = centre;
  }
  return s;
}

FalsifySpec load_falsify_spec(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parse_falsify_spec(detail::read_spec_file(path), path, folder.empty() ? "." : folder);
}

}  // namespace platoon::sweep
