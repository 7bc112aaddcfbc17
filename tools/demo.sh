#!/usr/bin/env bash
# README command 1: install what running and building need (no test packages), build mexi alone,
# and run the example scenario headless with a video.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh build
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEXI_BUILD_TESTS=OFF -DMEXI_BUILD_BENCH=OFF >/dev/null
cmake --build build -j"$(nproc)" --target mexi
scenario=${1:-scenarios/walk_up.yaml}
./build/mexi run "$scenario" --record
