"""python/examples/check_a_motion.py runs, and what it prints holds against independent
computations: the largest length against tmbs.lengths of the poses, the largest rate against
central differences of those lengths, the rows outside against the rates, and the step's
overshoot against the second-order loop it is designed to be."""

import math
import os
import subprocess
import sys

import numpy as np

import tmbs
from conftest import SOURCE_DIR

EXAMPLE = os.path.join(SOURCE_DIR, "python", "examples", "check_a_motion.py")
sys.path.insert(0, os.path.dirname(EXAMPLE))
import check_a_motion  # noqa: E402 (the example's own motion, for the checks)


def printed_lines(tmp_path):
    environment = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(tmbs.__file__)))
    completed = subprocess.run([sys.executable, EXAMPLE, str(tmp_path)], env=environment,
                               capture_output=True, text=True, check=False)
    assert completed.returncode == 0, completed.stderr
    return completed.stdout.splitlines()


def value_after(lines, start, unit):
    line = next(line for line in lines if line.startswith(start))
    return float(line[len(start):].split(unit)[0])


def test_the_example_prints_what_the_motion_and_the_loop_do(tmp_path):
    lines = printed_lines(tmp_path)
    t_s, poses = check_a_motion.heave_and_pitch()
    lengths_in = tmbs.lengths(poses).L
    # Printed with 6 significant digits.
    assert math.isclose(value_after(lines, "largest |L|: ", " in"), np.abs(lengths_in).max(),
                        rel_tol=1e-5)
    # Central differences of the lengths at 200 Hz: the error is h^2/6 |L'''| ~ 0.01 in/s here
    # (|L'''| <= (2 pi)^3 * 10 in/s^3 at most, h = 5 ms), against 70 in/s.
    rates_fd = (lengths_in[2:] - lengths_in[:-2]) / (2.0 * (t_s[1] - t_s[0]))
    assert math.isclose(value_after(lines, "largest |LD|: ", " in/s"), np.abs(rates_fd).max(),
                        rel_tol=1e-3)
    # The rows outside are those of a rate above 70 in/s (the stroke and the forces hold
    # everywhere on this motion: 173 in < 190 in, 33 klb < 60 klb), so the count follows from
    # the differences, give or take the rows within 0.1 in/s of the limit.
    within = int(lines[0].split(": ")[1].split(" of ")[0])
    fast_rows = np.count_nonzero(np.abs(rates_fd).max(axis=1) > 70.0)
    assert abs((t_s.size - within) - fast_rows) <= 2
    assert "max_speed" in next(line for line in lines if line.startswith("first row outside"))
    # The loop is designed as wn = 2 pi 5 Hz, zeta = 0.7 (ideal actuators, decoupled by D):
    # a second-order step overshoots exp(-pi zeta / sqrt(1 - zeta^2)) = 4.599 %; the peak is
    # sampled every 5 ms (an error below 0.02 points at this curvature).
    step_line = next(line for line in lines if line.startswith("servo step"))
    overshoot = float(step_line.split("overshoot ")[1].split(" %")[0])
    zeta = 0.7
    assert abs(overshoot - 100.0 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))) < 0.05
    assert step_line.endswith("run ok")
