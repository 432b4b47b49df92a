"""Times of the tmbs Python module (not a test: speed is measured, never asserted).

    PYTHONPATH=build/default/python python3 python/bench_tmbs.py
"""

import time

import numpy as np

import tmbs


def median_time(function, repeats=7):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main():
    rng = np.random.default_rng(1)
    poses = rng.uniform(-1, 1, size=(1_000_000, 6)) * [0.5, 0.5, 0.8, 30, 30, 30]
    t = median_time(lambda: tmbs.lengths(poses))
    print(f"tmbs.lengths, 1,000,000 poses: {t * 1e3:.1f} ms ({t * 1e3:.1f} ns a pose)")
    time_s = np.arange(0.0, 10.0, 1e-3)[:, None]
    trajectory = np.hstack([0.2 * np.sin(time_s), 0.1 * np.sin(2 * time_s), 0.05 * np.sin(time_s),
                            10 * np.sin(time_s), 5 * np.cos(time_s), 8 * np.sin(3 * time_s)])
    lengths = tmbs.lengths(trajectory)
    t = median_time(lambda: tmbs.forward(lengths), repeats=3)
    print(f"tmbs.forward warm, 1 kHz trajectory: {t / len(lengths) * 1e6:.3f} us a pose")
    t = median_time(lambda: tmbs.forward(lengths, warm=False), repeats=3)
    print(f"tmbs.forward cold, same rows: {t / len(lengths) * 1e6:.3f} us a pose")


if __name__ == "__main__":
    main()
