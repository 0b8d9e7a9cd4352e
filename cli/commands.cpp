#include "commands.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>

#include "platoon/core/error.hpp"
#include "platoon/core/names.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/trigger_policy.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/plot.hpp"
#include "platoon/io/report.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/rt_executor/csv_sink.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/interrupt.hpp"
#include "platoon/rt_executor/metrics.hpp"
#include "run_support.hpp"

namespace platoon::cli {

namespace fs = std::filesystem;

ProgressLine::ProgressLine(std::string label, bool quiet)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()), quiet_(quiet) {}

ProgressLine::~ProgressLine() {
  if (shown_) std::cerr << "\n";
}

void ProgressLine::operator()(double t, double duration) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (quiet_ || wall < 2.0) return;  // short runs stay silent
  // On a terminal one line rewritten in place; in a log one line every 10 % of the run.
  const bool tty = ::isatty(2) != 0;
  const int decile = static_cast<int>(10.0 * t / duration);
  if (!tty && decile == last_decile_) return;
  last_decile_ = decile;
  shown_ = tty;
  // The time left, at the rate so far (a run's cost per simulated second changes little).
  const double left = t > 0 ? wall * (duration - t) / t : 0.0;
  std::cerr << fmt::format(
                   "{}[platoon] {}: t = {:.0f} / {:.0f} s ({:.0f}%), {:.1f} s wall, about {:.0f} s "
                   "left{}",
                   tty ? "\r" : "", label_, t, duration, 100.0 * t / duration, wall, left,
                   tty ? "   " : "\n")
            << std::flush;
}

void print_warnings(const core::Scenario& s) {
  for (const std::string& w : core::scenario_warnings(s))
    std::cerr << "platoon: warning: " << w << "\n";
}

void require_consent(const core::WorkEstimate& w, double runs, bool yes, int jobs) {
  const double seconds = w.seconds * runs / std::max(1, jobs);
  if (yes || !(seconds > kConsentSeconds)) return;
  core::WorkEstimate all = w;
  all.vehicle_samples *= runs;
  all.link_samples *= runs;
  all.seconds = seconds;
  throw core::InputError(
      "--yes",
      fmt::format("this is estimated at {}{} on the reference machine, more than {:.0f} "
                  "min (docs/scenario-format.md \"Long runs\"): pass --yes to run it, "
                  "or shorten duration, raise measurement.T or use fewer vehicles or links",
                  all.text(), runs > 1 ? fmt::format(" ({:.0f} runs)", runs) : "",
                  kConsentSeconds / 60));
}

std::string parse_policy(const std::string& name, const std::string& option) {
  return std::string(core::trigger_policies().get(name, option).name());
}

MetricsRun run_metrics(const core::Scenario& s, const std::string& label, bool quiet) {
  ProgressLine progress(label, quiet);
  rt::ExecutorOptions opts;
  opts.progress = std::ref(progress);
  rt::Executor ex(s, opts);
  MetricsRun r;
  rt::MetricsSink metrics;
  r.result = ex.run(metrics);
  r.metrics = metrics.metrics();
  return r;
}

namespace {

int run_compare(const RunOptions& o, const core::Scenario& base) {
  std::vector<io::CompareRow> rows;
  for (const std::string& name : o.compare) {
    core::Scenario s = base;
    s.trigger.policy = parse_policy(name, "--compare");
    MetricsRun r = run_metrics(s, base.name + " / " + name, o.quiet);
    rows.push_back({name, r.result, r.metrics});
  }
  const fs::path dir = o.out.empty() ? fs::path("out") / (base.name + "-compare") : fs::path(o.out);
  io::OutputDir out(dir, "compare.json");
  out.write_file("compare.json", io::compare_json(base, rows).dump(2) + "\n");
  rt::throw_if_interrupted();  // a signal during the writing: do not commit
  out.commit();
  if (!o.quiet) std::cout << io::format_compare(base, rows);
  std::cout << "wrote " << (dir / "compare.json").string() << "\n";
  int code = 0;
  for (const auto& row : rows)
    if (row.result.divergence) {
      std::cerr << fmt::format("platoon: {} DIVERGED and was stopped: {}\n", row.policy,
                               row.result.divergence->message());
      code = 3;
    }
  return code;
}

}  // namespace

int cmd_run(const RunOptions& o) {
  const core::Scenario s = io::load_scenario(o.scenario, o.overrides);
  print_warnings(s);
  for (const std::string& name : o.compare) parse_policy(name, "--compare");  // before asking
  require_consent(core::estimate_work(s),
                  o.compare.empty() ? 1.0 : static_cast<double>(o.compare.size()), o.yes);
  if (!o.compare.empty()) return run_compare(o, s);
  const std::string yaml = io::to_yaml_string(s);
  const fs::path dir = o.out.empty() ? fs::path("out") / s.name : fs::path(o.out);

  io::OutputDir out(dir, "summary.json");
  std::ofstream traj(out.path("trajectories.csv"), std::ios::binary),
      events(out.path("events.csv"), std::ios::binary),
      formation(out.path("formation.csv"), std::ios::binary);
  rt::MetricsSink metrics;
  rt::CsvSink csv(&traj, &events);
  io::FormationCsvSink form(formation);
  rt::SinkList sinks;
  sinks.add(metrics);
  sinks.add(csv);
  sinks.add(form);

  ProgressLine progress(s.name, o.quiet);
  rt::ExecutorOptions opts;
  opts.realtime = o.realtime;
  opts.progress = std::ref(progress);
  rt::Executor ex(s, opts);
  const rt::RunResult r = ex.run(sinks);
  for (std::ofstream* f : {&traj, &events, &formation}) {
    errno = 0;
    f->close();
    // A stream keeps no error code; errno still holds the last write's (EFBIG under ulimit -f,
    // ENOSPC on a full disk) when the C library left it.
    if (!*f)
      throw std::runtime_error("cannot write the CSV outputs in " + out.dir().string() +
                               (errno != 0 ? std::string(": ") + std::strerror(errno) : ""));
  }
  out.write_file("summary.json", io::summary_json(s, yaml, r, metrics.metrics()).dump(2) + "\n");
  out.write_file("scenario.yaml", yaml);
  if (r.realtime.enabled)
    out.write_file("realtime.json", io::realtime_json(r.realtime).dump(2) + "\n");

  std::string plot_note;
  if (o.plot) {
    if (!io::gnuplot_available()) {
      plot_note =
          "gnuplot not found: no plots drawn (the CSVs are written; install gnuplot-nox and run "
          "`platoon plot " +
          dir.string() + "`)";
    } else {
      // A figure gnuplot cannot draw costs the figures, not the run: the outputs are kept.
      try {
        const auto images =
            io::write_plots(out.dir(), fmt::format("{} ({})", s.name, s.trigger.policy),
                            static_cast<int>(s.vehicles.size()), s.metrics.min_distance);
        plot_note = fmt::format("plots: {} images in {}", images.size(), dir.string());
      } catch (const std::runtime_error& e) {
        plot_note = fmt::format(
            "platoon: warning: no plots drawn ({}); the run's files are "
            "written, `platoon plot {}` retries",
            e.what(), dir.string());
      }
    }
  }
  rt::throw_if_interrupted();  // a signal during the writing: do not commit
  out.commit();

  if (!o.quiet) {
    // Under a policy with no events (continuous) there are no updates to count or intervals.
    if (core::trigger_policy(s.trigger.policy).continuous())
      std::cout << fmt::format(
          "No events ({}, policy {}): the law is evaluated at every instant; Table 1 and the "
          "inter-event intervals do not apply\n\n{}\n",
          s.name, s.trigger.policy, io::format_tracking(s, metrics.metrics()));
    else
      std::cout << io::format_table1(s, r) << "\n"
                << io::format_tracking(s, metrics.metrics()) << "\n"
                << io::format_intervals(metrics.metrics()) << "\n";
    std::cout << fmt::format(
        "fingerprint {}  events {}  wall {:.3f} s  ({:.0f} simulated s per wall s)\n",
        io::hex64(r.fingerprint), r.events, r.wall_seconds, s.duration / r.wall_seconds);
    if (r.realtime.enabled) {
      const rt::LatencySummary late = r.realtime.lateness.summary(),
                               compute = r.realtime.compute.summary();
      std::cout << fmt::format(
          "real time x{}: lateness p50 {:.0f} ns p99 {:.0f} ns max {:.0f} ns; trigger compute p50 "
          "{:.0f} ns p99 {:.0f} ns max {:.0f} ns (of which integration p50 {:.0f} ns, sinks p50 "
          "{:.0f} ns); deadline misses {}\n",
          r.realtime.options.speed, late.p50, late.p99, late.max, compute.p50, compute.p99,
          compute.max, r.realtime.integration.summary().p50, r.realtime.sinks.summary().p50,
          r.realtime.deadline_misses);
    }
  }
  if (!plot_note.empty()) std::cerr << plot_note << "\n";
  for (const std::string& w : r.realtime.warnings) std::cerr << "platoon: warning: " << w << "\n";
  std::cout << "wrote " << dir.string()
            << "/{trajectories.csv, events.csv, formation.csv, summary.json, scenario.yaml"
            << (r.realtime.enabled ? ", realtime.json" : "") << "}\n";
  if (r.divergence) {
    std::cerr << fmt::format(
        "platoon: the run DIVERGED and was stopped: {}\n  the outputs in {} cover t = 0 to {} s "
        "only (summary.json: \"status\": \"diverged\")\n",
        r.divergence->message(), dir.string(), r.end_time);
    return 3;
  }
  return 0;
}

int cmd_show_config(const ShowOptions& o) {
  std::cout << io::to_yaml_string(io::load_scenario(o.scenario, o.overrides));
  return 0;
}

int cmd_scenarios() {
  for (const auto& n : core::builtin_scenario_names()) {
    const core::Scenario s = core::builtin_scenario(n);
    std::cout << fmt::format(
        "{:<14} {} vehicles, {} s, controller {} on {}, topology {}, policy {}\n", n,
        s.vehicles.size(), s.duration, s.controller.family, s.plant.kind,
        core::to_string(s.topology.kind), s.trigger.policy);
  }
  std::cout << "cacc-string-N  cacc-string with N vehicles, N in [2, 1000]\n";
  return 0;
}

std::filesystem::path json_output_path(const std::string& given,
                                       const std::filesystem::path& fallback) {
  namespace fs = std::filesystem;
  const fs::path path = given.empty() ? fallback : fs::path(given);
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw core::InputError("--json",
                           "cannot create '" + path.parent_path().string() + "': " + ec.message());
  if (!io::is_plain_file_name(path.filename().string()))
    throw core::InputError("--json", "'" + path.string() + "' does not name a file");
  return path;
}

int interrupted_exit_code() noexcept {
  const int signal = rt::interrupt_request().load(std::memory_order_relaxed);
  return 128 + (signal > 0 ? signal : SIGINT);
}

namespace {
std::string range_text(const core::Parameter& p) {
  const std::string r = fmt::format("{}{}, {}{}", p.lo_open ? "(" : "[", core::number_text(p.lo),
                                    core::number_text(p.hi), p.hi_open ? ")" : "]");
  if (p.kind == core::ParameterKind::pair) return r + " each";
  if (p.kind == core::ParameterKind::matrix) return r + " each entry";
  if (p.kind == core::ParameterKind::integer) return r + ", whole";
  return r;
}
std::string default_text(const core::Parameter& p) {
  if (p.kind == core::ParameterKind::matrix) return "none";
  if (p.kind == core::ParameterKind::pair)
    return fmt::format("[{}, {}]", core::number_text(p.default_value[0]),
                       core::number_text(p.default_value[1]));
  return core::number_text(p.default_value[0]);
}
}  // namespace

int cmd_parameters(bool markdown) {
  const auto& all = core::declared_parameters();
  if (markdown) {
    std::cout << "| field | unit | range | default | meaning | declared by |\n"
                 "|---|---|---|---|---|---|\n";
    for (const core::DeclaredParameter& d : all) {
      const core::Parameter& p = *d.parameter;
      std::cout << fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", d.path,
                               p.unit.empty() ? "–" : p.unit, range_text(p), default_text(p),
                               p.meaning, d.owners);
    }
    return 0;
  }
  for (const core::DeclaredParameter& d : all) {
    const core::Parameter& p = *d.parameter;
    std::cout << fmt::format("{:<26} {:>10}  {} {}  ({}): {}\n", d.path, default_text(p),
                             range_text(p), p.unit, d.owners, p.meaning);
  }
  return 0;
}

int cmd_plot(const std::string& dir) {
  const fs::path d(dir);
  for (const char* f : {"formation.csv", "events.csv", "scenario.yaml"})
    if (!fs::exists(d / f))
      throw core::InputError(
          "dir", "'" + (d / f).string() + "' not found: is this a `platoon run` output directory?");
  if (!io::gnuplot_available())
    throw core::InputError("plot", "gnuplot not found (install gnuplot-nox)");
  const core::Scenario s = io::load_scenario((d / "scenario.yaml").string());
  const auto images = io::write_plots(d, fmt::format("{} ({})", s.name, s.trigger.policy),
                                      static_cast<int>(s.vehicles.size()), s.metrics.min_distance);
  for (const auto& i : images) std::cout << (d / i).string() << "\n";
  return 0;
}

}  // namespace platoon::cli
