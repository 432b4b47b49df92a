#!/usr/bin/env python3
"""Writes data/hull-motion.csv: a synthetic hull motion for tmbs replay.

Heave, pitch and roll of a tracked vehicle's hull crossing rough ground, as band-limited
random motions: each a sum of cosines 1/30 Hz apart from 0.2 to 10 Hz with random phases and
amplitudes sqrt(2 S(f) df) from a spectrum S(f) shaped as the hull's own mode on its
suspension (a second-order resonance, damping ratio 0.3) over ground whose input falls with
frequency, scaled to an RMS. Faded in and out over 2 s so that it starts and ends at rest at
neutral. Pure Python and a fixed linear congruential generator: the file is the same on every
machine.
"""

import math
import sys

DURATION_S = 30.0
RATE_HZ = 200.0
FADE_S = 2.0
# (column, hull mode [Hz], RMS [rad or in])
MOTIONS = [("EUx", 1.0, 0.012), ("EUy", 1.3, 0.018), ("Z", 1.7, 0.9)]


def phases(count, seed):
    """count phases in [0, 2 pi) from a linear congruential generator (Knuth's MMIX)."""
    state = seed
    values = []
    for _ in range(count):
        state = (6364136223846793005 * state + 1442695040888963407) % (1 << 64)
        values.append(2.0 * math.pi * (state >> 11) / float(1 << 53))
    return values


def spectrum(f_hz, mode_hz):
    """The hull's mode on its suspension, damping 0.3, over ground input falling as 1/f."""
    r = f_hz / mode_hz
    resonance = 1.0 / ((1.0 - r * r) ** 2 + (2.0 * 0.3 * r) ** 2)
    return resonance / max(f_hz, 0.5)


def main():
    df = 1.0 / DURATION_S
    lines = [k * df for k in range(1, int(10.0 / df) + 1) if k * df >= 0.2]
    samples = int(round(DURATION_S * RATE_HZ)) + 1
    columns = {}
    for number, (name, mode_hz, rms) in enumerate(MOTIONS):
        amplitudes = [math.sqrt(2.0 * spectrum(f, mode_hz) * df) for f in lines]
        phase = phases(len(lines), 20261224 + number)
        values = []
        for s in range(samples):
            t = s / RATE_HZ
            values.append(sum(a * math.cos(2.0 * math.pi * f * t + p)
                              for a, f, p in zip(amplitudes, lines, phase)))
        for s in range(samples):
            t = s / RATE_HZ
            fade = min(1.0, t / FADE_S, (DURATION_S - t) / FADE_S)
            values[s] *= 0.5 - 0.5 * math.cos(math.pi * max(0.0, fade))
        scale = rms / math.sqrt(sum(v * v for v in values) / samples)
        columns[name] = [scale * v for v in values]
    out = sys.stdout
    out.write("# A synthetic hull motion for tmbs replay (made by scripts/make_hull_motion.py):\n")
    out.write("# heave, pitch and roll of a tracked vehicle's hull on rough ground, band-limited\n")
    out.write("# random motions 0.2-10 Hz with the spectrum of the hull's mode on its suspension\n")
    out.write("# (roll 1.0 Hz, pitch 1.3 Hz, heave 1.7 Hz, damping 0.3) over ground input falling\n")
    out.write("# as 1/f; RMS roll 0.012 rad, pitch 0.018 rad, heave 0.9 in; 30 s at 200 Hz, faded\n")
    out.write("# in and out over 2 s (at rest at neutral at both ends).\n")
    out.write("T [s],EUx [rad],EUy [rad],EUz [rad],X [in],Y [in],Z [in]\n")
    for s in range(samples):
        out.write("{:.3f},{:.6g},{:.6g},0,0,0,{:.6g}\n".format(
            s / RATE_HZ, columns["EUx"][s], columns["EUy"][s], columns["Z"][s]))


if __name__ == "__main__":
    main()
