"""Will this motion run on the TMBS, and how does the closed loop follow a step?

A heave and pitch motion is checked against the actuator limits (tmbs.trajectory), its summary
printed (and plotted when matplotlib is there), then a 1 in heave step is run through the
closed loop (tmbs.servo) and its rise time and overshoot measured.

    PYTHONPATH=build/default/python python3 python/examples/check_a_motion.py [PLOT_DIR]

The test suite runs it (python/tests/test_example.py) and checks what it prints.
"""

from __future__ import annotations

import sys

import numpy as np
import numpy.typing as npt

import tmbs


def heave_and_pitch(duration_s: float = 2.0,
                    rate_hz: float = 200.0) -> tuple[npt.NDArray[np.float64],
                                                     npt.NDArray[np.float64]]:
    """T [s] and poses [rad, in]: 10 in of heave at 1 Hz and 5 deg of pitch at 0.5 Hz."""
    t_s = np.arange(0.0, duration_s, 1.0 / rate_hz)
    poses = np.zeros((t_s.size, 6))
    poses[:, 5] = 10.0 * np.sin(2.0 * np.pi * 1.0 * t_s)
    poses[:, 1] = np.radians(5.0) * np.sin(2.0 * np.pi * 0.5 * t_s)
    return t_s, poses


def check_motion() -> tmbs.Trajectory:
    t_s, poses = heave_and_pitch()
    motion = tmbs.trajectory(t_s, poses, stroke=(130.0, 190.0), max_speed=70.0,
                             force=(-60000.0, 60000.0))
    within = int(np.count_nonzero(motion.status == "ok"))
    print(f"rows within the limits: {within} of {motion.T.size}")
    outside = motion.status != "ok"
    if outside.any():
        first = int(np.argmax(outside))
        print(f"first row outside: T = {motion.T[first]:.3f} s, {motion.status[first]}")
    for quantity, values, unit in (("L", motion.L, "in"), ("LD", motion.LD, "in/s"),
                                   ("Q", motion.Q, "lb")):
        row, actuator = np.unravel_index(np.argmax(np.abs(values)), values.shape)
        print(f"largest |{quantity}|: {abs(values[row, actuator]):.6g} {unit} "
              f"(actuator {actuator + 1} at T = {motion.T[row]:.3f} s)")
    return motion


def step_response() -> tmbs.ServoRun:
    run = tmbs.servo(step=("Z", 1.0), end_time=1.0)
    heave_in = run.pose[:, 5]
    rise_s = run.T[np.argmax(heave_in >= 0.9)] - run.T[np.argmax(heave_in >= 0.1)]
    print(f"servo step Z 1 in: rise time (10-90 %) {rise_s:.4f} s, overshoot "
          f"{max(heave_in.max() - 1.0, 0.0) * 100.0:.3f} %, run {run.outcome}")
    return run


def plot(motion: tmbs.Trajectory, run: tmbs.ServoRun, folder: str) -> None:
    try:
        import matplotlib  # type: ignore[import]
    except ImportError:
        print("matplotlib is not there: no plot")
        return
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # type: ignore[import]

    figure, (lengths_axes, forces_axes, step_axes) = plt.subplots(3, 1, figsize=(8, 9))
    lengths_axes.plot(motion.T, motion.L)
    lengths_axes.set_ylabel("L [in]")
    forces_axes.plot(motion.T, motion.Q)
    forces_axes.set_ylabel("Q [lb]")
    step_axes.plot(run.T, run.pose[:, 5])
    step_axes.set_xlabel("T [s]")
    step_axes.set_ylabel("Z [in]")
    figure.savefig(f"{folder}/check_a_motion.png")
    print(f"plot: {folder}/check_a_motion.png")


def main(arguments: list[str]) -> int:
    motion = check_motion()
    run = step_response()
    if arguments:
        plot(motion, run, arguments[0])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
