#!/usr/bin/env python3
"""The first run from Python: walk_up headless for a few seconds, tick by tick, printing
FollowFace's weight as the visitor comes closer (docs/python.md).

    PYTHONPATH=build/python:python /usr/bin/python3 examples/first_run.py --seconds 5
"""
import argparse
import time

import mexi


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="scenarios/walk_up.yaml")
    parser.add_argument("--seconds", type=float, default=5.0, help="simulated seconds to run")
    args = parser.parse_args()

    twin = mexi.Twin(args.scenario, seed=1)
    start = time.perf_counter()
    while not twin.done and twin.t < args.seconds - 1e-9:
        rec = twin.step()
        if rec.k % 25 == 0:  # once a simulated second
            face = rec.signals["percept.face.strength"]
            weight = rec.signals["behavior.FollowFace.weight"]
            print(f"t={rec.t:4.1f} s  percept.face.strength={face:.3f}  behavior.FollowFace.weight={weight:.3f}")
    wall = time.perf_counter() - start
    left, right = twin.eyes()
    print(f"{twin.ticks} ticks ({twin.t:.1f} s simulated) in {wall:.2f} s wall; eyes {left.shape} {left.dtype}")


if __name__ == "__main__":
    main()
