#pragma once
// Internal to sweep: how the cases to run are executed — on threads, or (MPI build) on the
// ranks' threads — each finished case handed to `record` (thread-safe) with the worker that ran
// it. Both return when every case is done or the run was interrupted; an internal error is
// rethrown.
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "platoon/sweep/outcome.hpp"
#include "platoon/sweep/spec.hpp"

namespace platoon::sweep::detail {

using Record = std::function<void(const Outcome&, int worker)>;

// Case k's outcome; a case the scenario refuses is an `invalid` line.
Outcome outcome_of(const SweepSpec& spec, std::uint64_t k);

// `jobs` threads take the next case from `shared_next` (their own counter when null).
void run_threads(const SweepSpec& spec, const std::vector<std::uint64_t>& todo, int jobs,
                 const Record& record, std::atomic<std::size_t>* shared_next = nullptr);

// Rank 0: `jobs` local threads and every other rank take cases from one counter (dynamic work
// sharing: case costs differ by 100x). @throws std::logic_error in a build without MPI.
void run_mpi(const SweepSpec& spec, const std::vector<std::uint64_t>& todo, int jobs,
             const Record& record);

}  // namespace platoon::sweep::detail
