#!/usr/bin/env bash
# Fuzzing (docs/reliability.md): configures the clang preset `fuzz` in build-fuzz, builds the
# libFuzzer targets and runs each on its seed corpus for MEXI_FUZZ_SECONDS (default 60).
#   tools/fuzz.sh                      # all targets, 60 s each
#   MEXI_FUZZ_SECONDS=600 tools/fuzz.sh -R firmware   # extra ctest arguments pass through
# A crash leaves its input in build-fuzz/tests/fuzz/artifacts/<target>/; copy it to
# tests/fuzz/regressions/<target>/ so the default build replays it (ctest -L regression).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${MEXI_FUZZ_SECONDS:-60}
jobs=${MEXI_JOBS:-$(nproc)}
start=$(date +%s)
cmake --preset fuzz -DMEXI_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build build-fuzz -j"$jobs"
echo "fuzz: built in $(( $(date +%s) - start )) s"
# one target at a time: each uses a core, and its figures stay comparable
# the figures (runs, execs/s, corpus) of each target, and everything about a failure
rc=0
ctest --test-dir build-fuzz -L fuzz -V "$@" >build-fuzz/fuzz.log 2>&1 || rc=$?
grep -E "^[0-9]+: (Done|stat::number|stat::average|stat::new|corpus:|#.*DONE)|Test +#|tests passed|FAILED|deadly|what\(\)|SUMMARY" build-fuzz/fuzz.log || true
[ "$rc" -eq 0 ] || echo "fuzz: a target failed; its log: build-fuzz/fuzz.log, crash inputs: build-fuzz/tests/fuzz/artifacts/"
echo "fuzz: done in $(( $(date +%s) - start )) s, exit $rc"
exit $rc
