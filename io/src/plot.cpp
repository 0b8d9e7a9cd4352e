#include "platoon/io/plot.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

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

std::vector<std::string> write_plots(const std::filesystem::path& dir, const std::string& title,
                                     int n, double min_distance) {
  // Column of vehicle i's field k (k = 0 p_x, 1 p_y, 2 e_long, 3 e_lat, 4 dist) in formation.csv.
  auto col = [](int i, int k) { return 4 + 5 * (i - 1) + k; };
  std::string gp = "set datafile separator ','\nset grid\nset key outside right\n";
  std::vector<std::string> images;
  auto figure = [&](const std::string& name, const std::string& body) {
    for (const char* ext : {"png", "svg"}) {
      gp += std::string(ext) == std::string("png")
                ? "set terminal pngcairo size 1200,800 font ',11'\n"
                : "set terminal svg size 1200,800 dynamic font 'sans,11'\n";
      gp += fmt::format("set output '{}.{}'\n", name, ext);
      gp += body;
      gp += "unset multiplot\nset output\n";
      images.push_back(name + "." + ext);
    }
  };
  std::string a = fmt::format(
      "set multiplot layout 2,1 title \"Fig. 2(a) Longitudinal tracking - {}\"\n", title);
  a += "set xlabel 'time t [s]'\nset ylabel 'position p_x [m]'\nplot 'formation.csv' every ::1 "
       "using 1:2 with lines dt 2 lc 'black' title 'reference r_x'";
  for (int i = 1; i <= n; ++i)
    a += fmt::format(", '' every ::1 using 1:{} with lines title 'AV{}'", col(i, 0), i);
  a += "\nset ylabel 'longitudinal error [m]'\nset yrange [-1.5:1.5]\nplot ";
  for (int i = 1; i <= n; ++i)
    a += fmt::format("{}'formation.csv' every ::1 using 1:{} with lines title '{}'",
                     i > 1 ? ", " : "", col(i, 2),
                     i == 1 ? "AV1 - reference" : fmt::format("AV{} spacing error", i));
  a += "\nset autoscale y\n";
  figure("fig2a_longitudinal", a);

  std::string b = fmt::format("set title \"Fig. 2(b) Lateral tracking - {}\"\n", title);
  b += "set xlabel 'time t [s]'\nset ylabel 'lateral position p_y [m]'\nplot 'formation.csv' every "
       "::1 using 1:3 with lines dt 2 lc 'black' title 'reference lane r_y'";
  for (int i = 1; i <= n; ++i)
    b += fmt::format(", '' every ::1 using 1:{} with lines title 'AV{}'", col(i, 1), i);
  b += "\nunset title\n";
  figure("fig2b_lateral", b);

  std::string c = fmt::format("set title \"Fig. 2(c) Safe distances - {}\"\n", title);
  c += fmt::format(
      "set xlabel 'time t [s]'\nset ylabel 'distance to the vehicle ahead [m]'\nplot {} with lines "
      "dt 2 lc 'red' title 'min distance ({} m)'",
      min_distance, min_distance);
  for (int i = 2; i <= n; ++i)
    c += fmt::format(", 'formation.csv' every ::1 using 1:{} with lines title 'AV{}-AV{}'",
                     col(i, 4), i - 1, i);
  c += "\nunset title\n";
  figure("fig2c_safe_distances", c);

  std::string d = fmt::format("set title \"Fig. 3 Inter-event intervals - {}\"\n", title);
  d += "set xlabel 'time t [s]'\nset ylabel 'inter-event interval t_{k+1} - t_k [s]'\nset logscale "
       "y\nset format y '10^{%L}'\nplot ";
  for (int i = 1; i <= n; ++i)
    d += fmt::format(
        "{}'events.csv' every ::1 using 1:($2=={} ? $3 : 1/0) with points pt 7 ps 0.2 title 'AV{}'",
        i > 1 ? ", " : "", i, i);
  d += "\nunset logscale y\nset format y '% h'\nunset title\n";
  figure("fig3_intervals", d);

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
  const std::string cmd =
      fmt::format("cd '{}' && gnuplot plots.gp > gnuplot.log 2>&1", dir.string());
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("gnuplot failed; see " + (dir / "gnuplot.log").string());
  std::filesystem::remove(dir / "gnuplot.log");
  return images;
}

}  // namespace platoon::io
