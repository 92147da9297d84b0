#pragma once
// An OnlineGp shared by threads (the Python module's OnlineGp, whose predict
// runs without the GIL). OnlineGp::predict is not re-entrant: it keeps the last
// query's solve for the next add() and completes a pending eviction in the
// factor. Here every call runs under one mutex, so concurrent predicts return
// what one thread would, and add() never interleaves with a predict.
//
// Not for the control loop: the controller owns its OnlineGp alone.

#include <atomic>
#include <concepts>
#include <cstddef>
#include <mutex>
#include <span>
#include <utility>

#include "ehagp/gp/online_gp.hpp"

namespace ehagp {

class SharedOnlineGp {
 public:
  // The arguments of OnlineGp's constructor (which may throw std::invalid_argument).
  template <class... Args>
    requires std::constructible_from<OnlineGp, Args...>
  explicit SharedOnlineGp(Args&&... args) : gp_(std::forward<Args>(args)...) {}

  // Fixed by the constructor: read without the mutex.
  std::size_t input_dim() const noexcept { return gp_.input_dim(); }
  std::size_t capacity() const noexcept { return gp_.capacity(); }

  // Posterior mean and latent std (eqs. 7a, 7b) at each row of X (row-major,
  // input_dim() values per row) into mean[i], std_dev[i]; one model state for
  // the whole batch. Returns the rows done: all of them, or fewer when *stop
  // became true (checked every kStopCheckRows rows). mean and std_dev hold
  // X.size() / input_dim() values.
  std::size_t predict(std::span<const double> X, std::span<double> mean, std::span<double> std_dev,
                      const std::atomic<bool>* stop = nullptr);

  GpAddResult add(std::span<const double> x, double y);

  // Any other use, under the same mutex: f(OnlineGp&).
  // (Throws std::system_error only if the mutex cannot be locked.)
  template <class F>
  decltype(auto) with(F&& f) {
    const std::lock_guard lock(mutex_);
    return std::forward<F>(f)(gp_);
  }

  static constexpr std::size_t kStopCheckRows = 64;

 private:
  std::mutex mutex_;
  OnlineGp gp_;
};

}  // namespace ehagp
