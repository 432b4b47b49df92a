#!/usr/bin/env python3
"""Writes the pose tables whose lengths the stored `tmbs pose` outputs beside this script
were computed from (seeded, so the tables are the same on every run):

  scattered.csv   300 poses uniform within +-0.35 rad and +-30 in (no trajectory)
  steps.csv       300 poses of a random walk, steps up to 0.01 rad and 1 in
  trajectory.csv  400 rows of a 1 kHz motion (sines in every degree of freedom)

Their lengths come from `tmbs lengths` (regenerate.sh); refused rows are added there."""
import math
import random

ANGLES = ("EUx", "EUy", "EUz")
OFFSETS = ("X", "Y", "Z")


def write(name, poses):
    with open(name, "w") as out:
        out.write(",".join(ANGLES + OFFSETS) + "\n")
        for pose in poses:
            out.write(",".join(repr(v) for v in pose) + "\n")


def main():
    rng = random.Random(20261224)
    write("scattered.csv", [[rng.uniform(-0.35, 0.35) for _ in range(3)] +
                            [rng.uniform(-30.0, 30.0) for _ in range(3)] for _ in range(300)])
    pose = [0.0] * 6
    walk = []
    for _ in range(300):
        pose = [min(max(v + rng.uniform(-0.01, 0.01), -0.35), 0.35) for v in pose[:3]] + \
               [min(max(v + rng.uniform(-1.0, 1.0), -30.0), 30.0) for v in pose[3:]]
        walk.append(pose)
    write("steps.csv", walk)
    amplitude = (0.2, 0.15, 0.25, 12.0, 10.0, 20.0)
    frequency = (0.7, 1.1, 0.5, 0.9, 1.3, 1.7)  # [Hz]
    write("trajectory.csv", [[a * math.sin(2.0 * math.pi * f * k / 1000.0 + 0.3 * j)
                              for j, (a, f) in enumerate(zip(amplitude, frequency))]
                             for k in range(400)])


if __name__ == "__main__":
    main()
