#!/usr/bin/env bash
# README command 2: install everything, build everything, and run the whole test suite (what CI
# runs): unit and integration tests, every scenario in scenarios/ headless with its expectations,
# the viewer's tests under Xvfb and the cluster test on a real single-node Slurm.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh test
# line tables only (-g1): a backtrace keeps its files and lines, the code is the same as with -g,
# and the build takes about 0.74 of the time (docs/performance.md, "CI time, step by step")
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEXI_BUILD_TESTS=ON -DMEXI_BUILD_BENCH=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" >/dev/null
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --label-exclude "soak|fuzz"
