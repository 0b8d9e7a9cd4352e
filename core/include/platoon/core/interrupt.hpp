#pragma once
// A request to stop, process-wide (the CLI's SIGINT/SIGTERM handler sets it; a library user may
// too). Every long phase polls it — an Executor every 4096 events, validation and a random
// topology's generation every few thousand items, a sweep between cases: a relaxed atomic
// load — and abandons its work by throwing Interrupted, so the caller's outputs unwind
// (io::OutputDir removes its temporary folder) and nothing that looks complete is left.
#include <atomic>
#include <stdexcept>
#include <string>

namespace platoon::core {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal)
      : std::runtime_error("interrupted (signal " + std::to_string(signal) + ")"),
        signal_(signal) {}
  int signal() const noexcept { return signal_; }

 private:
  int signal_;
};

// 0: run on; otherwise the number of the signal that asked to stop. Lock-free, so a signal
// handler may store to it.
inline std::atomic<int>& interrupt_request() noexcept {
  static std::atomic<int> request{0};
  return request;
}

inline void throw_if_interrupted() {
  if (const int s = interrupt_request().load(std::memory_order_relaxed)) throw Interrupted(s);
}

}  // namespace platoon::core
