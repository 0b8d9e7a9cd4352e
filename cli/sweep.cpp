// `platoon sweep` (docs/sweeps.md): the sweep engine of sweep/runner.hpp behind the CLI.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "platoon/core/error.hpp"
#include "platoon/sweep/case.hpp"
#include "platoon/sweep/mpi.hpp"
#include "platoon/sweep/outcome.hpp"
#include "platoon/sweep/report.hpp"
#include "platoon/sweep/runner.hpp"
#include "run_support.hpp"

namespace platoon::cli {

int cmd_sweep(const SweepOptions& o) {
  if (!o.report.empty()) {
    const auto files = sweep::write_report(o.report);
    std::cout << fmt::format("wrote {}/report.html ({} files)\n", o.report, files.size());
    return 0;
  }
  if (o.spec.empty())
    throw core::InputError("spec", "a sweep spec file is required (or --report DIR)");
  sweep::MpiSession mpi;  // one rank unless built with MPI and started by mpirun
  const sweep::SweepSpec spec = sweep::load_spec(o.spec);  // every rank: a bad spec fails alike
  if (mpi.rank() > 0) {                                    // a worker: rank 0 writes and prints
    if (o.case_index < 0) sweep::mpi_worker(spec);
    return 0;
  }
  if (o.case_index >= 0) {
    const auto k = static_cast<std::uint64_t>(o.case_index);
    if (k >= spec.cases)
      throw core::InputError("--case",
                             fmt::format("must be in [0, {}], got {}", spec.cases - 1, k));
    const sweep::Outcome oc = sweep::run_case(spec, sweep::make_case(spec, k));
    std::cout << sweep::line_text(oc.line) << "\n";
    return oc.failed ? 3 : 0;
  }
  sweep::RunOptions ro;
  ro.out = o.out.empty() ? std::filesystem::path("out") / spec.name : std::filesystem::path(o.out);
  ro.jobs = o.jobs;
  ro.resume = o.resume;
  ro.progress = !o.quiet;
  ro.mpi = mpi.size() > 1;
  sweep::SweepResult r;
  try {
    r = sweep::run_sweep(spec, ro);
  } catch (...) {
    mpi.release_workers();  // a bad --out or --resume: the workers are waiting for cases
    throw;
  }
  if (r.interrupted) {
    std::cerr << fmt::format(
        "platoon: sweep interrupted; the cases with a line in {}/results.jsonl are kept, the "
        "others are redone by:\n  platoon sweep {} --out {} --resume\n",
        ro.out.string(), o.spec, ro.out.string());
    return interrupted_exit_code();
  }
  std::cout << r.summary_text << sweep_written(ro.out.string(), r.failed);
  return r.failed ? 3 : 0;
}

std::string sweep_written(const std::string& out, std::uint64_t failed) {
  return fmt::format("wrote {}/results.jsonl, summary.json{}\n", out,
                     failed ? fmt::format(" and failing-case-*.yaml ({} failing; reproduce with "
                                          "`platoon verify FILE` or `platoon run FILE`)",
                                          failed)
                            : "");
}

}  // namespace platoon::cli
