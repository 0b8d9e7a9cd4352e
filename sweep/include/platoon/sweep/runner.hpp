#pragma once
// The sweep engine (docs/sweeps.md): cases on a pool of threads (or, in the MPI build, ranks),
// each case single-threaded and deterministic; results streamed to DIR/results.jsonl one whole
// line per case as it finishes, so a sweep killed at any moment resumes with only the cases that
// have no complete line; at the end results.jsonl is rewritten in index order, and
// summary.json and a failing-case-<K>.yaml per failing case are written whole.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "platoon/sweep/spec.hpp"

namespace platoon::sweep {

// Worker threads per process: --jobs, Python's jobs=, a sweep's and verify --random's. The
// bound is written here once; the CLI refuses outside it, the engine clamps to it.
inline constexpr int kMaxJobs = 256;
inline int clamp_jobs(int jobs) noexcept {
  return jobs < 1 ? 1 : jobs > kMaxJobs ? kMaxJobs : jobs;
}

struct RunOptions {
  std::filesystem::path out;
  int jobs = 1;
  bool resume = false;
  bool progress = true;  // stderr: a bar on a terminal, periodic lines otherwise
  // Distribute the cases over the MPI ranks too (rank 0 calls run_sweep, the others
  // mpi_worker; sweep/mpi.hpp). Only in platoon-mpi.
  bool mpi = false;
};

struct SweepResult {
  std::uint64_t cases = 0, done_before = 0, failed = 0;
  bool interrupted = false;
  std::string summary_text;  // what the CLI prints
};

// @throws core::InputError for a bad --out / --resume (naming the option).
SweepResult run_sweep(const SweepSpec& spec, const RunOptions& o);

}  // namespace platoon::sweep
