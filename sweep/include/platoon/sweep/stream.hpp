#pragma once
// A sweep's outcomes handed out one by one in case-index order while `jobs` threads run the
// cases ahead (the Python module's `platoon.sweep` iterator, docs/python.md): the same cases and
// records as results.jsonl, without any file. At most 4 × jobs finished cases wait to be taken.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "platoon/sweep/outcome.hpp"
#include "platoon/sweep/spec.hpp"

namespace platoon::sweep {

class CaseStream {
 public:
  CaseStream(SweepSpec spec, int jobs);
  ~CaseStream();  // stops the workers after their running case
  CaseStream(const CaseStream&) = delete;
  CaseStream& operator=(const CaseStream&) = delete;

  enum class Status { ready, waiting, finished };
  // Case `next_index()`'s outcome into `out` (ready), nothing yet after waiting up to `wait`
  // (waiting), or every case handed out (finished). An internal failure of a case is rethrown
  // here, in order.
  Status next(Outcome& out, std::chrono::milliseconds wait);
  std::uint64_t next_index() const noexcept { return emitted_; }
  std::uint64_t cases() const noexcept { return spec_.cases; }
  // Stop early: no further case starts; the running ones finish (or abandon their run when the
  // process-wide interrupt request is set, rt/interrupt.hpp).
  void stop();

 private:
  void work();

  SweepSpec spec_;
  std::size_t window_;
  std::mutex mutex_;
  std::condition_variable ready_, room_;
  struct Finished {
    Outcome outcome;
    std::exception_ptr error;  // set: the case failed internally (rethrown by next())
  };
  std::map<std::uint64_t, Finished> done_;
  std::uint64_t started_ = 0, emitted_ = 0;
  bool stop_ = false;
  std::vector<std::thread> pool_;
};

}  // namespace platoon::sweep
