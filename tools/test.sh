#!/usr/bin/env bash
# README command 2: install everything, build everything, and run the whole test suite (what CI
# runs): unit and integration tests, every scenario in scenarios/ headless with its expectations,
# the viewer's tests under Xvfb and the cluster test on a real single-node Slurm.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh test
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEXI_BUILD_TESTS=ON -DMEXI_BUILD_BENCH=ON >/dev/null
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --label-exclude "soak|fuzz"
