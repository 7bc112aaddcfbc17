#pragma once
// Test hooks, compiled in always: MEXI_TEST_KILL_AT=<point> makes the process raise SIGKILL at
// the named point of a writer, so that tests can show what a writer killed there leaves;
// MEXI_TEST_STOP_AT=<point> makes it raise SIGSTOP there, holding its folder until the test
// sends SIGCONT (docs/reliability.md, "A run killed, two writers"). Unset, each call is a
// comparison with a value read once.
//
// The points, in a run's order: locked (the output folder's lock taken, its staging folder made),
// assembled (the scene built in the staging folder), first_tick, tick:<k> (after tick k),
// speech (before speech.wav), video (before the video's sound is muxed in), plot (before
// state.png), summary (before summary.json), report (before report.html), swap (before the
// staging folder is swapped into place), swapped (just after).

#include <string_view>

namespace mexi {

/// Raises SIGKILL (SIGSTOP) when MEXI_TEST_KILL_AT (MEXI_TEST_STOP_AT) names `point`.
void KillPoint(std::string_view point);

/// The same for the point tick:<k> of this tick k.
void KillAfterTick(int k);

}  // namespace mexi
