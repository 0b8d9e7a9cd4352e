// `platoon verify`: claims C1–C6 on one run, or over random admissible topologies.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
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
      fmt::format("  {:<8} {:<7} {:<36} {:>6} {:>12} {:>12} {:>12} {:>10}\n", "id", "vehicle",
                  "quantity", "result", "measured", "bound", "margin", "at t [s]");
  for (const auto& v : vs) {
    const std::string result = v.pass ? "pass" : (v.asserted ? "FAIL" : "viol.");
    o += fmt::format("  {:<8} {:<7} {:<36} {:>6} {:>12} {:>12} {:>12} {:>10}\n", v.claim,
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
  {
    // Every thread holds one recording at a time: the largest case times the thread count must
    // fit, or the sweep would run out of memory part-way.
    const core::Scenario largest =
        proofs::random_case(proofs::draw_case(o.seed, hi, hi, o.duration));
    const double bytes = proofs::recording_bytes(largest) * std::clamp(o.jobs, 1, 256);
    if (bytes > proofs::kMaxRecordingBytes)
      throw core::InputError(
          "--vehicles", fmt::format("{} threads of {}-vehicle cases of {} s would record {:.1f} "
                                    "GiB at once, more than 4 GiB: fewer vehicles, a shorter "
                                    "--duration or fewer --jobs",
                                    std::clamp(o.jobs, 1, 256), hi, o.duration, bytes / (1 << 30)));
  }
  const fs::path dir = o.out.empty() ? fs::path("out") / "verify-random" : fs::path(o.out);
  io::OutputDir out(dir, "verify-random.json");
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
        if (!o.policy.empty()) s.trigger.policy = o.policy;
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
  rt::throw_if_interrupted();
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
  std::vector<std::string> also;
  if (o.trend) also.emplace_back("C3-trend");
  if (o.frequency_sweep || !o.omegas.empty()) also.emplace_back("C7-frequency");
  const proofs::Report rep = proofs::verify_scenario(s, opts, also, o.omegas);
  std::cout << fmt::format("Claims on {} (policy {}, {} timing, {} s; fingerprint {})\n", s.name,
                           s.trigger.policy, core::to_string(s.trigger.timing), s.duration,
                           io::hex64(rep.result.fingerprint))
            << verdict_table(rep.verdicts);
  for (const auto& c : rep.claims)
    for (const auto& v : c.result.verdicts)
      if (!v.pass || c.claim->explain_always())
        std::cout << fmt::format("  {} {}: {}\n", v.claim, who(v.vehicle), v.detail);
  const fs::path json_path =
      o.json.empty() ? fs::path("out") / s.name / "verify.json" : fs::path(o.json);
  std::error_code ec;
  if (json_path.has_parent_path()) fs::create_directories(json_path.parent_path(), ec);
  if (ec)
    throw core::InputError(
        "--json", "cannot create '" + json_path.parent_path().string() + "': " + ec.message());
  if (!io::is_plain_file_name(json_path.filename().string()))
    throw core::InputError("--json", "'" + json_path.string() + "' does not name a file");
  io::write_file_atomic(json_path, report_json(s, rep).dump(2) + "\n");
  for (const auto& c : rep.claims)
    for (const auto& [name, text] : c.result.files)
      io::write_file_atomic(json_path.parent_path() / name, text);
  const bool ok = rep.all_asserted_pass();
  std::cout << fmt::format("{}: wrote {}\n",
                           ok ? "all asserted claims hold" : "SOME ASSERTED CLAIMS FAIL",
                           json_path.string());
  return ok ? 0 : 3;
}

}  // namespace platoon::cli
