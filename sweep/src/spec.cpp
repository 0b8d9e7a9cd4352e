#include "platoon/sweep/spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "platoon/core/error.hpp"
#include "platoon/core/interrupt.hpp"
#include "platoon/core/names.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/io/yaml_document.hpp"
#include "platoon/proofs_numeric/claim.hpp"
#include "platoon/sweep/case.hpp"
#include "spec_fields.hpp"

namespace platoon::sweep {

namespace {

using core::InputError;
using detail::finite;
using detail::only_known;
using detail::scalar;

Dimension dimension(const std::string& key, const YAML::Node& n) {
  const std::string f = "vary." + key;
  Dimension d;
  d.key = key;
  if (n.IsSequence()) {  // [lo, hi]
    if (n.size() != 2)
      throw InputError(f, "a range is [lo, hi] (two numbers), got " + std::to_string(n.size()) +
                              " entries; a set of values is {values: [...]}");
    d.lo = finite(n[0], f + "[0]");
    d.hi = finite(n[1], f + "[1]");
    if (!(d.lo <= d.hi))
      throw InputError(
          f, "empty range: lo " + core::number_text(d.lo) + " > hi " + core::number_text(d.hi));
    return d;
  }
  if (!n.IsMap()) throw InputError(f, "expected a range [lo, hi] or {values: [...]}");
  only_known(n, f, {"values"});
  const YAML::Node v = n["values"];
  if (!v || !v.IsSequence()) throw InputError(f + ".values", "expected a list of values");
  if (v.size() == 0) throw InputError(f + ".values", "empty: list at least one value");
  d.range = false;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].IsScalar())
      throw InputError(f + ".values[" + std::to_string(k) + "]", "expected a scalar value");
    d.values.push_back(v[k].Scalar());
  }
  return d;
}

}  // namespace

SweepSpec parse_spec(const std::string& text, const std::string& origin,
                     const std::string& folder) {
  const YAML::Node doc = io::load_one_document(text, origin, "a sweep spec");
  if (!doc.IsMap()) throw InputError(origin, "a sweep spec must be a YAML mapping");
  only_known(
      doc, "",
      {"name", "base", "seed", "cases", "grid", "vehicles", "vary", "claims", "mode", "certify"});
  SweepSpec s;
  s.text = text;
  if (doc["name"]) s.name = detail::spec_name(doc["name"]);
  if (doc["base"]) s.base = scalar<std::string>(doc["base"], "base", "a scenario name or file");
  s.base_scenario = detail::load_base(s.base, folder);
  if (doc["seed"]) s.seed = scalar<std::uint64_t>(doc["seed"], "seed", "a whole number >= 0");
  if (doc["grid"]) s.grid = scalar<bool>(doc["grid"], "grid", "true or false");
  if (const YAML::Node v = doc["vehicles"]) {
    if (!v.IsMap()) throw InputError("vehicles", "expected {count: [lo, hi], ...}");
    only_known(v, "vehicles", {"count", "extra_edge_probability", "pin_probability"});
    s.vehicles.enabled = true;
    const YAML::Node c = v["count"];
    if (!c) throw InputError("vehicles.count", "missing field");
    if (c.IsSequence() && c.size() == 2) {
      s.vehicles.lo = scalar<int>(c[0], "vehicles.count[0]", "a whole number");
      s.vehicles.hi = scalar<int>(c[1], "vehicles.count[1]", "a whole number");
    } else {
      s.vehicles.lo = s.vehicles.hi = scalar<int>(c, "vehicles.count", "N or [lo, hi]");
    }
    if (s.vehicles.lo < 1 || s.vehicles.hi > 1000 || s.vehicles.lo > s.vehicles.hi)
      throw InputError("vehicles.count", "must satisfy 1 <= lo <= hi <= 1000, got [" +
                                             std::to_string(s.vehicles.lo) + ", " +
                                             std::to_string(s.vehicles.hi) + "]");
    for (const char* p : {"extra_edge_probability", "pin_probability"})
      if (v[p]) {
        const double x = finite(v[p], std::string("vehicles.") + p);
        if (x < 0 || x > 1) throw InputError(std::string("vehicles.") + p, "must be in [0, 1]");
        (std::string(p) == "pin_probability" ? s.vehicles.pin_probability
                                             : s.vehicles.extra_edge_probability) = x;
      }
  }
  if (const YAML::Node v = doc["vary"]) {
    if (!v.IsMap()) throw InputError("vary", "expected a mapping of scenario key paths to ranges");
    for (auto it = v.begin(); it != v.end(); ++it)
      s.vary.push_back(dimension(it->first.Scalar(), it->second));
  }
  if (const YAML::Node c = doc["claims"]) {
    if (!c.IsSequence()) throw InputError("claims", "expected a list of claim ids");
    for (std::size_t k = 0; k < c.size(); ++k) {
      const std::string id = scalar<std::string>(c[k], "claims", "a claim id");
      proofs::claims().get(id, "claims[" + std::to_string(k) + "]");
      s.claims.push_back(id);
    }
  }
  if (const YAML::Node m = doc["mode"]) {
    const std::string mode = scalar<std::string>(m, "mode", "claims or metrics");
    if (mode != "claims" && mode != "metrics")
      throw InputError("mode",
                       "must be claims (run and check the claims, the default) or "
                       "metrics (run with the metrics only), got '" +
                           mode + "'");
    s.metrics_only = mode == "metrics";
    if (s.metrics_only && doc["claims"])
      throw InputError("claims", "mode: metrics checks no claims; leave claims out");
  }
  if (const YAML::Node c = doc["certify"]) {
    s.certify_step = finite(c, "certify");
    if (!(s.certify_step > 0 && s.certify_step <= 1))
      throw InputError("certify", "the certifier's grid step must be in (0, 1] s, got " +
                                      core::number_text(s.certify_step));
    if (s.metrics_only)
      throw InputError("certify", "mode: metrics checks no claims; leave certify out");
  }
  if (s.grid) {
    std::uint64_t n = 1;
    for (const Dimension& d : s.vary) {
      if (d.range)
        throw InputError("vary." + d.key, "a grid steps through value sets: give {values: [...]}");
      n *= d.values.size();
      if (n > 10000000) throw InputError("vary", "the grid has more than 10^7 cases");
    }
    if (doc["cases"] && scalar<std::uint64_t>(doc["cases"], "cases", "a whole number") != n)
      throw InputError("cases", "a grid has the product of its value sets: " + std::to_string(n) +
                                    " (leave cases out)");
    s.cases = n;
  } else {
    if (!doc["cases"]) throw InputError("cases", "missing field (the number of random cases)");
    const long long n = scalar<long long>(doc["cases"], "cases", "a whole number");
    if (n < 1 || n > 10000000) throw InputError("cases", "must be in [1, 10^7]");
    s.cases = static_cast<std::uint64_t>(n);
  }
  // Every dimension's extremes (a range's ends, every value of a set), with the others as case 0
  // draws them, must make a valid scenario: a misspelt key or an out-of-range value fails here,
  // naming vary.<key>. One copy of the spec serves every probe, and a value listed twice is
  // drawn once: linear in the values (a set of 10^5 values takes seconds, polling the
  // interrupt request).
  // Malformed keys first, before any case is built: the largest case may take seconds (a
  // 469-vehicle random topology at p = 0.89 is 2 s, found by fuzz_sweep_spec).
  for (const Dimension& d : s.vary) try {
      io::check_key_path(d.key);
    } catch (const InputError& e) {
      throw InputError("vary." + d.key, e.what());
    }
  // And keys the scenario does not have, on the base alone: a random platoon only adds vehicles
  // and links, it makes no field known (fuzz_sweep_spec: `tr1igger.timingpolice` behind the same
  // 469-vehicle case took 13 s to refuse under ASan). Any other refusal needs the case itself.
  for (const Dimension& d : s.vary) try {
      core::throw_if_interrupted();
      io::with_overrides(s.base_scenario,
                         {d.key + "=" + (d.range ? core::number_text(d.lo) : d.values.front())});
    } catch (const InputError& e) {
      if (std::string_view(e.what()).find("unknown field") != std::string_view::npos)
        throw InputError("vary." + d.key, e.what());
    }
  SweepSpec one = s;
  one.grid = false;
  for (std::size_t k = 0; k < s.vary.size(); ++k) {
    const Dimension& d = s.vary[k];
    const std::vector<std::string> probe =
        d.range ? std::vector<std::string>{core::number_text(d.lo), core::number_text(d.hi)}
                : d.values;
    std::unordered_set<std::string_view> probed;
    for (const std::string& value : probe) {
      if (!probed.insert(value).second) continue;
      core::throw_if_interrupted();
      one.vary[k] = Dimension{d.key, false, 0, 0, {value}};
      try {
        make_case(one, 0);
      } catch (const InputError& e) {
        throw InputError("vary." + d.key, "with " + value + ": " + e.what());
      }
    }
    one.vary[k] = d;
  }
  make_case(s, 0);  // and the dimensions together
  return s;
}

SweepSpec load_spec(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parse_spec(detail::read_spec_file(path), path, folder.empty() ? "." : folder);
}

namespace detail {

std::string read_spec_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError("spec", "'" + path + "' is not a readable file");
  constexpr std::uintmax_t kMaxSpecBytes = 1 << 20;
  if (const std::uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > kMaxSpecBytes)
    throw InputError(
        "spec", "'" + path + "' has " + std::to_string(size) + " bytes; a spec has at most 1 MiB");
  return io::read_file(path);
}

core::Scenario load_base(const std::string& base, const std::string& folder) {
  std::string path = base;
  if (!core::is_builtin_scenario(path) && !std::filesystem::path(path).is_absolute())
    path = (std::filesystem::path(folder) / path).string();
  try {
    return io::load_scenario(path);
  } catch (const InputError& e) {
    throw InputError("base", e.what());
  }
}

}  // namespace detail

}  // namespace platoon::sweep
