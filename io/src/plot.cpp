#include "platoon/io/plot.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "platoon/rt_executor/rows.hpp"

namespace platoon::io {

void FormationCsvSink::on_start(const rt::RunView& v) {
  const auto columns = rt::formation_columns(v.vehicles.size());
  for (std::size_t c = 0; c < columns.size(); ++c) out_ << (c ? "," : "") << columns[c];
  out_ << "\n";
}

void FormationCsvSink::on_record(const rt::RunView& v) {
  row_.clear();
  rt::formation_row(v, row_);
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "{:.6f}", v.t);
  for (double x : row_) fmt::format_to(std::back_inserter(b), ",{:.9g}", x);
  b.push_back('\n');
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
}

bool gnuplot_available() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

bool run_gnuplot(const std::filesystem::path& dir, const std::string& script,
                 const std::string& log) {
  // One word for /bin/sh: single-quoted, a quote inside as '\''.
  std::string quoted = "'";
  for (const char c : dir.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  const std::string cmd = "cd " + quoted + " && gnuplot " + script + " > " + log + " 2>&1";
  return std::system(cmd.c_str()) == 0;
}

namespace {

// Whether any vehicle or the reference moves laterally (formation.csv's r_y and p_y columns
// change): a family without a lateral law (the CACC) leaves Fig. 2(b) empty, so it is not drawn.
bool has_lateral_motion(const std::filesystem::path& csv, int n) {
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return false;
  const int width = 3 + 5 * n;  // t, r_x, r_y, then 5 per vehicle
  std::vector<bool> lateral(static_cast<std::size_t>(width), false);
  lateral[2] = true;  // 0-based: r_y, then p_y of each vehicle
  for (int i = 1; i <= n; ++i) lateral[static_cast<std::size_t>(4 + 5 * (i - 1))] = true;
  std::vector<double> first, row;
  while (std::getline(in, line)) {
    row.clear();
    std::size_t pos = 0;
    for (int c = 0; pos <= line.size() && c < width; ++c) {
      const std::size_t next = std::min(line.find(',', pos), line.size());
      if (lateral[static_cast<std::size_t>(c)])
        row.push_back(std::strtod(line.c_str() + pos, nullptr));
      pos = next + 1;
    }
    if (first.empty())
      first = row;
    else if (row != first)
      return true;
  }
  return false;
}

// What Fig. 3 marks per vehicle: its shortest interval (summary.json) and C1's bound, when the
// folder holds a verify.json of the same run (`platoon verify --json DIR/verify.json`: the
// same fingerprint), which is where the bound is computed. The files are the user's: a field
// of the wrong type, or one that is missing, means no mark, never an error.
struct IntervalMarks {
  double min = NAN, min_at = NAN, c1_bound = NAN;
  std::string c1_basis;
};
struct RunMarks {
  std::vector<IntervalMarks> vehicles;
  double end_time = NAN;  // s, summary.json's: every Fig. 3 panel spans [0, end_time]
};
// The basis C1 names ("tau_rule", "T_p"): it goes into gnuplot's script, so only a name.
bool is_basis_name(const std::string& s) {
  return !s.empty() && s.size() <= 32 &&
         s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") ==
             std::string::npos;
}
RunMarks interval_marks(const std::filesystem::path& dir, int n) {
  using nlohmann::json;
  RunMarks out;
  out.vehicles.resize(static_cast<std::size_t>(n));
  std::vector<IntervalMarks>& marks = out.vehicles;
  const auto number = [](const json& j, const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
  };
  const auto text = [](const json& j, const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                                                  : std::string();
  };
  std::string fingerprint;
  if (std::ifstream f(dir / "summary.json"); f) {
    const json sj = json::parse(f, nullptr, false);
    if (sj.is_object() && sj.contains("vehicles") && sj["vehicles"].is_array()) {
      fingerprint = text(sj, "fingerprint");
      out.end_time = number(sj, "end_time");
      for (std::size_t i = 0; i < marks.size() && i < sj["vehicles"].size(); ++i) {
        marks[i].min = number(sj["vehicles"][i], "interval_min");
        marks[i].min_at = number(sj["vehicles"][i], "interval_min_at");
      }
    }
  }
  if (std::ifstream f(dir / "verify.json"); f && !fingerprint.empty()) {
    const json vj = json::parse(f, nullptr, false);
    if (vj.is_object() && text(vj, "fingerprint") == fingerprint && vj.contains("verdicts") &&
        vj["verdicts"].is_array())
      for (const json& v : vj["verdicts"]) {
        const std::string who = text(v, "vehicle");  // "AV3"
        if (text(v, "claim") != "C1" || who.rfind("AV", 0) != 0) continue;
        const int i = std::atoi(who.c_str() + 2);
        if (i < 1 || i > n) continue;
        marks[static_cast<std::size_t>(i - 1)].c1_bound = number(v, "bound");
        const std::string detail = text(v, "detail");  // "bound = tau_rule; ..."
        const std::size_t eq = detail.find("bound = ");
        if (eq == std::string::npos) continue;
        const std::string basis = detail.substr(eq + 8, detail.find(';', eq) - eq - 8);
        if (is_basis_name(basis)) marks[static_cast<std::size_t>(i - 1)].c1_basis = basis;
      }
  }
  return out;
}

// An interval in the unit that reads best on Fig. 3.
std::string interval_text(double s) {
  if (s < 1e-3) return fmt::format("{:.3g} µs", s * 1e6);
  if (s < 1.0) return fmt::format("{:.3g} ms", s * 1e3);
  return fmt::format("{:.3g} s", s);
}

}  // namespace

std::vector<std::string> write_plots(const std::filesystem::path& dir, const std::string& title,
                                     int n, double min_distance) {
  // Column of vehicle i's field k (k = 0 p_x, 1 p_y, 2 e_long, 3 e_lat, 4 dist) in formation.csv.
  auto col = [](int i, int k) { return 4 + 5 * (i - 1) + k; };
  // Ten colours that stay apart (matplotlib's tab10), cycled: gnuplot's own eight include
  // black, the reference's colour, and two blues that read as one.
  std::string gp = "set datafile separator ','\nset grid\nset key outside right\n";
  constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                      "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  for (int k = 0; k < 10; ++k)
    gp += fmt::format("set linetype {} lc rgb '{}' lw 1.5\n", k + 1, kColours[k]);
  gp += "set linetype cycle 10\n";
  std::vector<std::string> images;
  auto figure = [&](const std::string& name, const std::string& body, int height = 800) {
    for (const char* ext : {"png", "svg"}) {
      gp += std::string(ext) == std::string("png")
                ? fmt::format("set terminal pngcairo size 1200,{} font ',11'\n", height)
                : fmt::format("set terminal svg size 1200,{} dynamic font 'sans,11'\n", height);
      gp += fmt::format("set output '{}.{}'\n", name, ext);
      gp += body;
      gp += "unset multiplot\nset output\n";
      images.push_back(name + "." + ext);
    }
  };
  // Vehicle i is linetype i in every figure and panel (its colour does not change between
  // them); the panels of a figure share their margins, so their time axes line up.
  const std::string aligned = "set lmargin at screen 0.09\nset rmargin at screen 0.80\n";
  const std::string unaligned = "unset lmargin\nunset rmargin\n";

  std::string a =
      fmt::format("set multiplot layout 2,1 title \"Fig. 2(a) Longitudinal tracking - {}\"\n{}",
                  title, aligned);
  a += "set xlabel 'time t [s]'\nset ylabel 'position p_x [m]'\nplot 'formation.csv' every ::1 "
       "using 1:2 with lines dt 2 lc 'black' title 'reference r_x'";
  for (int i = 1; i <= n; ++i)
    a += fmt::format(", '' every ::1 using 1:{} with lines lt {} title 'AV{}'", col(i, 0), i, i);
  // The error axis is symmetric about 0 and as large as the largest error of the run (a CACC's
  // centimetres are not drawn flat on the paper's ±1.5 m).
  a += fmt::format(
      "\nerror_max = 0\ndo for [i = 1:{}] {{\n  stats 'formation.csv' every ::1 using "
      "(abs(column({} + 5 * (i - 1)))) nooutput\n  if (STATS_max > error_max) {{ error_max = "
      "STATS_max }}\n}}\nif (error_max <= 0) {{ error_max = 1e-3 }}\n"
      "set yrange [-1.05 * error_max:1.05 * error_max]\n",
      n, col(1, 2));
  a += "set ylabel 'longitudinal error [m]'\nplot ";
  for (int i = 1; i <= n; ++i)
    a += fmt::format("{}'formation.csv' every ::1 using 1:{} with lines lt {} title '{}'",
                     i > 1 ? ", " : "", col(i, 2), i,
                     i == 1 ? "AV1 - reference" : fmt::format("AV{} spacing error", i));
  a += "\nset autoscale y\n" + unaligned;
  figure("fig2a_longitudinal", a);

  if (has_lateral_motion(dir / "formation.csv", n)) {
    std::string b = fmt::format("set title \"Fig. 2(b) Lateral tracking - {}\"\n", title);
    b += "set xlabel 'time t [s]'\nset ylabel 'lateral position p_y [m]'\nplot 'formation.csv' "
         "every ::1 using 1:3 with lines dt 2 lc 'black' title 'reference lane r_y'";
    for (int i = 1; i <= n; ++i)
      b += fmt::format(", '' every ::1 using 1:{} with lines lt {} title 'AV{}'", col(i, 1), i, i);
    b += "\nunset title\n";
    figure("fig2b_lateral", b);
  }

  // From 0, so that the minimum distance's line is inside the frame, not on it.
  std::string c = fmt::format("set title \"Fig. 2(c) Safe distances - {}\"\n", title);
  c += fmt::format(
      "set xlabel 'time t [s]'\nset ylabel 'distance to the vehicle ahead [m]'\n"
      "set yrange [0:*]\nset offsets 0, 0, graph 0.05, 0\nplot {} with lines "
      "dt 2 lw 2 lc 'red' title 'min distance ({} m)'",
      min_distance, min_distance);
  for (int i = 2; i <= n; ++i)
    c += fmt::format(", 'formation.csv' every ::1 using 1:{} with lines lt {} title 'AV{}-AV{}'",
                     col(i, 4), i, i - 1, i);
  c += "\nunset title\nset autoscale y\nset offsets 0, 0, 0, 0\n";
  figure("fig2c_safe_distances", c);

  // Fig. 3: one panel per vehicle (up to 8; a larger platoon shares one), each vehicle's
  // shortest interval marked and labelled, and C1's bound where verify.json has it.
  const RunMarks run_marks = interval_marks(dir, n);
  const std::vector<IntervalMarks>& marks = run_marks.vehicles;
  const bool panels = n <= 8;
  std::string d =
      "set xlabel 'time t [s]'\nset logscale y\nset format y '10^{%L}'\n"
      "set key outside right top Left reverse\n";
  // The panels share the run's time span (autoscaled, each would have its own).
  if (std::isfinite(run_marks.end_time) && run_marks.end_time > 0)
    d += fmt::format("set xrange [0:{:.9g}]\n", run_marks.end_time);
  d += panels ? fmt::format(
                    "set multiplot layout {},1 title \"Fig. 3 Inter-event intervals - "
                    "{}\"\n{}set ylabel 'interval [s]'\n",
                    n, title, "set lmargin at screen 0.09\nset rmargin at screen 0.74\n")
              : fmt::format(
                    "set title \"Fig. 3 Inter-event intervals - {}\"\nset ylabel "
                    "'inter-event interval t_{{k+1}} - t_k [s]'\n",
                    title);
  std::string series;
  for (int i = 1; i <= n; ++i) {
    const IntervalMarks& m = marks[static_cast<std::size_t>(i - 1)];
    // A vehicle that never triggered twice has no interval: its panel says so (gnuplot refuses
    // a plot whose every point is undefined).
    const bool has_intervals = std::isfinite(m.min) && m.min > 0;
    std::string one;
    if (has_intervals) {
      one = fmt::format(
          "'events.csv' every ::1 using 1:($2=={} ? $3 : 1/0) with points lt {} pt 7 ps 0.3 "
          "title 'AV{}'",
          i, i, i);
      if (std::isfinite(m.min_at)) {
        d += fmt::format("$min{} << EOD\n{:.9g},{:.9g}\nEOD\n", i, m.min_at, m.min);
        one += fmt::format(
            ", $min{} using 1:2 with points pt 6 ps 2.5 lw 2 lc {} title 'AV{} min {} at {:.3g} "
            "s'",
            i, panels ? std::string("'black'") : fmt::format("{}", i), i, interval_text(m.min),
            m.min_at);
      }
      if (std::isfinite(m.c1_bound) && m.c1_bound > 0)
        one += fmt::format(
            ", {:.9g} with lines dt 2 lw 2 lc 'red' title 'C1 bound ({}) {}' noenhanced",
            m.c1_bound, m.c1_basis.empty() ? "policy" : m.c1_basis, interval_text(m.c1_bound));
    }
    if (panels) {  // the time axis is labelled once, under the last panel
      d += fmt::format("set xlabel '{}'\n", i == n ? "time t [s]" : "");
      d += has_intervals ? "plot " + one + "\n"
                         : fmt::format(
                               "set yrange [1e-6:1]\nset label 9 'AV{}: no inter-event interval' "
                               "at graph 0.5, graph 0.5 center\nplot 10 notitle\nunset label 9\n"
                               "set autoscale y\n",
                               i);
    } else if (has_intervals) {
      series += (series.empty() ? "" : ", ") + one;
    }
  }
  if (!panels) d += "plot " + (series.empty() ? std::string("10 notitle") : series) + "\n";
  d += "unset logscale y\nset format y '% h'\nunset title\nset key outside right top noreverse "
       "Right\nset autoscale x\n" +
       unaligned;
  figure("fig3_intervals", d, panels ? std::max(800, 200 * n) : 800);

  // A paced run (docs/realtime.md): wake-up lateness per event kind from realtime.json, one
  // data block per kind in realtime_lateness.dat (bin lower edge µs, count).
  if (std::filesystem::exists(dir / "realtime.json")) {
    const nlohmann::json rt = nlohmann::json::parse(std::ifstream(dir / "realtime.json"));
    std::ofstream dat(dir / "realtime_lateness.dat");
    std::string e = fmt::format(
        "set title \"Wake-up lateness per event kind (real time x{}) - {}\"\nset xlabel 'lateness "
        "[us] (1 us bins)'\nset ylabel 'events'\nset datafile separator whitespace\nset logscale "
        "xy\n"
        "set format y '10^{{%L}}'\n"
        "plot ",
        rt["speed"].get<double>(), title);
    int block = 0;
    for (const auto& [kind, h] : rt["histograms"]["lateness_by_kind"].items()) {
      const double width_us = h["bin_width_ns"].get<double>() / 1000.0;
      dat << "# " << kind << "\n";
      for (const auto& b : h["bins"])  // log x: the 0 µs bin is drawn at its centre
        dat << fmt::format("{} {}\n", std::max(b[0].get<double>() / 1000.0, width_us / 2),
                           b[1].get<std::uint64_t>());
      if (h["overflow"].get<std::uint64_t>() != 0)
        dat << fmt::format("{} {}\n", h["overflow_from_ns"].get<double>() / 1000.0,
                           h["overflow"].get<std::uint64_t>());
      dat << "\n\n";
      e += fmt::format(
          "{}'realtime_lateness.dat' index {} using 1:2 with linespoints pt 7 ps 0.4 "
          "title '{}'",
          block > 0 ? ", " : "", block, kind);
      ++block;
    }
    e += "\nunset logscale xy\nset format y '% h'\nset datafile separator ','\nunset title\n";
    if (!dat) throw std::runtime_error("cannot write " + (dir / "realtime_lateness.dat").string());
    if (block > 0) figure("fig_realtime_lateness", e);
  }

  {
    std::ofstream f(dir / "plots.gp");
    f << gp;
    if (!f) throw std::runtime_error("cannot write " + (dir / "plots.gp").string());
  }
  if (!run_gnuplot(dir, "plots.gp", "gnuplot.log"))
    throw std::runtime_error("gnuplot failed; see " + (dir / "gnuplot.log").string());
  std::filesystem::remove(dir / "gnuplot.log");
  return images;
}

}  // namespace platoon::io
