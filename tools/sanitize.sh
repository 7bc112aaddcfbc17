#!/usr/bin/env bash
# ASan + UBSan + LeakSanitizer (docs/reliability.md#sanitizers-asan--ubsan--leaksanitizer-gcc): configures the
# gcc preset `asan` in build-asan, builds the libraries, `mexi` and the test executables but the
# end-to-end ones (label e2e; no benchmarks) and runs them under the sanitizers: every library's
# unit tests, the app tests, the input, run-ending and run-fault tests and `mexi run --viewer`
# (which start `mexi`), the viewer and GL tests, the fuzz replays (label regression) and two
# scenario runs (walk_up; toy_wave on the mock backend), leak checks on for every test and every
# `mexi` they start; any report fails its test.
# Left out: the end-to-end tests (label e2e: the other 19 scenario runs, the serial loop over a
# pty, the serial-fault relay, the perception scene; each runs project code that the tests above
# run under the sanitizers too, for longer), the fuzzing (label fuzz,
# only in the fuzz build: tools/fuzz.sh), the cluster and browser tests (labels cluster, browser:
# Slurm's job array and Chromium's rendering of the report) and the soak (label soak: a simulated
# hour; what it checks, memory over an hour, is measured in the ordinary build).
#   tools/sanitize.sh --ci            # what CI runs (.ci/run)
#   tools/sanitize.sh                 # the same
#   tools/sanitize.sh -R Batch        # extra arguments pass through to ctest
#   cmake --preset asan -DMEXI_SANITIZE_E2E=ON && MEXI_SANITIZE_EXCLUDE='fuzz|soak|cluster|browser' tools/sanitize.sh
#                                     # the end-to-end tests too, as CI ran them until 2026-12-22
set -euo pipefail
cd "$(dirname "$0")/.."
[ "${1:-}" = "--ci" ] && shift
jobs=${MEXI_JOBS:-$(nproc)}
exclude=${MEXI_SANITIZE_EXCLUDE:-fuzz|soak|cluster|browser|e2e}
start=$(date +%s)
# intercept_tls_get_addr=0: gcc 12's LeakSanitizer misreads some dynamic TLS blocks (a library
# dlopen()ed with thread-locals, e.g. OpenCV's libOpenCL.so.1) as a glibc 2.19 block with a header,
# takes a garbage range from it and its tracer dies (SIGSEGV) scanning that at exit
# (google/sanitizers#1322; docs/reliability.md). glibc 2.36 allocates those blocks with malloc,
# so what they point to is still found through the heap: no leak goes unseen.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/lsan.supp:print_suppressions=0}
echo "sanitize: load average $(cut -d' ' -f1-3 /proc/loadavg) at the start"
cmake --preset asan >/dev/null
cmake --build build-asan -j"$jobs"
built=$(date +%s)
echo "sanitize: built in $(( built - start )) s, load average $(cut -d' ' -f1-3 /proc/loadavg)"
rc=0
ctest --test-dir build-asan --output-on-failure -j"$jobs" --label-exclude "$exclude" --timeout 900 "$@" || rc=$?
echo "sanitize: tests in $(( $(date +%s) - built )) s, total $(( $(date +%s) - start )) s," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg), ctest exit $rc"
exit $rc
