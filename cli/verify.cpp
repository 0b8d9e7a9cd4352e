// `platoon verify`: claims C1–C6 on one run, or over random admissible topologies.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.hpp"
#include "platoon/core/error.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/report.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/claims.hpp"
#include "platoon/proofs_numeric/random_case.hpp"
#include "run_support.hpp"

namespace platoon::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string who(int vehicle) {
  return vehicle ? fmt::format("AV{}", vehicle) : "all";
}

std::string fmt_num(double v) {
  return std::isnan(v) ? "-" : fmt::format("{:.4g}", v);
}

std::string verdict_table(const std::vector<proofs::Verdict>& vs) {
  std::string o =
      fmt::format("  {:<4} {:<7} {:<36} {:>6} {:>12} {:>12} {:>12} {:>10}\n", "id", "vehicle",
                  "quantity", "result", "measured", "bound", "margin", "at t [s]");
  for (const auto& v : vs) {
    const std::string result = v.pass ? "pass" : (v.asserted ? "FAIL" : "viol.");
    o += fmt::format("  {:<4} {:<7} {:<36} {:>6} {:>12} {:>12} {:>12} {:>10}\n", v.claim,
                     who(v.vehicle), v.what, result, fmt_num(v.measured), fmt_num(v.bound),
                     fmt_num(v.margin), fmt_num(v.time));
  }
  return o;
}

json verdict_json(const proofs::Verdict& v) {
  return {{"claim", v.claim},
          {"quantity", v.what},
          {"vehicle", who(v.vehicle)},
          {"pass", v.pass},
          {"asserted", v.asserted},
          {"measured", io::finite_or_null(v.measured)},
          {"bound", io::finite_or_null(v.bound)},
          {"margin", io::finite_or_null(v.margin)},
          {"axis", v.axis < 0 ? json(nullptr) : json(v.axis == 0 ? "x" : "y")},
          {"time", io::finite_or_null(v.time)},
          {"detail", v.detail}};
}

json report_json(const core::Scenario& s, const proofs::Report& rep) {
  json j;
  j["scenario"] = s.name;
  j["policy"] = core::to_string(s.trigger.policy);
  j["timing"] = core::to_string(s.trigger.timing);
  j["fingerprint"] = io::hex64(rep.result.fingerprint);
  j["all_asserted_pass"] = rep.all_asserted_pass();
  json vs = json::array();
  for (const auto& v : rep.verdicts) vs.push_back(verdict_json(v));
  j["verdicts"] = vs;
  json c1 = json::array();
  for (std::size_t i = 0; i < rep.c1.size(); ++i)
    c1.push_back({{"vehicle", fmt::format("AV{}", i + 1)},
                  {"min_interval", io::finite_or_null(rep.c1[i].measured)},
                  {"tau_rule", rep.c1[i].tau_rule},
                  {"tau_proof", io::finite_or_null(rep.c1[i].tau_proof)},
                  {"max_abs_udot", rep.c1[i].udot_max},
                  {"upsilon", {rep.c1[i].upsilon[0], rep.c1[i].upsilon[1]}},
                  {"jump_intervals_excluded", rep.c1[i].jumps}});
  j["c1"] = c1;
  j["c4"] = {{"alpha", rep.c4.ab.alpha},
             {"beta", rep.c4.ab.beta},
             {"beta_over_alpha", rep.c4.ab.alpha > 0 ? rep.c4.ab.beta / rep.c4.ab.alpha : 0.0},
             {"alpha_found", rep.c4.ab.found},
             {"V0", rep.c4.V0},
             {"V_settle", rep.c4.V_settle},
             {"rising_outside_fraction", rep.c4.rising_outside_fraction},
             {"worst_excess", rep.c4.worst_excess},
             {"worst_excess_time", rep.c4.worst_excess_time},
             {"jump_intervals_excluded", rep.c4.series.jumps}};
  return j;
}

// V(t) and its bound, decimated to ≤ 5000 rows, for plots.
std::string lyapunov_csv(const proofs::C4Detail& d) {
  std::string o = "t,V,bound,Vdot,clean\n";
  const auto& S = d.series;
  const std::size_t step = std::max<std::size_t>(1, S.t.size() / 5000);
  const double r = d.ab.alpha > 0 ? d.ab.beta / d.ab.alpha : 0.0;
  for (std::size_t k = 0; k < S.t.size(); k += step)
    o += fmt::format("{:.6f},{:.9g},{:.9g},{:.9g},{}\n", S.t[k], S.V[k],
                     r + (d.V0 - r) * std::exp(-d.ab.alpha * S.t[k]), S.Vdot[k],
                     static_cast<int>(S.clean[k]));
  return o;
}

std::pair<int, int> parse_range(const std::string& s) {
  const auto dots = s.find("..");
  try {
    if (dots == std::string::npos) {
      const int n = std::stoi(s);
      return {n, n};
    }
    return {std::stoi(s.substr(0, dots)), std::stoi(s.substr(dots + 2))};
  } catch (...) {
    throw core::InputError("--vehicles", "expected A..B (e.g. 2..12), got '" + s + "'");
  }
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
  const fs::path dir = o.out.empty() ? fs::path("out") / "verify-random" : fs::path(o.out);
  io::OutputDir out(dir);
  std::map<std::string, std::pair<int, int>> tally;  // claim → (asserted passes, asserted cases)
  std::map<std::string, proofs::Verdict> worst;
  json cases = json::array();
  int failing = 0;
  // Cases are independent: run them on --jobs threads, each case single-threaded and keyed only
  // by its seed, then fold the results in case order, so every output byte is the same whatever
  // the thread count.
  if (o.policy.size()) parse_policy(o.policy);  // bad input fails before any work
  struct Outcome {
    core::Scenario scenario;
    std::vector<proofs::Verdict> verdicts;
  };
  std::vector<Outcome> outcomes(static_cast<std::size_t>(o.random));
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (int c; (c = next++) < o.random;) {
      try {
        const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(c);
        core::Scenario s = proofs::random_case(proofs::draw_case(seed, lo, hi, o.duration));
        if (!o.policy.empty()) s.trigger.policy = parse_policy(o.policy);
        outcomes[static_cast<std::size_t>(c)] = {s, proofs::verify_scenario(s).verdicts};
      } catch (...) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (!error) error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      std::cerr << fmt::format("\r[platoon] verify --random: case {}/{}", ++done, o.random)
                << std::flush;
    }
  };
  const int jobs = std::clamp(o.jobs, 1, 256);
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  for (int c = 0; c < o.random; ++c) {
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(c);
    const Outcome& oc = outcomes[static_cast<std::size_t>(c)];
    const core::Scenario& s = oc.scenario;
    bool ok = true;
    for (const auto& v : oc.verdicts) {
      if (!v.asserted) continue;
      auto& t = tally[v.claim];
      ++t.second;
      if (v.pass) ++t.first;
      ok = ok && v.pass;
      auto it = worst.find(v.claim);
      // Worst margin relative to its bound (margins of different claims have different units).
      if (std::isfinite(v.margin) && (it == worst.end() || v.margin < it->second.margin))
        worst[v.claim] = v;
    }
    std::string file;
    if (!ok) {
      ++failing;
      file = fmt::format("failing-case-{}.yaml", seed);
      out.write_file(file, io::to_yaml_string(s));
    }
    cases.push_back(
        {{"seed", seed}, {"vehicles", s.vehicles.size()}, {"pass", ok}, {"yaml", file}});
  }
  std::cerr << "\n";
  std::cout << fmt::format(
      "Random admissible topologies: {} cases, {}..{} vehicles, {} s each, seeds {}..{}\n",
      o.random, lo, hi, o.duration, o.seed, o.seed + static_cast<std::uint64_t>(o.random) - 1);
  std::cout << fmt::format("  {:<4} {:>8} {:>8}   {:<60}\n", "id", "passed", "of",
                           "worst case (margin; vehicle; quantity)");
  json summary = json::object();
  for (const auto& [claim, t] : tally) {
    const auto& wv = worst[claim];
    std::cout << fmt::format("  {:<4} {:>8} {:>8}   margin {} ({}, {})\n", claim, t.first, t.second,
                             fmt_num(wv.margin), who(wv.vehicle), wv.what);
    summary[claim] = {{"passed", t.first}, {"cases", t.second}, {"worst", verdict_json(wv)}};
  }
  out.write_file("verify-random.json", json{{"claims", summary}, {"cases", cases}}.dump(2) + "\n");
  out.commit();
  std::cout << fmt::format("wrote {}/verify-random.json{}\n", dir.string(),
                           failing ? fmt::format(" and {} failing-case-*.yaml (reproduce with "
                                                 "`platoon verify FILE` or `platoon run FILE`)",
                                                 failing)
                                   : "");
  return failing ? 3 : 0;
}

}  // namespace

int cmd_verify(const VerifyOptions& o) {
  if (o.random > 0) return verify_random(o);
  core::Scenario s = io::load_scenario(o.scenario, o.overrides);
  if (!o.policy.empty()) s.trigger.policy = parse_policy(o.policy);
  ProgressLine progress(s.name + " verify");
  rt::ExecutorOptions opts;
  opts.progress = std::ref(progress);
  proofs::Report rep = proofs::verify_scenario(s, opts);
  if (o.trend) {
    auto t = proofs::check_c3_trend(s);
    // Keep the trend rows beside the other C3 rows.
    const auto at = std::find_if(rep.verdicts.begin(), rep.verdicts.end(),
                                 [](const auto& v) { return v.claim == "C4"; });
    rep.verdicts.insert(at, t.begin(), t.end());
  }
  std::cout << fmt::format("Claims on {} (policy {}, {} timing, {} s; fingerprint {})\n", s.name,
                           core::to_string(s.trigger.policy), core::to_string(s.trigger.timing),
                           s.duration, io::hex64(rep.result.fingerprint))
            << verdict_table(rep.verdicts);
  for (const auto& v : rep.verdicts)
    if (!v.pass || v.claim == "C1" || v.claim == "C4" || v.what.rfind("trend", 0) == 0)
      std::cout << fmt::format("  {} {}: {}\n", v.claim, who(v.vehicle), v.detail);
  const fs::path json_path =
      o.json.empty() ? fs::path("out") / s.name / "verify.json" : fs::path(o.json);
  if (json_path.has_parent_path()) fs::create_directories(json_path.parent_path());
  io::write_file_atomic(json_path, report_json(s, rep).dump(2) + "\n");
  io::write_file_atomic(json_path.parent_path() / "lyapunov.csv", lyapunov_csv(rep.c4));
  const bool ok = rep.all_asserted_pass();
  std::cout << fmt::format("{}: wrote {}\n",
                           ok ? "all asserted claims hold" : "SOME ASSERTED CLAIMS FAIL",
                           json_path.string());
  return ok ? 0 : 3;
}

}  // namespace platoon::cli
