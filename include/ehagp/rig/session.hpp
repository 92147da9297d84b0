#pragma once
// What both ends of a rig session agree on (docs/rig.md): who the session is
// with (the peer's address and port and the session's nonce), why a session is
// stopped by a protection, and the exit code of each reason in `ehagp rig-sim`
// and examples/rig_loop beyond the CLI's 0/1/2/3/130.

#include <netinet/in.h>

#include <array>
#include <cstdint>

#include "ehagp/rig/datagram.hpp"

namespace ehagp::rig {

// Why a protection stopped the session (protection.hpp, the watchdogs): the
// valve is at 0 V from the command that answers the sample where it tripped.
enum class TripReason : std::uint8_t {
  kNone,
  kPeerLost,              // no command (rig side) or measurement (controller side) for N periods
  kStroke,                // |y| left the stroke window
  kNonFiniteMeasurement,  // y is NaN or +-inf (a broken sensor or ADC)
  kStaleMeasurement,      // the sample time did not advance (a frozen sensor or DAQ buffer)
  kNonFiniteCommand,      // u is NaN or +-inf (a broken controller)
};

struct TripReasonInfo {
  TripReason reason;
  const char* name;  // in messages and the session summaries
  int exit_code;     // of rig-sim and rig_loop when it ended the session
  const char* what;
};

// The one list of reasons (docs/rig.md's table is this list).
inline constexpr std::array<TripReasonInfo, 6> kTripReasons{{
    {TripReason::kNone, "none", 0, "no protection tripped"},
    {TripReason::kPeerLost, "peer-lost", 4, "the other side stopped answering for N periods"},
    {TripReason::kStroke, "stroke", 5, "|y| left the stroke window"},
    {TripReason::kNonFiniteMeasurement, "non-finite-measurement", 6, "y was NaN or infinite"},
    {TripReason::kStaleMeasurement, "stale-measurement", 7, "the sample time did not advance"},
    {TripReason::kNonFiniteCommand, "non-finite-command", 8, "u was NaN or infinite"},
}};

constexpr const TripReasonInfo& trip_reason_info(TripReason r) noexcept {
  return kTripReasons[static_cast<std::size_t>(r)];
}

// The other side stopped answering: rig-sim's watchdog put the valve at 0 V,
// or rig_loop saw no measurement for its --timeout periods (and commanded 0 V).
inline constexpr int kExitPeerLost = trip_reason_info(TripReason::kPeerLost).exit_code;
// Commands missed in a row before rig-sim's watchdog puts the valve at 0 V.
inline constexpr int kDefaultWatchdogPeriods = 5;
// The longest wait for the other side (--wait), s: a larger one would overflow
// the monotonic clock's nanoseconds; the programs refuse it (exit 2).
inline constexpr double kMaxWaitS = 1e6;

// A fresh session nonce from the kernel's random source (getrandom), never 0.
// Throws std::runtime_error if the kernel has none.
std::uint64_t new_session_nonce();

// Who a session is with: a datagram belongs to it only when it comes from the
// peer's address and port and carries the session's nonce. Everything else is
// dropped and counted by the receiver (a stranger on the machine cannot send a
// command, a measurement or a stop into the session).
struct SessionBinding {
  sockaddr_in peer{};
  std::uint64_t nonce = 0;
  bool accepts(const sockaddr_in& from, const Datagram& d) const noexcept {
    return nonce != 0 && d.session == nonce && from.sin_family == peer.sin_family &&
           from.sin_addr.s_addr == peer.sin_addr.s_addr && from.sin_port == peer.sin_port;
  }
};

}  // namespace ehagp::rig
