#pragma once
// Runs C++ work with the GIL released and Ctrl-C honoured (docs/python.md "The GIL and
// Ctrl-C"): the work runs on its own thread while the calling thread waits in 20 ms slices,
// checking Python's signals between them. On KeyboardInterrupt (or any exception a Python
// signal handler raises) it sets the process-wide interrupt request (rt_executor/interrupt.hpp),
// which every executor polls every 4096 events, waits for the work to unwind — its outputs
// removed, nothing half-written — clears the request and raises the Python exception.
#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>

#include "platoon/rt_executor/interrupt.hpp"

namespace platoon::python {

// Calls `poll()` without the GIL — it waits at most ~20 ms and returns true when the work is
// done — until it returns true, checking Python's signals between calls. When a signal handler
// raised: sets the interrupt request, calls `unwind()` without the GIL (it returns once the
// work has stopped), clears the request and throws the Python exception.
template <class Poll, class Unwind>
void wait_checking_signals(Poll&& poll, Unwind&& unwind) {
  for (;;) {
    bool done;
    {
      pybind11::gil_scoped_release nogil;
      done = poll();
    }
    if (done) return;
    if (PyErr_CheckSignals() != 0) {
      pybind11::error_already_set raised;  // fetches (and clears) the pending exception
      rt::interrupt_request().store(SIGINT);
      {
        pybind11::gil_scoped_release nogil;
        unwind();
      }
      rt::interrupt_request().store(0);
      throw raised;
    }
  }
}

template <class Work>
auto off_gil(Work&& work) -> std::invoke_result_t<Work&> {
  using R = std::invoke_result_t<Work&>;
  std::optional<R> result;
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread worker([&] {
    try {
      result.emplace(work());
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(m);
    done = true;
    cv.notify_all();
  });
  wait_checking_signals(
      [&] {
        std::unique_lock<std::mutex> lock(m);
        return cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; });
      },
      [&] { worker.join(); });  // the interrupted work's own exception is dropped
  {
    pybind11::gil_scoped_release nogil;
    worker.join();
  }
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace platoon::python
