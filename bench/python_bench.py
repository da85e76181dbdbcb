#!/usr/bin/python3
"""Cost of a planner cycle through the Python module against the C++ benchmark's
(bench/planner_bench.cpp: the same seeded random commands, seed 42, changing every cycle).

  PYTHONPATH=build/python bench/python_bench.py [--repeats 7]

Per gait: update() called from a Python loop, and run_commands() over the whole array, each the
least of the repeats, in microseconds per cycle (docs/python.md)."""

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

import pedgait

CYCLES = 1 << 16


def commands():
    """The commands of planner_bench: the random sequence of seed 42, one per 30 ms cycle."""
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "seed42.yaml"
        p.write_text(f"name: seed42\nrandom:\n  seed: 42\n  duration: {CYCLES * 0.03}\n")
        log = pedgait.run(gait="creep", scenario=str(p)).log
    return np.column_stack([log["cmd_v"], log["cmd_w"]])[:CYCLES]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    cmds = commands()
    pairs = [(float(v), float(w)) for v, w in cmds]
    robot = pedgait.chariot3()
    print("| gait | update() from Python [µs] | run_commands() [µs] |\n|---|---|---|")
    for gait in ("trot", "pace", "creep", "free"):
        loop, vec = [], []
        for _ in range(args.repeats):
            p = pedgait.Planner(robot, gait)
            update = p.update
            t0 = time.perf_counter()
            for v, w in pairs:
                update(v, w)
            loop.append((time.perf_counter() - t0) / len(pairs))
            p = pedgait.Planner(robot, gait)
            t0 = time.perf_counter()
            p.run_commands(cmds)
            vec.append((time.perf_counter() - t0) / len(pairs))
        print(f"| {gait} | {1e6 * min(loop):.2f} | {1e6 * min(vec):.2f} |")


if __name__ == "__main__":
    main()
