// The MPI distribution of a sweep (docs/sweeps.md). Rank 0 holds the list of cases to run and
// one counter over it, shared by its own threads and, through messages, by the other ranks: a
// worker asks, gets the next case index (or −1: stop), runs it and sends the line back with its
// next request. Dynamic: a rank that drew cheap cases asks more often. Rank 0 alone writes. Only
// rank 0's main thread calls MPI (MPI_THREAD_FUNNELED).
#include "platoon/sweep/mpi.hpp"

#include <chrono>
#include <string>
#include <thread>

#include "execution.hpp"
#include "platoon/rt_executor/interrupt.hpp"

#ifdef PLATOON_MPI
#include <mpi.h>
#endif

namespace platoon::sweep {

#ifdef PLATOON_MPI

namespace {

enum Tag : int { kReady = 1, kResult = 2, kWork = 3, kAbort = 4 };
bool g_released = false;  // rank 0 told every worker to stop

void send_index(int rank, long long k) {
  MPI_Send(&k, 1, MPI_LONG_LONG, rank, kWork, MPI_COMM_WORLD);
}

}  // namespace

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
}

void MpiSession::release_workers() noexcept {
  if (rank_ != 0 || g_released) return;
  // Each waiting worker has sent kReady or will: answer every one with a stop.
  for (int r = 1; r < size_; ++r) {
    MPI_Status st;
    long long dummy = 0;
    MPI_Recv(&dummy, 0, MPI_BYTE, r, kReady, MPI_COMM_WORLD, &st);
    send_index(r, -1);
  }
  g_released = true;
}

bool mpi_built() noexcept {
  return true;
}

void mpi_worker(const SweepSpec& spec) {
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kReady, MPI_COMM_WORLD);
  for (;;) {
    long long k = -1;
    MPI_Recv(&k, 1, MPI_LONG_LONG, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k < 0) return;
    std::string msg;
    try {
      const Outcome oc = detail::outcome_of(spec, static_cast<std::uint64_t>(k));
      msg = std::to_string(oc.wall_seconds) + "\n" + line_text(oc.line);
    } catch (const rt::Interrupted&) {
      MPI_Send(nullptr, 0, MPI_BYTE, 0, kAbort, MPI_COMM_WORLD);
      return;
    }
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
  }
}

namespace detail {

void run_mpi(const SweepSpec& spec, const std::vector<std::uint64_t>& todo, int jobs,
             const Record& record) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::atomic<std::size_t> next{0};
  std::exception_ptr local_error;
  std::thread local([&] {
    try {
      run_threads(spec, todo, jobs, record, &next);
    } catch (...) {
      local_error = std::current_exception();
    }
  });
  int active = size - 1;
  while (active > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&st, MPI_CHAR, &bytes);
    std::string msg(static_cast<std::size_t>(bytes), '\0');
    MPI_Recv(msg.data(), bytes, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (st.MPI_TAG == kAbort) {  // the worker was interrupted; its case has no line
      --active;
      continue;
    }
    if (st.MPI_TAG == kResult) {
      const std::size_t nl = msg.find('\n');
      Outcome oc;
      oc.wall_seconds = std::stod(msg.substr(0, nl));
      oc.line = nlohmann::json::parse(msg.substr(nl + 1));
      record(oc, 1000 * st.MPI_SOURCE);  // timing.jsonl: rank × 1000 + thread
    }
    const std::size_t t = rt::interrupt_request().load() || local_error ? todo.size() : next++;
    if (t < todo.size()) {
      send_index(st.MPI_SOURCE, static_cast<long long>(todo[t]));
    } else {
      send_index(st.MPI_SOURCE, -1);
      --active;
    }
  }
  g_released = true;
  local.join();
  if (local_error) std::rethrow_exception(local_error);
}

}  // namespace detail

#else  // no MPI: one rank

MpiSession::MpiSession() = default;
MpiSession::~MpiSession() = default;
void MpiSession::release_workers() noexcept {}
bool mpi_built() noexcept {
  return false;
}
void mpi_worker(const SweepSpec&) {}

namespace detail {
void run_mpi(const SweepSpec&, const std::vector<std::uint64_t>&, int, const Record&) {
  throw std::logic_error("this is platoon without MPI: start platoon-mpi under mpirun");
}
}  // namespace detail

#endif

}  // namespace platoon::sweep
