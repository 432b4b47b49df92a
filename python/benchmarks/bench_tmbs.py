"""Times of the tmbs Python module (not a test: speed is measured, never asserted).

    PYTHONPATH=build/default/python /usr/bin/python3 python/benchmarks/bench_tmbs.py

Each time is the median of several runs of the call after one untimed run; wall clock
(time.perf_counter) and the process's CPU time (time.process_time) are both given, with the
load average, since the machine may be shared.
"""

import os
import time

import numpy as np

import tmbs


def median_times(function, repeats):
    """Median wall and CPU seconds of `repeats` calls, after one untimed call."""
    function()
    wall, cpu = [], []
    for _ in range(repeats):
        start_wall, start_cpu = time.perf_counter(), time.process_time()
        function()
        cpu.append(time.process_time() - start_cpu)
        wall.append(time.perf_counter() - start_wall)
    return float(np.median(wall)), float(np.median(cpu))


def report(name, function, count, unit, repeats=7):
    wall, cpu = median_times(function, repeats)
    scale = {"ns": 1e9, "us": 1e6}[unit]
    print(f"{name}: {wall * 1e3:.2f} ms wall, {cpu * 1e3:.2f} ms CPU; "
          f"{wall / count * scale:.3f} {unit} a row wall, {cpu / count * scale:.3f} {unit} CPU")


def trajectory(seconds, rate_hz):
    """A smooth motion of all six axes sampled at rate_hz (angles to 0.2 rad, offsets 10 in)."""
    t = np.arange(0.0, seconds, 1.0 / rate_hz)[:, None]
    return np.hstack([0.2 * np.sin(t), 0.1 * np.sin(2 * t), 0.05 * np.sin(t),
                      10 * np.sin(t), 5 * np.cos(t), 8 * np.sin(3 * t)])


def main():
    print("load average %.2f %.2f %.2f" % os.getloadavg())
    rng = np.random.default_rng(1)
    poses = rng.uniform(-1, 1, size=(1_000_000, 6)) * [0.5, 0.5, 0.8, 30, 30, 30]
    report("tmbs.lengths, 1,000,000 random poses", lambda: tmbs.lengths(poses), len(poses), "ns")
    fortran = np.asfortranarray(poses)
    report("tmbs.lengths, the same poses F-contiguous", lambda: tmbs.lengths(fortran),
           len(poses), "ns")

    lengths = tmbs.lengths(trajectory(10.0, 1000.0)).L  # 10,000 rows at 1 kHz
    warm = tmbs.forward(lengths)
    starts = {name: int((warm.start == name).sum()) for name in ("cold", "warm", "restarted")}
    print(f"  (trajectory rows: {starts}, mean iterations {warm.iterations.mean():.2f}, "
          f"all certified: {bool(warm.certified.all())})")
    report("tmbs.forward warm, 10,000 rows of a 1 kHz trajectory", lambda: tmbs.forward(lengths),
           len(lengths), "us", repeats=5)
    report("tmbs.forward warm, the same rows, certify=False",
           lambda: tmbs.forward(lengths, certify=False), len(lengths), "us", repeats=5)
    report("tmbs.forward cold (warm=False), the same rows",
           lambda: tmbs.forward(lengths, warm=False), len(lengths), "us", repeats=5)
    # One call for one row, as a 1 kHz loop would make it: from the previous pose (the guess).
    previous, row = warm.pose[499], lengths[500]
    report("tmbs.forward, one (6,) row from the previous pose, certify=False",
           lambda: tmbs.forward(row, initial_guess=previous, certify=False), 1, "us", repeats=2001)
    report("tmbs.forward, one (6,) row from the previous pose, certified",
           lambda: tmbs.forward(row, initial_guess=previous), 1, "us", repeats=2001)
    random_lengths = tmbs.lengths(poses[:10_000]).L
    report("tmbs.forward, 10,000 random rows (no trajectory)",
           lambda: tmbs.forward(random_lengths), len(random_lengths), "us", repeats=5)
    print("load average %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
