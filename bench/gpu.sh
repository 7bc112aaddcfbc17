#!/usr/bin/env bash
# `mexi bench --json` twice, the eyes drawn through EGL (a GPU device where the driver offers
# one, else Mesa's surfaceless platform) and through OSMesa in software, and the figures side by
# side (docs/performance.md, "The GPU path"). Builds mexi first when BUILD_DIR has none.
#   bench/gpu.sh [BUILD_DIR] [SIMULATED_SECONDS]      (defaults: build 20)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
seconds=${2:-20}
if [[ ! -x "$build/mexi" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build" -j"$(nproc)" --target mexi
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the shipped run settings with only the GL platform changed
sed 's/^gl: .*/gl: egl/' config/run.yaml >"$tmp/egl.yaml"
grep -q '^gl: egl' "$tmp/egl.yaml" || { echo "gpu.sh: config/run.yaml has no 'gl:' line" >&2; exit 2; }
"$build/mexi" bench --json --no-haar --seconds "$seconds" --config "$tmp/egl.yaml" >"$tmp/egl.json"
"$build/mexi" bench --json --no-haar --seconds "$seconds" >"$tmp/cpu.json"
/usr/bin/python3 - "$tmp/cpu.json" "$tmp/egl.json" <<'PY'
import json, sys
cpu, egl = (json.load(open(p)) for p in sys.argv[1:3])
print(f"OSMesa: {cpu['renderer']}")
print(f"EGL:    {egl['renderer']}")
rows = [("full loop, x real time", "rtf_full", "{:.1f}"),
        ("render only, x real time", "rtf_render_only", "{:.1f}"),
        ("physics only, x real time", "rtf_physics_only", "{:.1f}"),
        ("full / render only", "full_over_render_only", "{:.3f}"),
        ("perception, ms a tick", "perception_ms", "{:.2f}"),
        ("peak memory, MB", "peak_rss_mb", "{:.0f}")]
print(f"{'':28} {'OSMesa':>28} {'EGL':>28}")
for name, key, fmt in rows:
    print(f"{name:28} {fmt.format(cpu[key]):>28} {fmt.format(egl[key]):>28}")
print(f"{'render, ms a tick':28} {cpu['stage_ms']['render']:>28.2f} {egl['stage_ms']['render']:>28.2f}")
print(f"{'start-up, s':28} {cpu['startup_s']['total']:>28.3f} {egl['startup_s']['total']:>28.3f}")
print(f"load average before/after: {cpu['load_average_1min']} (OSMesa), {egl['load_average_1min']} (EGL)")
renderer = egl["renderer"].lower()
if "llvmpipe" in renderer or "softpipe" in renderer:
    print("note: EGL ran on Mesa's software rasteriser: no GPU here (surfaceless platform)")
PY
