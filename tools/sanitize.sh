#!/usr/bin/env bash
# ASan + UBSan (docs/reliability.md): configures the gcc preset `asan` in build-asan, builds,
# and runs the unit and integration tests under the sanitizers; any report fails the test.
# The scenario runs (label scenario), fuzzing and the soak are left out: they repeat what the
# tests cover at many times the cost under ASan.
#   tools/sanitize.sh                 # everything but scenario|fuzz|soak
#   tools/sanitize.sh -R Batch        # extra ctest arguments pass through
#   tools/sanitize.sh --ci            # what CI runs: the unit tests of the towers that need no GL
#                                     # (firmware, hardware, scenario, behaviour, emotion, speech,
#                                     # perception, the fuzz regressions), built alone
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${MEXI_JOBS:-$(nproc)}
start=$(date +%s)
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/lsan.supp:print_suppressions=0}
cmake --preset asan >/dev/null

if [ "${1:-}" = "--ci" ]; then
  # the tests that exercise MEXI's own code without MuJoCo's GL or the whole app: they build in a
  # fraction of the full ASan build's time and still cover every parser, the firmware, the
  # accumulator, the emotion engine, segmentation and the serial link
  tests=(firmware_sim/firmware_sim_test hardware/hardware_test scenario/scenario_test behavior/behavior_test
         emotion/emotion_test speech/speech_test perception/perception_test
         fuzz/fuzz_scenario_replay fuzz/fuzz_firmware_replay fuzz/fuzz_calibration_replay)
  targets=()
  for t in "${tests[@]}"; do targets+=("$(basename "$t")"); done
  cmake --build build-asan -j"$jobs" --target "${targets[@]}"
  built=$(date +%s)
  echo "sanitize --ci: built in $(( built - start )) s"
  rc=0
  for t in "${tests[@]}"; do
    options=$ASAN_OPTIONS
    # LeakSanitizer's own tracer dies at the perception tests' exit (see docs/reliability.md)
    [ "$t" = perception/perception_test ] && options="$options:detect_leaks=0"
    args=()
    case "$t" in  # a replay target reads its seed corpus and regression inputs
      fuzz/fuzz_*_replay) name=${t#fuzz/fuzz_}; name=${name%_replay}
                          args=("tests/fuzz/corpus/$name")
                          [ -d "tests/fuzz/regressions/$name" ] && args+=("tests/fuzz/regressions/$name") ;;
    esac
    log="build-asan/tests/$(basename "$t").sanitize.log"
    if ! ASAN_OPTIONS=$options "build-asan/tests/$t" "${args[@]}" > "$log" 2>&1; then
      echo "sanitize --ci: $t FAILED"; tail -40 "$log"; rc=1
    else
      echo "sanitize --ci: $t clean"
    fi
  done
  echo "sanitize --ci: tests in $(( $(date +%s) - built )) s, total $(( $(date +%s) - start )) s"
  exit $rc
fi

cmake --build build-asan -j"$jobs"
built=$(date +%s)
echo "sanitize: built in $(( built - start )) s"
rc=0
ctest --test-dir build-asan --output-on-failure -j"$jobs" --label-exclude "scenario|fuzz|soak|perception" --timeout 900 "$@" || rc=$?
# the perception tests pass, but LeakSanitizer's own tracer dies (SIGSEGV) when it checks for
# leaks at their exit (cause not pinned down): for them ASan and UBSan stay on, leak checks off
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L perception --label-exclude "scenario|fuzz|soak" --timeout 900 "$@" || rc=$?
echo "sanitize: tests in $(( $(date +%s) - built )) s, total $(( $(date +%s) - start )) s, ctest exit $rc"
exit $rc
