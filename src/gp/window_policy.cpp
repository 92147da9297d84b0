#include "ehagp/gp/window_policy.hpp"

#include <array>

namespace ehagp {
namespace {

constexpr std::array<Named<WindowPolicyKind>, 3> kPolicyNames{{
    {"fifo", WindowPolicyKind::kFifo},
    {"keep-first", WindowPolicyKind::kKeepFirst},
    {"least-informative", WindowPolicyKind::kLeastInformative},
}};

}  // namespace

std::span<const Named<WindowPolicyKind>> mode_names(WindowPolicyKind) noexcept { return kPolicyNames; }

std::size_t KeepFirstPolicy::select_eviction(const WindowView& window) const noexcept {
  return window.size - 1;  // never asked (admits_when_full() is false); drop the newcomer
}

std::size_t LeastInformativePolicy::select_eviction(const WindowView& window) const noexcept {
  // Largest [(K + sigma_eps^2 I)^-1]_ii = smallest leave-one-out variance.
  std::size_t best = 0;
  for (std::size_t i = 1; i < window.size; ++i) {
    if (window.inverse_diagonal[i] > window.inverse_diagonal[best]) best = i;
  }
  return best;
}

std::unique_ptr<WindowPolicy> make_window_policy(WindowPolicyKind kind) {
  switch (kind) {
    case WindowPolicyKind::kFifo: return std::make_unique<FifoPolicy>();
    case WindowPolicyKind::kKeepFirst: return std::make_unique<KeepFirstPolicy>();
    case WindowPolicyKind::kLeastInformative: return std::make_unique<LeastInformativePolicy>();
  }
  return std::make_unique<FifoPolicy>();  // unreachable: the switch is exhaustive (-Wswitch)
}

}  // namespace ehagp
