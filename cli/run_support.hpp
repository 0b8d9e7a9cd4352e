#pragma once
// Shared by the run and verify commands.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include "platoon/core/scenario.hpp"
#include "platoon/core/work_estimate.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/metrics.hpp"

namespace platoon::cli {

// "[platoon] label: t = 12 / 50 s (24%), 3.0 s wall, about 9 s left" on stderr, only once a run
// has taken 2 s of wall time.
class ProgressLine {
 public:
  // quiet: never shows anything (-q).
  explicit ProgressLine(std::string label, bool quiet = false);
  ~ProgressLine();
  void operator()(double t, double duration);

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool quiet_;
  bool shown_ = false;
  int last_decile_ = -1;
};

// Long work asks first: when `runs` runs of the estimated cost (on `jobs` threads) would take
// more than kConsentSeconds, an InputError("--yes") with the estimate unless `yes`; with `yes`
// (or below the threshold) nothing. docs/scenario-format.md "Long runs".
inline constexpr double kConsentSeconds = 600;
void require_consent(const core::WorkEstimate& w, double runs, bool yes, int jobs = 1);

// The scenario's warnings (core::scenario_warnings: valid, but likely not what was meant), each
// on stderr as "platoon: warning: ..."; the run goes on.
void print_warnings(const core::Scenario& s);

// The exit code of a run stopped by the interrupt flag (rt::interrupt_request): 128 + the
// signal that set it (130 for SIGINT, 143 for SIGTERM), as for a process the signal ended.
int interrupted_exit_code() noexcept;

// Where a command writes its JSON (`--json`, or `fallback` when none is given), its folder
// created; an uncreatable folder or a path that names no file throws InputError("--json").
// Called before the work, so that a bad path costs nothing.
std::filesystem::path json_output_path(const std::string& given,
                                       const std::filesystem::path& fallback);

// A registered trigger policy's name; an unknown one throws InputError naming `option`
// (--policy, --compare), the known names and the closest one.
std::string parse_policy(const std::string& name, const std::string& option = "--policy");

// The line a finished sweep (or verify --random) prints after its summary: what it wrote in
// `out`, and how to reproduce the failing cases.
std::string sweep_written(const std::string& out, std::uint64_t failed);

struct MetricsRun {
  rt::RunResult result;
  rt::PlatoonMetrics metrics;
};
MetricsRun run_metrics(const core::Scenario& s, const std::string& label, bool quiet = false);

}  // namespace platoon::cli
