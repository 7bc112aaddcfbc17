#!/bin/sh
# run_fuzz.sh FUZZER SECONDS CORPUS REGRESSIONS ARTIFACT_DIR [DICT]
# Fuzzes for SECONDS on a temporary copy of the seed corpus (the repository is never written),
# with the regression inputs as extra seeds; a crash leaves its input in ARTIFACT_DIR.
set -eu
fuzzer=$1 seconds=$2 corpus=$3 regressions=$4 artifacts=$5 dict=${6:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$corpus/." "$work/"
mkdir -p "$artifacts"
set -- -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts/"
[ -n "$dict" ] && set -- "$@" -dict="$dict"
seeds=""
[ -n "$regressions" ] && [ -d "$regressions" ] && seeds=$regressions
echo "$fuzzer $* $work $seeds"
# shellcheck disable=SC2086
rc=0
"$fuzzer" "$@" "$work" $seeds || rc=$?
exit $rc
