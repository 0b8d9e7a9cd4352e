// A falsification's folder (docs/falsify.md "Output and resume"): the spec's copy and identity
// first, every evaluation appended to history.jsonl as it finishes, and at the end — only when
// the search is complete — history.jsonl in canonical order, history.csv and its figure,
// worst.yaml (the worst input as a scenario `platoon verify` reproduces) and result.json, last.
#include <fmt/format.h>
#include <nlopt.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "falsify_search.hpp"
#include "out_folder.hpp"
#include "platoon/core/error.hpp"
#include "platoon/core/interrupt.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/plot.hpp"
#include "platoon/io/report.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/sweep/falsify.hpp"
#include "platoon/sweep/runner.hpp"
#include "progress.hpp"
#include "resume.hpp"

#ifndef PLATOON_VERSION
#error "PLATOON_VERSION is set by sweep/CMakeLists.txt"
#endif

namespace platoon::sweep {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

// What history.jsonl's lines hold; raise it when their meaning changes.
constexpr int kHistoryFormat = 1;

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// A margin: a number, or "-inf" / "inf" (a NaN measurement, a window with no sample, a claim
// whose measure is unbounded), which JSON has no number for.
json margin_json(double m) {
  return std::isfinite(m) ? json(m) : json(m < 0 ? "-inf" : "inf");
}

json to_json(const Evaluation& e) {
  return {{"start", e.start},
          {"k", e.k},
          {"x", e.x},
          {"status", e.status},
          {"margin", margin_json(e.margin)},
          {"what", e.what},
          {"vehicle", e.vehicle},
          {"time", number_or_null(e.time)},
          {"detail", e.detail}};
}

// `l` as an evaluation of this spec's search; "" in `problem` when it is one.
Evaluation from_json(const json& l, const FalsifySpec& spec, std::string& problem) {
  Evaluation e;
  const auto field = [&](const char* k, bool (json::*is)() const noexcept) {
    const bool ok = l.contains(k) && (l[k].*is)();
    if (!ok) problem = fmt::format("field '{}' missing or of the wrong type", k);
    return ok;
  };
  if (!l.is_object()) {
    problem = "not a JSON object";
    return e;
  }
  // Whole numbers read at full width and range-checked before they are narrowed.
  const auto whole = [&](const char* k, long long lo, long long hi, int& out) {
    if (!l.contains(k) || !l[k].is_number_integer() ||
        (l[k].is_number_unsigned() && l[k].get<unsigned long long>() > 1ULL << 62)) {
      problem = fmt::format("field '{}' missing or not a whole number", k);
      return false;
    }
    const long long v = l[k].get<long long>();
    if (v < lo || v > hi) {
      problem = fmt::format("{} {} is outside [{}, {}]", k, v, lo, hi);
      return false;
    }
    out = static_cast<int>(v);
    return true;
  };
  if (!whole("start", -1, spec.starts - 1, e.start)) return e;
  const int budget = e.start < 0 ? spec.global : spec.local_budget(e.start);
  if (!whole("k", 0, budget - 1, e.k)) return e;
  if (!field("x", &json::is_array) || !field("status", &json::is_string) ||
      !field("what", &json::is_string) || !field("detail", &json::is_string) ||
      !field("margin", &json::is_primitive) || !field("time", &json::is_primitive) ||
      !whole("vehicle", 0, 1 << 20, e.vehicle))
    return e;
  if (l["x"].size() != spec.dimension()) {
    problem =
        fmt::format("x has {} coordinates, the search space {}", l["x"].size(), spec.dimension());
    return e;
  }
  for (std::size_t d = 0; d < spec.dimension(); ++d) {
    const json& v = l["x"][d];
    if (!v.is_number() || !(v.get<double>() >= spec.lower(d) && v.get<double>() <= spec.upper(d))) {
      problem =
          fmt::format("x[{}] is not a number within [{}, {}]", d, spec.lower(d), spec.upper(d));
      return e;
    }
    e.x.push_back(v.get<double>());
  }
  e.status = l["status"].get<std::string>();
  const json& m = l["margin"];
  const bool infinite = m.is_string() && (m == "-inf" || m == "inf");
  if (e.status == "ok" && m.is_number() && std::isfinite(m.get<double>())) {
    e.margin = m.get<double>();
  } else if (e.status == "ok" && infinite) {
    e.margin = m == "inf" ? INFINITY : -INFINITY;
  } else if ((e.status == "diverged" && m == "-inf") || (e.status == "invalid" && m == "inf")) {
    e.margin = e.status == "diverged" ? -INFINITY : INFINITY;
  } else {
    problem = "status '" + e.status + "' with that margin is not an evaluation's record";
    return e;
  }
  if (!(l["time"].is_null() || l["time"].is_number())) {
    problem = "field 'time' is not a number";
    return e;
  }
  e.time = l["time"].is_null() ? NAN : l["time"].get<double>();
  e.what = l["what"].get<std::string>();
  e.detail = l["detail"].get<std::string>();
  return e;
}

// The kept evaluations of history.jsonl. A last line without its newline (a kill cut it) is
// dropped; a repeated identical line is kept once; anything else that is not this spec's
// record is refused, naming the line.
detail::History read_history(const fs::path& p, const FalsifySpec& spec) {
  const std::string text = io::read_file(p);
  detail::History h;
  std::size_t pos = 0;
  for (int line = 1; pos < text.size(); ++line) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // cut short: evaluated again
    const std::string s = text.substr(pos, nl - pos);
    pos = nl + 1;
    const auto where = [&] { return fmt::format("{} line {}: ", p.string(), line); };
    json l;
    try {
      l = json::parse(s);
    } catch (const json::exception&) {
      throw InputError("--resume", where() + "not a JSON line");
    }
    std::string problem;
    Evaluation e = from_json(l, spec, problem);
    if (!problem.empty()) throw InputError("--resume", where() + problem);
    const auto [it, added] = h.emplace(std::pair{e.start, e.k}, e);
    if (!added && to_json(it->second) != to_json(e))
      throw InputError("--resume", where() + fmt::format("a second, different record of "
                                                         "evaluation (start {}, k {})",
                                                         e.start, e.k));
  }
  return h;
}

json identity(const FalsifySpec& spec) {
  int major = 0, minor = 0, bugfix = 0;
  nlopt_version(&major, &minor, &bugfix);
  return {{"platoon_version", PLATOON_VERSION},
          {"nlopt_version", fmt::format("{}.{}.{}", major, minor, bugfix)},
          {"history_format", kHistoryFormat},
          {"base_scenario", io::to_yaml_string(spec.base_scenario)}};
}

void check_identity(const fs::path& dir, const FalsifySpec& spec) {
  json have;
  try {
    have = json::parse(io::read_file(dir / "identity.json"));
  } catch (const json::exception&) {
    throw InputError("--resume", "'" + dir.string() + "' has no readable identity.json");
  }
  const json want = identity(spec);
  for (const auto& [k, v] : want.items())
    if (!have.contains(k) || have[k] != v)
      throw InputError("--resume", fmt::format("'{}' was started with another {} (identity.json); "
                                               "start a new --out",
                                               dir.string(),
                                               k == "base_scenario" ? "base scenario (its file "
                                                                      "changed since)"
                                                                    : k));
}

std::string history_csv(const std::vector<Evaluation>& all) {
  std::string t = "n,start,k,margin,best\n";
  double best = INFINITY;
  for (std::size_t n = 0; n < all.size(); ++n) {
    const Evaluation& e = all[n];
    best = std::min(best, e.margin);
    const auto num = [](double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : ""; };
    t += fmt::format("{},{},{},{},{}\n", n + 1, e.start, e.k, num(e.margin), num(best));
  }
  return t;
}

// history.svg: every evaluation's margin and the best so far, the global phase shaded.
void history_figure(const fs::path& dir, const FalsifySpec& spec) {
  // The label is made of what a claim id and a bound's name are made of: nothing of the spec's
  // text reaches gnuplot's parser otherwise (a quote would end the string).
  std::string label = spec.claim + (spec.target.empty() ? "" : " (" + spec.target + ")");
  for (char& c : label)
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        std::string_view(" ._+-()").find(c) == std::string_view::npos)
      c = '_';
  const std::string gp = fmt::format(
      "set terminal svg size 900,420 font 'sans,12' background '#ffffff'\n"
      "set output 'history.svg'\n"
      "set datafile separator ','\n"
      "set key top right opaque box\n"
      "set xlabel 'evaluation'\nset ylabel 'margin of {}'\n"
      "set grid\n"
      "set yrange [*<0:0<*]\n"  // the bound, margin 0, always in view
      "set object 1 rect from graph 0, graph 0 to first {}, graph 1 behind "
      "fc rgb '#eeeeee' fs solid noborder\n"
      "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#cc0000' lw 2 dt 2\n"
      "set label 1 'margin 0: below, the claim fails' at graph 0.01, first 0 offset 0,0.6 "
      "tc rgb '#cc0000'\n"
      "plot 'history.csv' using 1:4 skip 1 with points pt 7 ps 0.3 lc rgb '#6080c0' "
      "title 'evaluation (shaded: global phase)', "
      "'' using 1:5 skip 1 with lines lw 2 lc rgb '#000000' title 'smallest so far'\n",
      label, spec.global + 0.5);
  io::write_file_atomic(dir / "history.gp", gp);
  if (!io::run_gnuplot(dir, "history.gp", "history.gp.log"))
    throw std::runtime_error("gnuplot failed on history.svg; see " +
                             (dir / "history.gp.log").string());
  fs::remove(dir / "history.gp.log");
}

std::string verdict_text(const Evaluation& w) {
  if (w.status == "diverged")
    return fmt::format("the run diverged (AV{}, t = {:g} s): {}", w.vehicle, w.time, w.detail);
  if (w.status == "invalid") return "no admissible evaluation: " + w.detail;
  return fmt::format("margin {:.6g} at {}{}, t = {:g} s", w.margin, w.what,
                     w.vehicle > 0 ? fmt::format(" (AV{})", w.vehicle) : "", w.time);
}

json result_json(const FalsifySpec& spec, const Evaluation& w, std::size_t evaluations) {
  json worst = to_json(w);  // the history's record, with x by coordinate name
  worst["x"] = json::object();
  for (std::size_t d = 0; d < w.x.size(); ++d) worst["x"][spec.coordinate_name(d)] = w.x[d];
  return {{"name", spec.name},          {"claim", spec.claim},       {"target", spec.target},
          {"evaluations", evaluations}, {"falsified", w.margin < 0}, {"worst", worst}};
}

}  // namespace

FalsifyResult run_falsify(const FalsifySpec& spec, const FalsifyOptions& o) {
  const fs::path dir = o.out;
  const fs::path spec_copy = dir / "falsify.yaml", history = dir / "history.jsonl";
  std::error_code ec;
  if (o.resume) {
    if (!fs::exists(spec_copy, ec))
      throw InputError("--resume",
                       "'" + dir.string() + "' holds no falsification to resume (no falsify.yaml)");
  } else {
    detail::check_fresh_folder(dir, {spec_copy, history}, "a falsification");
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out", "cannot create '" + dir.string() + "': " + ec.message());
  const detail::FolderLock lock(dir, o.resume ? "--resume" : "--out");
  detail::History known;
  if (o.resume) {
    if (io::read_file(spec_copy) != spec.text)
      throw InputError("--resume", "the spec differs from the one '" + dir.string() +
                                       "' was started with (falsify.yaml); resume with that one");
    check_identity(dir, spec);
    if (fs::exists(history, ec)) known = read_history(history, spec);
  } else {
    detail::check_fresh_folder(dir, {spec_copy, history}, "a falsification");
    io::write_file_atomic(dir / "identity.json", identity(spec).dump(2) + "\n");
    io::write_file_atomic(spec_copy, spec.text);
  }
  {  // the kept lines again, without a cut-off last one: appends start on a fresh line
    std::string text;
    for (const auto& [key, e] : known) text += to_json(e).dump() + "\n";
    io::write_file_atomic(history, text);
  }
  FalsifyResult r;
  r.reused = known.size();
  const std::uint64_t budget = static_cast<std::uint64_t>(spec.evaluations);
  detail::Progress progress(budget, 0, o.progress, "falsify", "evaluations");
  std::vector<Evaluation> all;
  std::vector<int> codes;
  try {
    detail::LineFile out(history);
    all = detail::search(
        spec, known, clamp_jobs(o.jobs),
        [&](const Evaluation& e, bool reused) {
          if (!reused) out.append(to_json(e).dump());
          std::map<std::string, int> failed;
          if (e.margin < 0) failed[spec.claim] = 1;
          progress.case_done(failed);
        },
        &codes);
  } catch (const core::Interrupted&) {
    progress.finish();
    r.interrupted = true;
    return r;
  }
  progress.finish();
  std::string text;
  for (const Evaluation& e : all) text += to_json(e).dump() + "\n";
  io::write_file_atomic(history, text);
  io::write_file_atomic(dir / "history.csv", history_csv(all));
  // The figure is best-effort: a gnuplot failure does not lose the answer.
  std::string figure_error;
  bool figure = io::gnuplot_available();
  if (figure) try {
      history_figure(dir, spec);
    } catch (const std::runtime_error& e) {
      figure = false;
      figure_error = e.what();
    }
  r.worst = detail::worst_of(all);
  r.evaluations = all.size();
  if (r.worst.status != "invalid") {
    core::Scenario worst = falsify_scenario(spec, r.worst.x);
    worst.name = spec.name + "-worst";
    io::write_file_atomic(dir / "worst.yaml", io::to_yaml_string(worst));
  }
  json result = result_json(spec, r.worst, all.size());
  result["local_searches"] = json::array();
  for (std::size_t i = 0; i < codes.size(); ++i) {
    std::size_t n = 0;
    for (const Evaluation& e : all) n += e.start == static_cast<int>(i) ? 1 : 0;
    result["local_searches"].push_back(
        {{"start", i},
         {"evaluations", n},
         {"nlopt_result", nlopt_result_to_string(static_cast<nlopt_result>(codes[i]))}});
  }
  if (!figure_error.empty()) result["figure_error"] = figure_error;
  io::write_file_atomic(dir / "result.json", result.dump(2) + "\n");
  const char* method[] = {"bobyqa", "cobyla", "neldermead", "sbplx"};
  r.summary_text = fmt::format(
      "falsify {}: claim {}{}, {} evaluations ({} global{}, {} local searches by {}; {} from "
      "history.jsonl)\n{}: {}\nwrote {}/result.json, history.jsonl, history.csv{}{}\n{}",
      spec.name, spec.claim, spec.target.empty() ? "" : " (" + spec.target + ")", all.size(),
      spec.global, spec.corners > 0 ? fmt::format(" of which {} corners", spec.corners) : "",
      spec.starts, method[static_cast<int>(spec.local)], r.reused,
      r.worst.margin < 0 ? "FALSIFIED" : "not falsified", verdict_text(r.worst), dir.string(),
      figure ? ", history.svg" : "",
      r.worst.status != "invalid"
          ? fmt::format(" and worst.yaml (reproduce: platoon verify {}/worst.yaml)", dir.string())
          : "",
      figure_error.empty() ? "" : "no history.svg: " + figure_error + "\n");
  if (r.worst.status == "invalid")  // the claim never gave a verdict: nothing was checked
    throw InputError("claim",
                     "no evaluation was admissible (each refused by the scenario or "
                     "without an asserted verdict of the claim; " +
                         dir.string() + "/history.jsonl has them): " + r.worst.detail);
  return r;
}

}  // namespace platoon::sweep
