#pragma once
// MPI for sweeps (docs/sweeps.md), in platoon-mpi: `mpirun -n R platoon-mpi sweep ...`
// runs rank 0 as the writer (and a worker), the other ranks as workers taking cases one at a
// time. Without MPI (or outside mpirun) the session is one rank and nothing changes.
#include "platoon/sweep/spec.hpp"

namespace platoon::sweep {

class MpiSession {
 public:
  MpiSession();   // MPI_Init when built with MPI
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  // Rank 0, when it fails before distributing: tells every waiting worker to stop.
  void release_workers() noexcept;

 private:
  int rank_ = 0, size_ = 1;
};

bool mpi_built() noexcept;

// A rank > 0: takes cases from rank 0 until told to stop; returns when the sweep is done.
void mpi_worker(const SweepSpec& spec);

}  // namespace platoon::sweep
