#pragma once
// A long call from Python (a run, validate, a worker table) on a thread of its own, with the GIL released, so
// that other Python threads run meanwhile and Ctrl-C stops it: the calling thread wakes every
// kSignalPoll, takes the GIL and asks Python for pending signals (PyErr_CheckSignals runs the SIGINT
// handler, which raises KeyboardInterrupt); on one it sets the engine's cancel flag
// (engine::RunOptions::cancel, read before each block of workers), waits for the work to stop and raises
// the signal's exception. A failure of the work itself is rethrown on the calling thread, where pybind11
// turns it into a Python exception (python/module.cpp).
#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <optional>
#include <thread>
#include <utility>

#include <pybind11/pybind11.h>

#include "engine/run_options.hpp"

namespace ergopop::python {

inline constexpr std::chrono::milliseconds kSignalPoll{50};

// work(options) with options.cancel set to this call's flag; returns what it returns.
template <class Work>
auto interruptible(engine::RunOptions options, Work&& work) -> decltype(work(options)) {
  namespace py = pybind11;
  using Result = decltype(work(options));
  std::atomic<bool> cancel{false};
  options.cancel = &cancel;
  std::optional<Result> result;
  std::exception_ptr failure;
  std::optional<py::error_already_set> interrupt;
  {
    py::gil_scoped_release release;
    std::promise<void> finished;
    std::future<void> done = finished.get_future();
    std::thread worker([&] {
      try {
        result.emplace(work(options));
      } catch (...) {
        failure = std::current_exception();
      }
      finished.set_value();
    });
    while (done.wait_for(kSignalPoll) != std::future_status::ready) {
      if (interrupt) continue;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupt.emplace();  // takes the pending KeyboardInterrupt (or the handler's exception)
        cancel = true;
      }
    }
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace ergopop::python
