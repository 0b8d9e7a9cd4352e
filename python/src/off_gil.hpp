#pragma once
// Runs C++ work with the GIL released and Ctrl-C honoured (docs/python.md "Interrupting"): the
// work runs on its own thread while the calling thread waits in 20 ms slices, checking Python's
// signals between them. On KeyboardInterrupt (or any exception a Python signal handler raises)
// it sets the process-wide interrupt request (rt_executor/interrupt.hpp), which every executor
// polls every 4096 events, waits for the work to unwind — its outputs removed, nothing
// half-written — clears the request and raises the Python exception.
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
  std::optional<pybind11::error_already_set> raised;
  for (bool finished = false; !finished;) {
    {
      pybind11::gil_scoped_release nogil;
      std::unique_lock<std::mutex> lock(m);
      finished = cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; });
    }
    if (!finished && !raised && PyErr_CheckSignals() != 0) {
      raised.emplace();  // fetches (and clears) the pending Python exception
      rt::interrupt_request().store(SIGINT);
    }
  }
  {
    pybind11::gil_scoped_release nogil;
    worker.join();
  }
  if (raised) {
    rt::interrupt_request().store(0);
    throw std::move(*raised);
  }
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace platoon::python
