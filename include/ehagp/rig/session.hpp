#pragma once
// What both ends of a rig session agree on (docs/rig.md): the exit codes of
// `ehagp rig-sim` and examples/rig_loop beyond the CLI's 0/1/2/3/130.

namespace ehagp::rig {

// The other side stopped answering: rig-sim's watchdog put the valve at 0 V,
// or rig_loop saw no measurement for its --timeout periods (and commanded 0 V).
inline constexpr int kExitPeerLost = 4;
// Commands missed in a row before rig-sim's watchdog puts the valve at 0 V.
inline constexpr int kDefaultWatchdogPeriods = 5;

}  // namespace ehagp::rig
