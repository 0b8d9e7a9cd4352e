#include "platoon/sweep/report.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "out_folder.hpp"
#include "platoon/core/error.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/plot.hpp"
#include "platoon/proofs_numeric/claim.hpp"
#include "report_case.hpp"
#include "report_interactive.hpp"

namespace platoon::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Point = detail::ReportCase;

double param(const json& l, const char* key) {
  if (!l.contains("params") || !l["params"].contains(key) || !l["params"][key].is_number())
    return NAN;
  return l["params"][key].get<double>();
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

// The cases no other case beats on both triggering ratio and tracking error (lower is better):
// in order of ratio (then error), a case is on the front when its error is below every error
// seen before it. O(n log n): a sweep may have 10^7 cases.
void mark_pareto(std::vector<Point>& pts) {
  std::vector<Point*> order;
  for (Point& p : pts)
    if (std::isfinite(p.ratio) && std::isfinite(p.error)) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](const Point* a, const Point* b) {
    return a->ratio != b->ratio ? a->ratio < b->ratio : a->error < b->error;
  });
  double best = INFINITY;
  for (std::size_t k = 0; k < order.size(); ++k) {
    Point& p = *order[k];
    // Equal (ratio, error) pairs do not dominate each other: both stay on the front.
    const bool tie = k > 0 && order[k - 1]->ratio == p.ratio && order[k - 1]->error == p.error;
    p.pareto = p.error < best || (tie && order[k - 1]->pareto);
    best = std::min(best, p.error);
  }
}

// A report's files are drawn in a temporary folder inside DIR and moved beside the sweep's
// only when every one is written, so a failure (a malformed results line, gnuplot, a full
// disk) leaves DIR as it was.
class Staging {
 public:
  explicit Staging(const fs::path& dir) {
    std::string tmpl = (dir / ".report-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr)
      throw core::InputError("--report",
                             "cannot write in '" + dir.string() + "': " + std::strerror(errno));
    path_ = tmpl;
  }
  ~Staging() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  const fs::path& path() const noexcept { return path_; }

 private:
  fs::path path_;
};

// The JSON of one line or file, or InputError("--report") naming it.
json parse_json(const std::string& text, const std::string& where) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw core::InputError("--report", where + ": not a JSON object; is this a sweep's folder?");
  return j;
}

struct Inputs {
  json summary;
  std::vector<Point> pts;
};

// summary.json and results.jsonl, every field the report uses checked (nlohmann's type errors
// become InputError naming the file and line).
// A count: a whole number within int's range (get<int> of 1e30 would be undefined).
void expect_count(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 ||
      v.get<std::int64_t>() > std::numeric_limits<int>::max())
    throw core::InputError("--report",
                           std::string("'") + key + "' must be a whole number, got " + v.dump());
}
// A claim id goes into gnuplot's script and the HTML: only what registered ids are made of.
void expect_claim_id(const std::string& id) {
  const bool ok = !id.empty() && id.size() <= 40 &&
                  id.find_first_not_of(
                      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                      "0123456789_.+-") == std::string::npos;
  if (!ok) throw std::domain_error("not a claim id: " + json(id).dump());
}
// The checks of `check`, their errors naming `where`.
template <class F>
void at_place(const std::string& where, F&& check) {
  try {
    check();
  } catch (const json::exception& e) {
    throw core::InputError("--report", where + ": " + e.what());
  } catch (const std::domain_error& e) {
    throw core::InputError("--report", where + ": " + e.what());
  }
}

Inputs read_inputs(const fs::path& dir) {
  Inputs in;
  const std::string summary_file = (dir / "summary.json").string();
  in.summary = parse_json(io::read_file(dir / "summary.json"), summary_file);
  at_place(summary_file, [&] {
    for (const char* key : {"cases", "failing_cases", "diverged", "invalid"})
      expect_count(in.summary, key);
    for (const auto& [id, c] : in.summary.at("claims").items()) {
      expect_claim_id(id);
      expect_count(c, "cases");
      expect_count(c, "passed");
      (void)c.at("pass_rate").get<double>();
      const json& w = c.at("worst");
      if (!w.at("index").is_number_unsigned())
        throw std::domain_error("worst.index must be a case index");
      (void)w.at("what").get<std::string>();
    }
    for (const char* key : {"triggering_ratio_percent", "min_inter_event_time"})
      if (in.summary.contains(key) && !in.summary[key].is_null())
        for (const char* q : {"min", "p05", "median", "p95", "max"})
          (void)in.summary[key].at(q).get<double>();
  });
  const std::string results_file = (dir / "results.jsonl").string();
  std::istringstream lines(io::read_file(dir / "results.jsonl"));
  std::size_t number = 0;
  for (std::string text; std::getline(lines, text);) {
    const std::string where = results_file + " line " + std::to_string(++number);
    const json l = parse_json(text, where);
    at_place(where, [&] {
      Point p;
      if (!l.at("index").is_number_unsigned())
        throw std::domain_error("index must be a case index");
      p.index = l.at("index").get<std::uint64_t>();
      p.n = param(l, "vehicles");
      if (l.contains("triggering_ratio_percent")) {
        const auto& r = l["triggering_ratio_percent"];
        if (!std::isfinite(p.n)) p.n = static_cast<double>(r.size());
        double sum = 0;
        for (const auto& x : r) sum += x.is_number() ? x.get<double>() : NAN;
        if (!r.empty()) p.ratio = sum / static_cast<double>(r.size());
      }
      p.s_sigma = param(l, "trigger.s_sigma");
      if (l.contains("params") && l["params"].contains("trigger.policy")) {
        p.policy = l["params"]["trigger.policy"].get<std::string>();
        expect_claim_id(p.policy);  // a policy name is made of what an id is made of
      }
      p.s_D = param(l, "trigger.s_D");
      if (l.contains("max_long_error") && l["max_long_error"].is_number())
        p.error = l["max_long_error"].get<double>();
      if (l.contains("min_inter_event_time") && l["min_inter_event_time"].is_number())
        p.interval = l["min_inter_event_time"].get<double>();
      // A diverged or invalid case's metrics cover the part that ran (a diverged run's error
      // can be 0 before it stopped): not points of the trade-off, nor of its Pareto front.
      if (!l.contains("status") || !l["status"].is_string() || l["status"] != "ok")
        p.ratio = p.error = p.interval = NAN;
      if (l.contains("claims"))
        for (const auto& [id, c] : l["claims"].items()) {
          expect_claim_id(id);
          expect_count(c, "asserted");
          if (c.at("asserted").get<int>() > 0) p.pass[id] = c.at("pass").get<bool>();
        }
      in.pts.push_back(std::move(p));
    });
  }
  return in;
}

}  // namespace

std::vector<std::string> write_report(const fs::path& final_dir) {
  if (!fs::exists(final_dir / "summary.json") || !fs::exists(final_dir / "results.jsonl"))
    throw core::InputError("--report", "'" + final_dir.string() +
                                           "' holds no finished sweep (summary.json and "
                                           "results.jsonl are written when every case is done)");
  Inputs in = read_inputs(final_dir);
  const json& summary = in.summary;
  std::vector<Point>& pts = in.pts;
  const Staging staging(final_dir);
  const fs::path& dir = staging.path();
  mark_pareto(pts);
  std::vector<std::string> written;
  auto nan = [](double x) {
    return std::isfinite(x) ? fmt::format("{:.9g}", x) : std::string("NaN");
  };
  // The policies the sweep varies (none: one series), in name order; column 9 of
  // report_cases.dat is a case's index into them.
  std::vector<std::string> policies;
  for (const Point& p : pts)
    if (!p.policy.empty() &&
        std::find(policies.begin(), policies.end(), p.policy) == policies.end())
      policies.push_back(p.policy);
  std::sort(policies.begin(), policies.end());
  const auto policy_index = [&](const Point& p) {
    const auto it = std::find(policies.begin(), policies.end(), p.policy);
    return it == policies.end() ? 0 : static_cast<int>(it - policies.begin());
  };
  {  // one row per case
    std::string t =
        "# index N s_sigma s_D mean_triggering_ratio_percent max_long_error_m "
        "min_inter_event_s pareto policy_index\n";
    for (const Point& p : pts)
      t += fmt::format("{} {} {} {} {} {} {} {} {}\n", p.index, nan(p.n), nan(p.s_sigma),
                       nan(p.s_D), nan(p.ratio), nan(p.error), nan(p.interval), p.pareto ? 1 : 0,
                       policy_index(p));
    io::write_file_atomic(dir / "report_cases.dat", t);
    written.push_back("report_cases.dat");
  }
  std::set<std::string> claim_ids;
  for (const Point& p : pts)
    for (const auto& [id, ok] : p.pass) claim_ids.insert(id);
  {  // pass rate per claim per N: one block per claim
    std::string t;
    for (const std::string& id : claim_ids) {
      std::map<double, std::pair<int, int>> by_n;
      for (const Point& p : pts)
        if (const auto it = p.pass.find(id); it != p.pass.end() && std::isfinite(p.n)) {
          ++by_n[p.n].second;
          by_n[p.n].first += it->second;
        }
      t += "# " + id + "\n";
      for (const auto& [n, c] : by_n) t += fmt::format("{} {}\n", n, 100.0 * c.first / c.second);
      t += "\n\n";
    }
    io::write_file_atomic(dir / "report_passrate.dat", t);
    written.push_back("report_passrate.dat");
  }
  const bool varied_sigma =
      std::any_of(pts.begin(), pts.end(), [](const Point& p) { return std::isfinite(p.s_sigma); });
  const bool varied_D =
      std::any_of(pts.begin(), pts.end(), [](const Point& p) { return std::isfinite(p.s_D); });
  std::vector<std::pair<std::string, std::string>> figures;  // (name, caption)
  const bool gnuplot = io::gnuplot_available();              // a shell call: asked once
  if (gnuplot) {
    // Room around autoscaled data, so that no point sits on the frame (periodic's 100 %).
    std::string gp =
        "set grid\nset key outside right\nset offsets graph 0.03, graph 0.03, graph "
        "0.05, graph 0.05\n";
    auto figure = [&](const std::string& name, const std::string& caption,
                      const std::string& body) {
      for (const char* ext : {"png", "svg"}) {
        gp += std::string(ext) == "png" ? "set terminal pngcairo size 1000,600 font ',11'\n"
                                        : "set terminal svg size 1000,600 font 'sans,11'\n";
        gp += fmt::format("set output '{}.{}'\n{}set output\n", name, ext, body);
        written.push_back(name + "." + ext);
      }
      figures.emplace_back(name, caption);
    };
    // One series per policy (each its colour), or one when the sweep does not vary it;
    // using_x/using_y are columns or expressions of report_cases.dat.
    const auto by_policy = [&](const std::string& using_x, const std::string& using_y,
                               const std::string& style) {
      std::string series;
      const std::size_t k_max = std::max<std::size_t>(policies.size(), 1);
      for (std::size_t k = 0; k < k_max; ++k)
        series += fmt::format(
            "{}'report_cases.dat' using {}:($9 == {} ? {} : 1/0) with points {} lt {} title '{}' "
            "noenhanced",
            k ? ", " : "", using_x, k, using_y, style, k + 1,
            policies.empty() ? "case" : policies[k]);
      return series;
    };
    // N is a whole number: a tick per vehicle count where they fit, and half a vehicle of room
    // either side, so that no point sits on the frame.
    double n_lo = INFINITY, n_hi = -INFINITY;
    for (const Point& p : pts)
      if (std::isfinite(p.n)) n_lo = std::min(n_lo, p.n), n_hi = std::max(n_hi, p.n);
    const std::string n_axis =
        !std::isfinite(n_lo)
            ? std::string()
            : fmt::format("set xrange [{}:{}]\n{}", n_lo - 0.5, n_hi + 0.5,
                          n_hi - n_lo <= 20 ? "set xtics 1\n" : "set format x '%.0f'\n");
    const std::string n_axis_reset = "set autoscale x\nset xtics autofreq\nset format x '% h'\n";
    if (!claim_ids.empty()) {
      // The claims side by side at each N (a fraction of a vehicle apart, a marker each): lines
      // at 100 % and 0 % would otherwise hide each other.
      std::string pr =
          "set title 'Pass rate per claim against the number of vehicles'\nset xlabel "
          "'vehicles N'\nset ylabel 'cases passed [%]'\nset yrange [-5:105]\n" +
          n_axis + "plot ";
      const double k_count = static_cast<double>(claim_ids.size());
      const double step = std::min(0.6 / k_count, 0.12);
      int block = 0;
      for (const std::string& id : claim_ids) {
        pr += fmt::format(
            "{}'report_passrate.dat' index {} using ($1 + {:.4g}):2 with linespoints lt {} pt {} "
            "ps 1.2 title '{}' noenhanced",
            block ? ", " : "", block, (block - (k_count - 1) / 2) * step, block + 1, block % 12 + 1,
            id);
        ++block;
      }
      figure("report_pass_rate_vs_n",
             "Pass rate per claim against N (the claims side by side at each N, so that equal "
             "rates stay visible)",
             pr + "\nset autoscale y\n" + n_axis_reset);
    }
    const std::string policy_note = policies.empty() ? "" : ", one colour per policy";
    // gnuplot refuses a scatter with no defined point (every case diverged or was invalid):
    // such a figure is left out.
    const auto drawable = [&](double Point::*x, double Point::*y) {
      return std::any_of(pts.begin(), pts.end(), [&](const Point& p) {
        return std::isfinite(p.*x) && std::isfinite(p.*y) && (y != &Point::interval || p.*y > 0);
      });
    };
    if (varied_sigma && drawable(&Point::s_sigma, &Point::ratio))
      figure("report_ratio_vs_s_sigma", "Triggering ratio against s_σ" + policy_note,
             "set title 'Mean triggering ratio per case against s_{σ}'\nset xlabel "
             "'s_{σ}'\nset ylabel 'triggers [% of samples]'\nplot " +
                 by_policy("3", "$5", "pt 7 ps 0.8") + "\n");
    if (varied_D && drawable(&Point::s_D, &Point::ratio))
      figure("report_ratio_vs_s_d", "Triggering ratio against s_D" + policy_note,
             "set title 'Mean triggering ratio per case against s_D'\nset xlabel 's_D [m/s^2]'\n"
             "set ylabel 'triggers [% of samples]'\nplot " +
                 by_policy("4", "$5", "pt 7 ps 0.8") + "\n");
    if (drawable(&Point::n, &Point::interval))
      figure("report_min_interval_vs_n", "Min inter-event time against N" + policy_note,
             "set title 'Minimum inter-event time per case against N'\nset xlabel 'vehicles N'\n"
             "set ylabel 'min inter-event time [s]'\nset logscale y\n" +
                 n_axis + "plot " + by_policy("2", "$7", "pt 7 ps 0.8") + "\nunset logscale y\n" +
                 n_axis_reset);
    if (drawable(&Point::ratio, &Point::error))
      figure(
          "report_tradeoff",
          "Triggering ratio against tracking error" + policy_note +
              "; the Pareto front circled, each labelled with its case index",
          "set title 'Trade-off: triggering ratio against tracking error'\nset xlabel 'mean "
          "triggering ratio [% of samples]'\nset ylabel 'max ultimate longitudinal error [m]'\n"
          "plot " +
              by_policy("5", "$6", "pt 7 ps 0.6") +
              ", 'report_cases.dat' using ($8 == 1 ? $5 : 1/0):6 with points pt 6 ps 1.8 lw 2 "
              "lc 'black' title 'Pareto-optimal', '' using ($8 == 1 ? $5 : 1/0):6:(sprintf('%d', "
              "$1)) with labels offset char 1.2,0.6 font ',9' notitle\n");
    io::write_file_atomic(dir / "report.gp", gp);
    written.push_back("report.gp");
    if (!io::run_gnuplot(dir, "report.gp", "report.gp.log"))
      throw std::runtime_error("gnuplot failed on the report's figures: " +
                               io::read_file(dir / "report.gp.log"));
  }
  // report.html: self-contained (the SVGs inline).
  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>platoon sweep report</title>\n"
      "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}"
      "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #999;"
      "padding:4px 10px;text-align:right}th{background:#eee}td.l{text-align:left}"
      "figure{margin:2em 0}</style></head><body>\n";
  h += fmt::format(
      "<h1>Sweep report: {}</h1>\n<p>{} cases: {} failing, {} diverged, {} invalid.</p>\n",
      html_escape(final_dir.filename().string()), summary.at("cases").get<std::size_t>(),
      summary.at("failing_cases").get<int>(), summary.at("diverged").get<int>(),
      summary.at("invalid").get<int>());
  // The spec as the sweep ran it (sweep.yaml), so the report says what was varied.
  if (std::error_code ec; fs::exists(final_dir / "sweep.yaml", ec))
    h += "<h2>Spec</h2>\n<pre>" + html_escape(io::read_file(final_dir / "sweep.yaml")) + "</pre>\n";
  // A case's YAML (the sweep writes one per failing case), linked where it exists.
  const auto case_link = [&](std::uint64_t index) {
    const std::string file = fmt::format("failing-case-{}.yaml", index);
    std::error_code ec;
    return fs::exists(final_dir / file, ec) ? fmt::format("<a href='{}'>{}</a>", file, index)
                                            : std::to_string(index);
  };
  h += "<h2>Claims</h2>\n<table><tr><th>claim</th><th class='l'>what it checks</th><th>cases</th>"
       "<th>passed</th><th>pass rate</th><th>worst margin</th><th>worst case</th>"
       "<th class='l'>quantity</th></tr>\n";
  for (const auto& [id, c] : summary.at("claims").items()) {
    const json& w = c.at("worst");
    const proofs::Claim* claim = proofs::claims().find(id);
    h += fmt::format(
        "<tr><td class='l'>{}</td><td class='l'>{}</td><td>{}</td><td>{}</td><td>{:.1f} %</td>"
        "<td>{}</td><td>{}</td><td class='l'>{}</td></tr>\n",
        html_escape(id), claim ? html_escape(std::string(claim->title())) : "(not registered here)",
        c.at("cases").get<int>(), c.at("passed").get<int>(),
        100.0 * c.at("pass_rate").get<double>(),
        w.contains("margin") && w.at("margin").is_number()
            ? fmt::format("{:.4g}", w.at("margin").get<double>())
            : "n/a",
        case_link(w.at("index").get<std::uint64_t>()),
        html_escape(w.at("what").get<std::string>()));
  }
  h += "</table>\n<h2>Distributions</h2>\n<table><tr><th class='l'>quantity</th><th>min</th>"
       "<th>5 %</th><th>median</th><th>95 %</th><th>max</th></tr>\n";
  for (const auto& [key, label] :
       {std::pair{"triggering_ratio_percent", "triggering ratio [% of samples, per vehicle]"},
        std::pair{"min_inter_event_time", "min inter-event time [s, per case]"}}) {
    if (!summary.contains(key) || summary.at(key).is_null()) continue;
    const json& q = summary.at(key);
    h += fmt::format(
        "<tr><td class='l'>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td>"
        "<td>{:.4g}</td><td>{:.4g}</td></tr>\n",
        label, q["min"].get<double>(), q["p05"].get<double>(), q["median"].get<double>(),
        q["p95"].get<double>(), q["max"].get<double>());
  }
  h += "</table>\n<p>The triggering ratio is a vehicle's triggers over its sample instants "
       "(N_trigger / N_total, as in Table 1). It can exceed 100 %: under <code>self</code>, "
       "<code>event</code> and <code>self+guard</code> with continuous timing a vehicle may "
       "trigger more than once between two samples.</p>\n";
  if (claim_ids.empty())
    h += "<p>No claim was checked on any case (<code>mode: metrics</code>): no pass rates, and "
         "no pass-rate figure.</p>\n";
  {  // the failing cases, linked to their YAML (the first 200: a sweep may have millions)
    std::string failing;
    std::size_t count = 0;
    for (const Point& p : pts)
      if (std::any_of(p.pass.begin(), p.pass.end(), [](const auto& c) { return !c.second; }))
        if (++count <= 200) failing += case_link(p.index) + " ";
    if (count > 200) failing += fmt::format("and {} more", count - 200);
    if (!failing.empty())
      h += "<p>Failing cases (each a scenario: <code>platoon verify failing-case-K.yaml</code>): " +
           failing + "</p>\n";
  }
  const auto pareto =
      std::count_if(pts.begin(), pts.end(), [](const Point& p) { return p.pareto; });
  h += fmt::format(
      "<p>{} Pareto-optimal cases (no other case has both a lower triggering ratio "
      "and a lower tracking error): ",
      pareto);
  for (const Point& p : pts)
    if (p.pareto) h += case_link(p.index) + " ";
  h += "</p>\n";
  h += detail::interactive_section(pts, claim_ids, [&](std::uint64_t index) {
    std::error_code ec;
    return fs::exists(final_dir / fmt::format("failing-case-{}.yaml", index), ec);
  });
  h += "<h2>Figures</h2>\n";
  if (!gnuplot) h += "<p>gnuplot is not installed: no figures.</p>\n";
  h += "<p>A figure none of whose cases has the values it plots (every case diverged or was "
       "invalid: their metrics cover only the part that ran) is left out.</p>\n";
  for (const auto& [name, caption] : figures) {
    std::string svg = io::read_file(dir / (name + ".svg"));
    if (const auto at = svg.find("<svg"); at != std::string::npos) svg = svg.substr(at);
    h += "<figure>" + svg + "<figcaption>" + html_escape(caption) + "</figcaption></figure>\n";
  }
  h += "</body></html>\n";
  io::write_file_atomic(dir / "report.html", h);
  written.push_back("report.html");
  // Every file is drawn: in place beside the sweep's, each by a rename within one folder.
  for (const std::string& name : written)
    if (std::error_code ec; fs::is_directory(final_dir / name, ec))
      throw core::InputError("--report", "'" + (final_dir / name).string() +
                                             "' is a directory; the report writes a file there");
  for (std::size_t k = 0; k < written.size(); ++k) {
    std::error_code ec;
    fs::rename(dir / written[k], final_dir / written[k], ec);
    if (ec) {  // the files already moved go too: no half report
      for (std::size_t m = 0; m < k; ++m) fs::remove(final_dir / written[m], ec);
      throw core::InputError(
          "--report", "cannot write '" + (final_dir / written[k]).string() + "': " + ec.message());
    }
  }
  return written;
}

}  // namespace platoon::sweep
