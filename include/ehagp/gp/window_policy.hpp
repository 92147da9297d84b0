#pragma once
// What a full window does with a new training pair: one small policy object
// per rule. Pairs are stored oldest first; when a policy that admits new pairs
// is asked to evict, the window holds capacity + 1 pairs, the newest last.

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>

#include "ehagp/common/name_table.hpp"

namespace ehagp {

// gp.policy: the built-in policies below.
enum class WindowPolicyKind {
  kFifo,              // "fifo": FifoPolicy
  kKeepFirst,         // "keep-first": KeepFirstPolicy
  kLeastInformative,  // "least-informative": LeastInformativePolicy
};
std::span<const Named<WindowPolicyKind>> mode_names(WindowPolicyKind) noexcept;

struct WindowView {
  std::size_t size = 0;  // pairs stored, oldest first
  // diag((K + sigma_eps^2 I)^-1) in storage order; empty unless needs_inverse_diagonal().
  std::span<const double> inverse_diagonal;
};

class WindowPolicy {
 public:
  virtual ~WindowPolicy() = default;
  virtual std::string_view name() const noexcept = 0;
  // false: a pair offered to a full window is rejected (GpAddResult::kRejectedFull).
  virtual bool admits_when_full() const noexcept { return true; }
  // true: the GP maintains diag((K + sigma_eps^2 I)^-1) for select_eviction (O(N^2) per add).
  virtual bool needs_inverse_diagonal() const noexcept { return false; }
  // Index (< window.size) of the pair to drop from a window holding capacity + 1 pairs.
  virtual std::size_t select_eviction(const WindowView& window) const noexcept = 0;
};

// Sliding window: drops the oldest pair.
class FifoPolicy final : public WindowPolicy {
 public:
  std::string_view name() const noexcept override { return mode_name(WindowPolicyKind::kFifo); }
  std::size_t select_eviction(const WindowView&) const noexcept override { return 0; }
};

// Keeps the first `capacity` pairs and rejects every later one.
class KeepFirstPolicy final : public WindowPolicy {
 public:
  std::string_view name() const noexcept override { return mode_name(WindowPolicyKind::kKeepFirst); }
  bool admits_when_full() const noexcept override { return false; }
  std::size_t select_eviction(const WindowView& window) const noexcept override;
};

// Drops the pair whose removal loses the least information: the one best
// predicted by the others, i.e. the smallest leave-one-out predictive variance
// 1 / [(K + sigma_eps^2 I)^-1]_ii (the new pair itself may be the one dropped).
class LeastInformativePolicy final : public WindowPolicy {
 public:
  std::string_view name() const noexcept override { return mode_name(WindowPolicyKind::kLeastInformative); }
  bool needs_inverse_diagonal() const noexcept override { return true; }
  std::size_t select_eviction(const WindowView& window) const noexcept override;
};

// The policy of that kind; allocates it, throws nothing else.
std::unique_ptr<WindowPolicy> make_window_policy(WindowPolicyKind kind);

}  // namespace ehagp
