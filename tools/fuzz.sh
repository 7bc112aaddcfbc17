#!/usr/bin/env bash
# Fuzzing (docs/reliability.md): configures the clang preset `fuzz` in build-fuzz, builds the
# libFuzzer targets and runs each on its seed corpus for MEXI_FUZZ_SECONDS (default 30), two
# targets at a time (MEXI_JOBS, one core each); docs/reliability.md#fuzzing-libfuzzer-clang-14 says
# why 30 s: what the targets found, they found on the first pass over the seeds, and their
# coverage stops growing well before that. Longer runs are for a change to a loader or the parser.
#   tools/fuzz.sh                      # all targets, 30 s each
#   MEXI_FUZZ_SECONDS=600 tools/fuzz.sh -R firmware   # extra ctest arguments pass through
# A crash leaves its input in build-fuzz/tests/fuzz/artifacts/<target>/; copy it to
# tests/fuzz/regressions/<target>/ so the default build replays it (ctest -L regression).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${MEXI_FUZZ_SECONDS:-30}
jobs=${MEXI_JOBS:-$(nproc)}
start=$(date +%s)
cmake --preset fuzz -DMEXI_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build build-fuzz -j"$jobs"
echo "fuzz: built in $(( $(date +%s) - start )) s"
# each target uses one core: MEXI_JOBS of them at a time (CI: both cores, nothing else running)
# the figures (runs, execs/s, corpus) of each target, and everything about a failure
rc=0
ctest --test-dir build-fuzz -L fuzz -V -j"$jobs" "$@" >build-fuzz/fuzz.log 2>&1 || rc=$?
grep -E "^[0-9]+: (Done|stat::number|stat::average|stat::new|corpus:|#.*DONE)|Test +#|tests passed|FAILED|deadly|what\(\)|SUMMARY" build-fuzz/fuzz.log || true
[ "$rc" -eq 0 ] || echo "fuzz: a target failed; its log: build-fuzz/fuzz.log, crash inputs: build-fuzz/tests/fuzz/artifacts/"
echo "fuzz: done in $(( $(date +%s) - start )) s, exit $rc"
exit $rc
