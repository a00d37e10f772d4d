#!/usr/bin/env python3
"""The Python module's speed (issue 25): environment steps per second through Python against the
same loop in C++ in the same process, and the vector environment's scaling over threads.

Each figure is the median of --repetitions runs. A step is one 50 Hz control tick (10 physics steps
of the 6-car training race). The loop replays the actions of the simulator's test driver over a lap
(slipstream._core.centerline_actions), so that the C++ loop (_core.replay) and the Python loop
(env.step per action) race the same lap; their difference is what Python adds per step.

Usage: build/python/python scripts/python_bench.py [--repetitions N] [--markdown]
"""

import argparse
import os
import statistics
import sys
import time

import numpy as np

import slipstream
from slipstream import _core


def median_rate(run, steps, repetitions):
    """steps / the median wall time of `run()` (which returns its own time or None)."""
    times = []
    for _ in range(repetitions):
        t0 = time.perf_counter()
        measured = run()
        times.append(measured if measured is not None else time.perf_counter() - t0)
    return steps / statistics.median(times)


def python_loop(env, actions):
    def run():
        env.reset(seed=0)
        step = env.step
        t0 = time.perf_counter()
        for a in actions:
            step(a)
        return time.perf_counter() - t0
    return run


def single(lidar, repetitions):
    env = slipstream.RaceEnv("aichallenge2021-train", lidar=lidar)
    actions = _core.centerline_actions(env._core, 0)
    cpp = median_rate(lambda: _core.replay(env._core, actions, 0), len(actions), repetitions)
    py = median_rate(python_loop(env, list(actions)), len(actions), repetitions)
    return len(actions), cpp, py


def vector(n, threads, actions, repetitions):
    vec = slipstream.VectorRaceEnv(n, scenario="aichallenge2021-train", threads=threads)
    batch = [np.repeat(a[None, :], n, axis=0) for a in actions]

    def run():
        vec.reset(seed=0)
        t0 = time.perf_counter()
        for a in batch:
            vec.step(a)
        return time.perf_counter() - t0
    return vec.threads, median_rate(run, n * len(actions), repetitions)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repetitions", type=int, default=5, help="runs per figure (median)")
    parser.add_argument("--markdown", action="store_true", help="print markdown tables")
    args = parser.parse_args()
    if args.repetitions < 1:
        parser.error("--repetitions must be >= 1")
    cores = sorted(os.sched_getaffinity(0))

    # One environment on one core (the process pinned to the first).
    os.sched_setaffinity(0, {cores[0]})
    rows = []
    for lidar in (None, "competition"):
        steps, cpp, py = single(lidar, args.repetitions)
        rows.append((lidar or "none", steps, cpp, py))
    os.sched_setaffinity(0, set(cores))

    env = slipstream.RaceEnv("aichallenge2021-train")
    actions = _core.centerline_actions(env._core, 0)
    vec_rows = []
    for n, threads in ((2, 1), (2, 2), (4, 1), (4, 2)):
        used, rate = vector(n, threads, actions, args.repetitions)
        vec_rows.append((n, used, rate))

    if args.markdown:
        print("| LiDAR | steps | C++ loop | Python loop | Python / C++ | Python's cost per step |")
        print("|---|---|---|---|---|---|")
        for lidar, steps, cpp, py in rows:
            print(f"| {lidar} | {steps} | {cpp:,.0f} steps/s | {py:,.0f} steps/s | {py / cpp:.3f} "
                  f"| {1e6 * (1 / py - 1 / cpp):.2f} µs |")
        print()
        print("| environments | threads | env steps/s | over 1 thread |")
        print("|---|---|---|---|")
        base = {}
        for n, used, rate in vec_rows:
            base.setdefault(n, rate)
            print(f"| {n} | {used} | {rate:,.0f} | {rate / base[n]:.2f}x |")
    else:
        for lidar, steps, cpp, py in rows:
            print(f"single env, lidar {lidar}: C++ {cpp:,.0f} steps/s, Python {py:,.0f} steps/s "
                  f"(ratio {py / cpp:.3f}, {1e6 * (1 / py - 1 / cpp):.2f} us/step)")
        for n, used, rate in vec_rows:
            print(f"vector env n={n}, {used} threads: {rate:,.0f} env steps/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
