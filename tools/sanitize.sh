#!/usr/bin/env bash
# ASan + UBSan (docs/reliability.md): configures the gcc preset `asan` in build-asan, builds,
# and runs the unit and integration tests under the sanitizers; any report fails the test.
# The scenario runs (label scenario), fuzzing and the soak are left out: they repeat what the
# tests cover at many times the cost under ASan.
#   tools/sanitize.sh                 # everything but scenario|fuzz|soak
#   tools/sanitize.sh -R Batch        # extra ctest arguments pass through
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${MEXI_JOBS:-$(nproc)}
start=$(date +%s)
cmake --preset asan >/dev/null
cmake --build build-asan -j"$jobs"
built=$(date +%s)
echo "sanitize: built in $(( built - start )) s"
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/lsan.supp:print_suppressions=0}
rc=0
ctest --test-dir build-asan --output-on-failure -j"$jobs" --label-exclude "scenario|fuzz|soak|perception" --timeout 900 "$@" || rc=$?
# the perception tests pass, but LeakSanitizer's own tracer dies (SIGSEGV) when it checks for
# leaks at their exit (cause not pinned down): for them ASan and UBSan stay on, leak checks off
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L perception --label-exclude "scenario|fuzz|soak" --timeout 900 "$@" || rc=$?
echo "sanitize: tests in $(( $(date +%s) - built )) s, total $(( $(date +%s) - start )) s, ctest exit $rc"
exit $rc
