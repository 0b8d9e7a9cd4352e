// `platoon verify`: the claims on one run, or (--random, an alias of a sweep) over random
// admissible topologies.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <variant>

#include "commands.hpp"
#include "platoon/core/error.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/report.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/random_case.hpp"
#include "platoon/proofs_numeric/verification.hpp"
#include "platoon/rt_executor/interrupt.hpp"
#include "platoon/sweep/runner.hpp"
#include "run_support.hpp"

namespace platoon::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A verify run's cost beyond the run: C5 takes the eigenvalues of the dense N×N H, about
// 3.5e-8 s × N³ on the reference machine (Eigen's EigenSolver on dense 200-800 matrices,
// 2026-12-17): 35 s at N = 1000, about 10 h at 10,000. The other claims are linear in the run.
core::WorkEstimate with_claims(core::WorkEstimate w, std::size_t vehicles) {
  const double n = static_cast<double>(vehicles);
  w.seconds += 3.5e-8 * n * n * n;
  return w;
}

std::string who(int vehicle) {
  return vehicle ? fmt::format("AV{}", vehicle) : "all";
}

std::string fmt_num(double v) {
  return std::isfinite(v) ? fmt::format("{:.4g}", v) : "-";  // none (NaN), or none found (±inf)
}

std::string verdict_table(const std::vector<proofs::Verdict>& vs) {
  std::string o =
      fmt::format("  {:<8} {:<7} {:<36} {:>6} {:>12} {:>12} {:>12} {:>10}\n", "id", "vehicle",
                  "quantity", "result", "measured", "bound", "margin", "at t [s]");
  bool starred = false, certified = false;
  for (const auto& v : vs) {
    std::string result =
        v.pass ? (v.certified ? "cert." : "pass") : (v.asserted ? "FAIL" : "viol.");
    certified = certified || (v.pass && v.certified);
    // Failed on a condition the numbers do not show (Verdict::require): the margin holds, or
    // there is none. The reason is in the verdict's line below the table.
    if (!v.pass && !(v.margin < 0)) {
      result += '*';
      starred = true;
    }
    o += fmt::format("  {:<8} {:<7} {:<36} {:>6} {:>12} {:>12} {:>12} {:>10}\n", v.claim,
                     who(v.vehicle), v.what, result, fmt_num(v.measured), fmt_num(v.bound),
                     fmt_num(v.margin), fmt_num(v.time));
  }
  if (certified)
    o += "  cert.: passed, and the bound is proved for every run of this loop, not only this one "
         "(docs/certification.md)\n";
  if (starred)
    o += "  * failed on a condition beside the bound (no value, or a rule of the claim): the "
         "reason is on its line below\n";
  return o;
}

json verdict_json(const proofs::Verdict& v) {
  json o = {{"claim", v.claim},
            {"quantity", v.what},
            {"vehicle", who(v.vehicle)},
            {"pass", v.pass},
            {"asserted", v.asserted},
            {"kind", proofs::verdict_kind(v)},
            {"measured", io::finite_or_null(v.measured)},
            {"bound", io::finite_or_null(v.bound)},
            {"margin", io::finite_or_null(v.margin)},
            {"axis", v.axis < 0 ? json(nullptr) : json(v.axis == 0 ? "x" : "y")},
            {"time", io::finite_or_null(v.time)},
            {"detail", v.detail}};
  if (std::isfinite(v.certified_value)) o["certified_value"] = v.certified_value;  // --certify
  return o;
}

json detail_json(const proofs::DetailRecord& d) {
  json o = json::object();
  for (const auto& [key, value] : d.fields)
    std::visit(
        [&, k = key](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, double>) {
            o[k] = io::finite_or_null(v);
          } else if constexpr (std::is_same_v<V, std::vector<double>>) {
            json a = json::array();
            for (double x : v) a.push_back(io::finite_or_null(x));
            o[k] = a;
          } else {
            o[k] = v;
          }
        },
        value);
  return o;
}

json report_json(const core::Scenario& s, const proofs::Report& rep) {
  json j;
  j["scenario"] = s.name;
  j["policy"] = s.trigger.policy;
  j["timing"] = std::string(core::to_string(s.trigger.timing));
  j["fingerprint"] = io::hex64(rep.result.fingerprint);
  j["all_asserted_pass"] = rep.all_asserted_pass();
  json vs = json::array();
  for (const auto& v : rep.verdicts) vs.push_back(verdict_json(v));
  j["verdicts"] = vs;
  json details = json::object();
  for (const auto& o : rep.claims) {
    if (o.result.details.empty()) continue;
    json rows = json::array();
    for (const auto& d : o.result.details) rows.push_back(detail_json(d));
    details[std::string(o.claim->name())] = rows;
  }
  j["details"] = details;
  return j;
}

// "A..B" or "N", digits only (`2abc` and `2..` are refused).
std::pair<int, int> parse_range(const std::string& s) {
  auto whole = [&](std::string_view t, int& out) {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
  };
  const auto dots = s.find("..");
  int lo = 0, hi = 0;
  const bool ok = dots == std::string::npos ? whole(s, lo) && (hi = lo, true)
                                            : whole(std::string_view(s).substr(0, dots), lo) &&
                                                  whole(std::string_view(s).substr(dots + 2), hi);
  if (!ok) throw core::InputError("--vehicles", "expected A..B (e.g. 2..12), got '" + s + "'");
  return {lo, hi};
}

int verify_random(const VerifyOptions& o) {
  const auto [lo, hi] = parse_range(o.vehicles);
  if (lo < 2 || hi > 1000 || lo > hi)
    throw core::InputError("--vehicles",
                           fmt::format("must satisfy 2 <= A <= B <= 1000, got {}..{}", lo, hi));
  if (o.random < 1 || o.random > 100000)
    throw core::InputError("--random", "must be in [1, 100000]");
  if (!(o.duration >= 1.0 && o.duration <= 1000.0))
    throw core::InputError("--duration", "must be in [1, 1000] s");
  // The largest case (hi vehicles) bounds both the memory and the time. Every thread holds one
  // recording at a time: the largest case times the thread count must fit, or the sweep would
  // run out of memory part-way.
  const core::Scenario largest = proofs::random_case(proofs::draw_case(o.seed, hi, hi, o.duration));
  const double bytes = proofs::recording_bytes(largest) * sweep::clamp_jobs(o.jobs);
  if (bytes > proofs::kMaxRecordingBytes)
    throw core::InputError(
        "--vehicles", fmt::format("{} threads of {}-vehicle cases of {} s would record {:.1f} "
                                  "GiB at once, more than 4 GiB: fewer vehicles, a shorter "
                                  "--duration or fewer --jobs",
                                  sweep::clamp_jobs(o.jobs), hi, o.duration, bytes / (1 << 30)));
  if (!o.policy.empty()) parse_policy(o.policy);  // bad input fails before any work
  require_consent(with_claims(core::estimate_work(largest), static_cast<std::size_t>(hi)), o.random,
                  o.yes, sweep::clamp_jobs(o.jobs));
  // A thin alias of a sweep (docs/sweeps.md): the same generator, engine and outputs. The spec
  // it stands for is written to the output folder as sweep.yaml, so `platoon sweep
  // DIR/sweep.yaml --out DIR --resume` continues it and `--case K` reproduces case K.
  using R = proofs::RandomRanges;
  std::string text = fmt::format(
      "# platoon verify --random {} --vehicles {}..{} --seed {} --duration {}{}\n"
      "name: verify-random\nbase: linear\ncases: {}\nseed: {}\n"
      "vehicles: {{count: [{}, {}], extra_edge_probability: {}, pin_probability: {}}}\n"
      "vary:\n  duration: {{values: [{}]}}\n  metrics.t_settle: {{values: [{}]}}\n"
      "  trigger.s_sigma: [{}, {}]\n  trigger.s_D: [{}, {}]\n  trigger.s_Lambda: [{}, {}]\n"
      "  trigger.T_max: [{}, {}]\n",
      o.random, lo, hi, o.seed, o.duration, o.policy.empty() ? "" : " --policy " + o.policy,
      o.random, o.seed, lo, hi, R::extra_edge_probability, R::pin_probability, o.duration,
      o.duration / 2, R::s_sigma_lo, R::s_sigma_hi, R::s_D_lo, R::s_D_hi, R::s_Lambda_lo,
      R::s_Lambda_hi, R::T_max_lo, R::T_max_hi);
  if (!o.policy.empty()) text += "  trigger.policy: {values: [\"" + o.policy + "\"]}\n";
  const sweep::SweepSpec spec = sweep::parse_spec(text, "verify --random");
  sweep::RunOptions ro;
  ro.out = o.out.empty() ? fs::path("out") / "verify-random" : fs::path(o.out);
  ro.jobs = o.jobs;
  ro.resume = o.resume;
  ro.progress = !o.quiet;
  const sweep::SweepResult r = sweep::run_sweep(spec, ro);
  if (r.interrupted) {
    std::cerr << fmt::format(
        "platoon: interrupted; continue with the same command and --resume, "
        "or `platoon sweep {0}/sweep.yaml --out {0} --resume`\n",
        ro.out.string());
    return interrupted_exit_code();
  }
  if (!o.quiet)
    std::cout << fmt::format("Random admissible topologies: {} cases, {}..{} vehicles, {} s each\n",
                             o.random, lo, hi, o.duration)
              << r.summary_text;
  std::cout << sweep_written(ro.out.string(), r.failed);
  return r.failed ? 3 : 0;
}

}  // namespace

int cmd_verify(const VerifyOptions& o) {
  if (o.random > 0 && o.certify)
    throw core::InputError("--certify", "certifies one scenario's loop; not with --random");
  if (o.random > 0) return verify_random(o);
  core::Scenario s = io::load_scenario(o.scenario, o.overrides);
  if (!o.policy.empty()) s.trigger.policy = parse_policy(o.policy);
  print_warnings(s);
  const fs::path json_path = json_output_path(o.json, fs::path("out") / s.name / "verify.json");
  ProgressLine progress(s.name + " verify", o.quiet);
  rt::ExecutorOptions opts;
  opts.progress = std::ref(progress);
  std::vector<std::string> also;
  if (o.trend) also.emplace_back("C3-trend");
  if (o.frequency_sweep || !o.omegas.empty()) also.emplace_back("C7-frequency");
  // The run, C3-trend's 6 more, C7-frequency's one per frequency (6 by default); each of
  // C7-frequency's may be longer than the base run (whole periods of the slowest frequency):
  // counted as the base run's cost.
  require_consent(with_claims(core::estimate_work(s), s.vehicles.size()),
                  1.0 + (o.trend ? 6.0 : 0.0) +
                      (o.frequency_sweep || !o.omegas.empty()
                           ? static_cast<double>(o.omegas.empty() ? 6 : o.omegas.size())
                           : 0.0),
                  o.yes);
  const proofs::Report rep =
      proofs::verify_scenario(s, opts, also, o.omegas, o.certify ? o.certify_step : 0.0);
  if (!o.quiet) {
    std::cout << fmt::format("Claims on {} (policy {}, {} timing, {} s; fingerprint {})\n", s.name,
                             s.trigger.policy, core::to_string(s.trigger.timing), s.duration,
                             io::hex64(rep.result.fingerprint))
              << verdict_table(rep.verdicts);
    for (const auto& c : rep.claims)
      for (const auto& v : c.result.verdicts)
        if (!v.pass || c.claim->explain_always())
          std::cout << fmt::format("  {} {}: {}\n", v.claim, who(v.vehicle), v.detail);
  }
  io::write_file_atomic(json_path, report_json(s, rep).dump(2) + "\n", "--json");
  for (const auto& c : rep.claims)
    for (const auto& [name, text] : c.result.files)
      io::write_file_atomic(json_path.parent_path() / name, text, "--json");
  const bool ok = rep.all_asserted_pass();
  std::cout << fmt::format("{}: wrote {}\n",
                           ok ? "all asserted claims hold" : "SOME ASSERTED CLAIMS FAIL",
                           json_path.string());
  return ok ? 0 : 3;
}

}  // namespace platoon::cli
