#!/bin/sh
# run_fuzz.sh FUZZER SECONDS CORPUS REGRESSIONS ARTIFACT_DIR [DICT] [MAX_LEN]
# Fuzzes for SECONDS on a temporary copy of the seed corpus (the repository is never written),
# with the regression inputs as extra seeds; a crash leaves its input in ARTIFACT_DIR. MAX_LEN
# (bytes) lets inputs grow past libFuzzer's default (the longest seed, at most 4096).
set -eu
fuzzer=$1 seconds=$2 corpus=$3 regressions=$4 artifacts=$5 dict=${6:-} max_len=${7:-}
work=$(mktemp -d)
trap 'rm -rf "$work" "$work.log"' EXIT
cp -r "$corpus/." "$work/"
mkdir -p "$artifacts"
set -- -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts/"
[ -n "$dict" ] && set -- "$@" -dict="$dict"
[ -n "$max_len" ] && set -- "$@" -max_len="$max_len"
seeds=""
[ -n "$regressions" ] && [ -d "$regressions" ] && seeds=$regressions
echo "$fuzzer $* $work $seeds"
# shellcheck disable=SC2086
rc=0
"$fuzzer" "$@" "$work" $seeds >"$work.log" 2>&1 || rc=$?
# the whole log on failure (the crash and its input), else only the figures
if [ "$rc" -ne 0 ]; then tail -n 80 "$work.log"; else grep -E '^(Done|stat::)|DONE' "$work.log" || true; fi
echo "corpus: $(ls "$work" | wc -l) inputs after the run; exit $rc"
rm -f "$work.log"
exit $rc
