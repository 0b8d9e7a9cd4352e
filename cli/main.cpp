// `platoon`: thin command-line front end. Parses, calls io / rt_executor / proofs_numeric,
// prints. Exit codes: 0 success, 2 bad input, 1 internal failure, 3 a verified claim failed.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "platoon/core/controller_family.hpp"
#include "platoon/core/error.hpp"
#include "platoon/core/isa.hpp"
#include "platoon/core/names.hpp"
#include "platoon/core/trigger_policy.hpp"
#include "platoon/proofs_numeric/certified_loop.hpp"
#include "platoon/proofs_numeric/claim.hpp"
#include "platoon/rt_executor/integrator.hpp"
#include "platoon/rt_executor/interrupt.hpp"
#include "platoon/sweep/runner.hpp"
#include "validators.hpp"

namespace {
// SIGINT/SIGTERM ask every run to stop (it unwinds, removing its temporary output folder);
// SA_RESETHAND makes a second signal end the process at once.
extern "C" void request_stop(int signal) {
  platoon::rt::interrupt_request().store(signal, std::memory_order_relaxed);
}
void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = request_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG instead of ending the process:
  // the error is reported like a full disk, and the temporary outputs are removed.
  signal(SIGXFSZ, SIG_IGN);
}
// After CLI11 refused an argument it did not expect: for each unknown option of the chosen
// subcommand (or an unknown subcommand) the closest known one, as "did you mean" lines.
std::string did_you_mean(CLI::App& app, int argc, char** argv) {
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  std::vector<std::string> known;
  if (chosen.empty()) {
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      known.push_back(sub->get_name());
  } else {
    for (const CLI::Option* opt : chosen.front()->get_options())
      for (const std::string& l : opt->get_lnames()) known.push_back("--" + l);
  }
  const std::vector<std::string_view> names(known.begin(), known.end());
  std::string hints;
  for (int i = 1; i < argc; ++i) {
    std::string token(argv[i]);
    if (chosen.empty() ? token.rfind('-', 0) == 0 : token.rfind("--", 0) != 0) continue;
    token = token.substr(0, token.find('='));
    if (std::find(known.begin(), known.end(), token) != known.end()) continue;
    const std::string near = platoon::core::closest_name(token, names);
    if (!near.empty()) hints += fmt::format("'{}': did you mean '{}'?\n", token, near);
  }
  return hints;
}
}  // namespace

int main(int argc, char** argv) {
  install_stop_handlers();
  CLI::App app{
      "platoon: self-triggered NN-adaptive observer-based platoon control - simulate and verify"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every subcommand");
  // Names come from the registries, so a newly registered policy, claim or integrator appears
  // in the help without an edit here.
  const std::string policies = platoon::core::join_names(platoon::core::trigger_policies().names());
  const std::string claim_ids = platoon::core::join_names(platoon::proofs::claims().names());
  const auto help_of = [](const auto& registry) {
    std::string h;
    for (const auto* e : registry.all()) h += fmt::format("\n  {:<11} {}", e->name(), e->summary());
    return h;
  };
  app.footer("Trigger policies (trigger.policy, --policy, --compare):" +
             help_of(platoon::core::trigger_policies()) +
             "\nControllers (controller.family):" + help_of(platoon::core::controller_families()) +
             "\nPlants (plant.kind):" + help_of(platoon::core::plant_models()) +
             "\nIntegrators (integrator.kind):" + help_of(platoon::rt::integrators()) +
             "\nClaims: " + claim_ids);

  platoon::cli::RunOptions run;
  auto* run_cmd = app.add_subcommand(
      "run", "Run a scenario: Table 1, tracking and interval statistics, CSV/JSON outputs");
  run_cmd->add_option("scenario", run.scenario, "Built-in scenario name or YAML file")
      ->capture_default_str();
  run_cmd->add_option("--out,-o", run.out, "Output directory (default out/<scenario name>)")
      ->check(platoon::cli::kNonEmptyPath);
  run_cmd->add_option("--set", run.overrides, "Override a field: key.path=value (repeatable)")
      ->allow_extra_args(false);
  run_cmd->add_flag("--plot", run.plot, "Also draw Figures 2 and 3 with gnuplot (PNG and SVG)");
  run_cmd
      ->add_option("--compare", run.compare,
                   "Compare trigger policies, comma-separated, from: " + policies)
      ->delimiter(',');
  auto* realtime =
      run_cmd
          ->add_option("--realtime", run.realtime.speed,
                       "Pace dispatch to the wall clock at this speed factor (1 = real time)")
          ->check(platoon::cli::finite_number(0, 1e6, true, "(0, 1e6]"));
  // docs/realtime.md: what the OS refuses (no privilege) is a warning, and the run goes on.
  run_cmd
      ->add_option("--rt-priority", run.realtime.priority,
                   "With --realtime: run under SCHED_FIFO at this priority")
      ->check(CLI::Range(1, 99))
      ->needs(realtime);
  run_cmd->add_flag("--mlock", run.realtime.lock_memory, "With --realtime: lock memory (mlockall)")
      ->needs(realtime);
  const int cpus = std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
  run_cmd->add_option("--cpu", run.realtime.cpu, "With --realtime: pin the process to this CPU")
      ->check(CLI::Range(0, cpus - 1))
      ->needs(realtime);
  run_cmd
      ->add_option("--spin-us", run.realtime.spin_us,
                   "With --realtime: sleep until this many microseconds before each deadline, "
                   "then spin")
      ->check(platoon::cli::finite_number(0, 10000, false, "[0, 10000] us"))
      ->needs(realtime);
  run_cmd->add_flag("--quiet,-q", run.quiet,
                    "Print only the line naming the files written (no tables); warnings and "
                    "--plot's note still go to stderr");
  run_cmd->add_flag("--yes,-y", run.yes,
                    "Run even when the work is estimated at more than 10 min (it asks otherwise)");

  platoon::cli::ShowOptions show;
  auto* show_cmd = app.add_subcommand("show-config", "Print the effective scenario as YAML");
  show_cmd->add_option("scenario", show.scenario, "Built-in scenario name or YAML file")
      ->capture_default_str();
  show_cmd->add_option("--set", show.overrides, "Override a field: key.path=value (repeatable)")
      ->allow_extra_args(false);

  auto* list_cmd = app.add_subcommand("scenarios", "List the built-in scenarios");

  bool parameters_markdown = false;
  auto* parameters_cmd = app.add_subcommand(
      "parameters", "List the parameters the controller families, plants and policies declare");
  parameters_cmd->add_flag("--markdown", parameters_markdown,
                           "As the table of docs/scenario-format.md");

  bool faults_markdown = false, faults_json = false;
  auto* faults_cmd = app.add_subcommand(
      "faults", "List the fault models (the lists under `faults:`) and their fields");
  auto* faults_md_flag = faults_cmd->add_flag("--markdown", faults_markdown,
                                              "As the table of docs/scenario-format.md");
  faults_cmd->add_flag("--json", faults_json, "As JSON (scripts/robustness.py reads it)")
      ->excludes(faults_md_flag);

  std::string plot_dir;
  auto* plot_cmd = app.add_subcommand("plot", "Draw Figures 2 and 3 from a run's output directory");
  plot_cmd->add_option("dir", plot_dir, "Output directory of `platoon run`")->required();

  platoon::cli::VerifyOptions verify;
  auto* verify_cmd = app.add_subcommand(
      "verify", "Check the claims (" + claim_ids + ") on a run (exit 3 when one fails)");
  verify_cmd->add_option("scenario", verify.scenario, "Built-in scenario name or YAML file")
      ->capture_default_str();
  verify_cmd->add_option("--set", verify.overrides, "Override a field: key.path=value (repeatable)")
      ->allow_extra_args(false);
  verify_cmd->add_option("--policy", verify.policy, "Trigger policy: " + policies);
  verify_cmd
      ->add_option("--json", verify.json,
                   "Where to write verify.json (default out/<scenario>/verify.json)")
      ->check(platoon::cli::kNonEmptyPath);
  verify_cmd
      ->add_option("--random", verify.random,
                   "Instead: N random admissible topologies (docs/claims.md generators)")
      ->check(CLI::Range(1, 100000));
  verify_cmd->add_option("--vehicles", verify.vehicles,
                         "Vehicle-count range for --random, A..B (default 2..12)");
  verify_cmd->add_option("--seed", verify.seed, "Seed of the random cases")
      ->check(platoon::cli::whole_number(UINT64_MAX, "[0, 2^64 - 1]"));
  verify_cmd->add_option("--duration", verify.duration,
                         "Simulated seconds per random case (default 10)");
  verify_cmd
      ->add_option("--out,-o", verify.out,
                   "Output directory for --random (default out/verify-random)")
      ->check(platoon::cli::kNonEmptyPath);
  verify.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  verify_cmd
      ->add_option("--jobs,-j", verify.jobs,
                   "Threads for --random (default: all cores; results do not depend on it)")
      ->check(CLI::Range(1, platoon::sweep::kMaxJobs))
      ->capture_default_str();
  verify_cmd->add_flag("--resume", verify.resume,
                       "With --random: continue an interrupted run in --out (docs/sweeps.md)");
  verify_cmd->add_flag("--yes,-y", verify.yes,
                       "Run even when the work is estimated at more than 10 min (it asks "
                       "otherwise)");
  verify_cmd->add_flag("--quiet,-q", verify.quiet,
                       "Print only the last line: the verdict and where verify.json went");
  verify_cmd->add_flag("--trend", verify.trend,
                       "Also check C3's trend: 6 more runs with s_sigma and s_D at 2x, 1x, 1/2x");
  verify_cmd->add_flag("--frequency-sweep", verify.frequency_sweep,
                       "Also check C7-frequency: one more run per leader frequency, the measured "
                       "|Gamma(jw)| against 1 and (cacc, acc) the closed form");
  verify_cmd
      ->add_option("--omegas", verify.omegas,
                   "The sweep's frequencies [rad/s] (default 0.1 0.2 0.5 1 2 5); implies "
                   "--frequency-sweep")
      ->check(platoon::cli::finite_number(0, 1e3, true, "(0, 1000] rad/s"))
      ->delimiter(',');
  verify_cmd->add_flag("--certify", verify.certify,
                       "Also certify: where the loop is linear (lti under continuous), bounds, "
                       "C3 and C6 carry bounds proved for every leader acceleration in the "
                       "reference's range, and under event C1 a certified minimum inter-event "
                       "time; else 'not certifiable: why' (docs/certification.md)");
  verify.certify_step = platoon::proofs::kDefaultCertifyStep;
  verify_cmd
      ->add_option("--certify-step", verify.certify_step,
                   "The certifier's grid [s], at most (smaller: tighter and slower); implies "
                   "--certify")
      ->each([&verify](const std::string&) { verify.certify = true; })
      ->check(platoon::cli::finite_number(0, 1, true, "(0, 1] s"))
      ->capture_default_str();

  platoon::cli::SweepOptions sweep;
  auto* sweep_cmd = app.add_subcommand(
      "sweep",
      "Random or grid stress test: many cases from a spec, in parallel, resumable "
      "(docs/sweeps.md)");
  sweep_cmd->add_option("spec", sweep.spec, "Sweep spec YAML (docs/sweeps.md)");
  sweep_cmd
      ->add_option("--report", sweep.report,
                   "Instead: draw the figures and report.html of the finished sweep in DIR")
      ->check(platoon::cli::kNonEmptyPath);
  sweep_cmd->add_option("--out,-o", sweep.out, "Output directory (default out/<spec name>)")
      ->check(platoon::cli::kNonEmptyPath);
  sweep.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sweep_cmd
      ->add_option("--jobs,-j", sweep.jobs,
                   "Threads (default: all cores; results do not depend on it)")
      ->check(CLI::Range(1, platoon::sweep::kMaxJobs))
      ->capture_default_str();
  sweep_cmd->add_flag("--resume", sweep.resume,
                      "Continue an interrupted sweep in --out: run only the cases without a line");
  sweep_cmd
      ->add_option("--case", sweep.case_index,
                   "Run case K alone and print its results line (writes nothing)")
      ->check(platoon::cli::whole_number(INT64_MAX, "[0, 2^63 - 1]"));
  sweep_cmd->add_flag("--quiet,-q", sweep.quiet,
                      "No progress display (the summary table is still printed)");

  platoon::cli::FalsifyOptions falsify;
  auto* falsify_cmd = app.add_subcommand(
      "falsify",
      "Search the inputs a spec leaves free (the leader's acceleration, outage times, ...) for "
      "the one that minimises a claim's margin; resumable (docs/falsify.md)");
  falsify_cmd->add_option("spec", falsify.spec, "Falsification spec YAML (docs/falsify.md)")
      ->required();
  falsify_cmd->add_option("--out,-o", falsify.out, "Output directory (default out/<spec name>)")
      ->check(platoon::cli::kNonEmptyPath);
  falsify.jobs = sweep.jobs;
  falsify_cmd
      ->add_option("--jobs,-j", falsify.jobs,
                   "Threads (default: all cores; the search and its answer do not depend on it)")
      ->check(CLI::Range(1, platoon::sweep::kMaxJobs))
      ->capture_default_str();
  falsify_cmd->add_flag("--resume", falsify.resume,
                        "Continue an interrupted falsification in --out: evaluations in "
                        "history.jsonl are not run again");
  falsify_cmd->add_flag("--quiet,-q", falsify.quiet,
                        "No progress display (the answer is still printed)");

  platoon::cli::CertifyOptions certify;
  auto* certify_cmd = app.add_subcommand(
      "certify",
      "Certified bounds on a switched linear system's outputs for every bounded input and every "
      "instant, with rounding accounted for (docs/certification.md)");
  certify_cmd->add_option("spec", certify.spec, "Certification spec YAML (docs/certification.md)")
      ->required();
  certify_cmd->add_option("--json", certify.json, "Write the result as JSON to this file")
      ->check(platoon::cli::kNonEmptyPath);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr || app.get_subcommands().empty())
      std::cerr << did_you_mean(app, argc, argv);
    return code == 0 ? 0 : 2;
  }
  try {
    platoon::core::check_isa_setting();
    if (*run_cmd) return platoon::cli::cmd_run(run);
    if (*show_cmd) return platoon::cli::cmd_show_config(show);
    if (*list_cmd) return platoon::cli::cmd_scenarios();
    if (*parameters_cmd) return platoon::cli::cmd_parameters(parameters_markdown);
    if (*faults_cmd)
      return platoon::cli::cmd_faults(faults_json       ? platoon::cli::FaultsFormat::json
                                      : faults_markdown ? platoon::cli::FaultsFormat::markdown
                                                        : platoon::cli::FaultsFormat::text);
    if (*plot_cmd) return platoon::cli::cmd_plot(plot_dir);
    if (*verify_cmd) return platoon::cli::cmd_verify(verify);
    if (*sweep_cmd) return platoon::cli::cmd_sweep(sweep);
    if (*falsify_cmd) return platoon::cli::cmd_falsify(falsify);
    if (*certify_cmd) return platoon::cli::cmd_certify(certify);
  } catch (const platoon::rt::Interrupted& e) {
    std::cerr << "\nplatoon: stopped by " << (e.signal() == SIGINT ? "SIGINT" : "SIGTERM")
              << ": the run was abandoned and its temporary output folder removed; nothing was "
                 "written\n";
    return 128 + e.signal();
  } catch (const platoon::core::InputError& e) {
    std::cerr << "platoon: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "platoon: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
