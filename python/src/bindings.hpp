#pragma once
// The pieces of the _ehagp extension (one bind_* per file) and what they share:
// long calls run on a worker thread without the GIL while the calling thread
// watches for Ctrl-C (call_interruptible), and columns become NumPy arrays
// without another copy (as_array).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace ehagp::python {

namespace py = pybind11;

void bind_scenario(py::module_& m);
void bind_run(py::module_& m);
void bind_controller(py::module_& m);
void bind_gp(py::module_& m);
void bind_sweep(py::module_& m);

// Runs work(stop) on another thread with the GIL released; every 20 ms the
// calling thread takes the GIL and runs the Python signal handlers
// (PyErr_CheckSignals). When one raises (Ctrl-C: KeyboardInterrupt), *stop is
// set, the work is joined (the C++ loops check the flag every tick) and that
// exception is raised. An exception of the work is rethrown as it is.
// on_poll() runs with the GIL at every poll (progress reports); if it throws, the
// work is stopped the same way and that exception raised.
inline void no_poll() {}
template <class Work, class Poll = void (*)()>
auto call_interruptible(Work&& work, Poll&& on_poll = no_poll)
    -> decltype(work(static_cast<const std::atomic<bool>*>(nullptr))) {
  using Result = decltype(work(static_cast<const std::atomic<bool>*>(nullptr)));
  std::atomic<bool> stop{false};
  std::optional<Result> result;
  std::exception_ptr error;
  std::exception_ptr poll_error;
  bool done = false;
  bool interrupted = false;
  std::mutex mutex;
  std::condition_variable finished;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(work(&stop));
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock lock(mutex);
    while (!done) {
      if (finished.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) break;
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        try {
          on_poll();
        } catch (...) {  // the work must be stopped and joined before the exception leaves
          poll_error = std::current_exception();
          interrupted = true;
          stop = true;
        }
        if (!interrupted && PyErr_CheckSignals() != 0) {
          interrupted = true;
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (poll_error) std::rethrow_exception(poll_error);
  if (interrupted) throw py::error_already_set();  // the exception the signal handler raised
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

// The latest progress report of work on another thread, for the thread that polls
// (call_interruptible's on_poll): post() from the work, take() from the poll.
template <class Progress>  // with a member `done`, the count that grows
class LatestProgress {
 public:
  void post(const Progress& p) {
    const std::lock_guard lock(mutex_);
    latest_ = p;
  }
  // The report posted since the last take() (a new `done`), if any.
  std::optional<Progress> take() {
    const std::lock_guard lock(mutex_);
    if (latest_.done == reported_) return std::nullopt;
    reported_ = latest_.done;
    return latest_;
  }

 private:
  std::mutex mutex_;
  Progress latest_{};
  decltype(Progress{}.done) reported_{};
};

// A 1-D array that owns the vector (moved into a capsule): no copy.
template <class T>
py::array_t<T> as_array(std::vector<T>&& values) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(owned->size())}, {static_cast<py::ssize_t>(sizeof(T))},
                        owned->data(), owner);
}

}  // namespace ehagp::python
