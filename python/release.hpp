#pragma once
// Long calls run without the GIL. Those that take a stop flag (the planners' termination
// condition, planners/discrete/planner.hpp) also answer Ctrl-C: the work runs on a worker
// thread while the calling thread, every 20 ms, takes the GIL and lets Python handle its
// signals; a KeyboardInterrupt (or any exception a signal handler raises) sets the stop flag,
// the worker's answer is dropped once it returns, and the exception propagates.
#include <atomic>
#include <chrono>
#include <future>
#include <thread>
#include <utility>

#include <pybind11/pybind11.h>

namespace footlab::python {

namespace py = pybind11;

// f() without the GIL (f must not touch Python objects).
template <class F>
auto without_gil(F&& f) {
  py::gil_scoped_release release;
  return f();
}

// f(stop) without the GIL, stop set on a KeyboardInterrupt (see above).
template <class F>
auto interruptible(F&& f) {
  std::atomic<bool> stop{false};
  using Result = decltype(f(std::as_const(stop)));
  std::packaged_task<Result()> task([&] { return f(std::as_const(stop)); });
  std::future<Result> answer = task.get_future();
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (answer.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        stop = true;
        break;
      }
    }
    worker.join();
  }
  if (interrupted) throw py::error_already_set();  // the handler's exception, still pending
  return answer.get();
}

}  // namespace footlab::python
