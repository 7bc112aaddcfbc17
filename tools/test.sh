#!/usr/bin/env bash
# README command 2: set up, build, and run the whole test suite (what CI runs): unit and
# integration tests, and every scenario in scenarios/ headless with its expectations.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh build
ctest --test-dir build --output-on-failure -j"$(nproc)" --label-exclude "soak|fuzz"
