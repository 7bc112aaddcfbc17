#!/usr/bin/env bash
# README command 1: set up, build, and run the example scenario headless with a video.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh build
scenario=${1:-scenarios/walk_up.yaml}
./build/mexi run "$scenario" --record
