"""Every tmbs function that takes or returns angles, with degrees=True against radians (to
1e-12), as the commands' --degrees; and tmbs.lengths's stroke check, as `tmbs lengths`."""

import os
import subprocess

import numpy as np
import pytest

import tmbs
from conftest import EXECUTABLE, LENGTHS, POSE, SOURCE_DIR, column, csv_text, run_cli

RATES = ["WX", "WY", "WZ", "VX", "VY", "VZ"]

# Degrees to radians rounds once (an ulp of the angle) and radians to degrees once more: the
# numbers computed from angles of at most ~1 rad move by a few 1e-16 relative, far inside this.
RTOL = 1e-12


def generated(n, seed, angle=0.3, offset=10.0):
    rng = np.random.default_rng(seed)
    rows = np.empty((n, 6))
    rows[:, :3] = rng.uniform(-angle, angle, (n, 3))
    rows[:, 3:] = rng.uniform(-offset, offset, (n, 3))
    return rows


def in_degrees(rows):
    out = np.array(rows, dtype=float, copy=True)
    out[..., :3] = np.degrees(out[..., :3])
    return out


def close(got, expected, scale=1.0, name=""):
    # Relative to the quantity's size (`scale`): cells near zero are compared at that size.
    np.testing.assert_allclose(got, expected, rtol=RTOL, atol=RTOL * scale, err_msg=name)


@pytest.mark.parametrize("seed", [11, 12])
def test_forward_and_assemblies_in_degrees(seed):
    poses = generated(8, seed)
    lengths = tmbs.lengths(poses).L
    radians = tmbs.forward(lengths)
    degrees = tmbs.forward(lengths, degrees=True)
    close(degrees.pose, in_degrees(radians.pose), 10.0)
    assert list(degrees.status) == list(radians.status) == ["ok"] * len(poses)
    # The initial guess in degrees too: the same solves.
    guess = np.array([0.05, -0.02, 0.1, 1.0, -1.0, 0.0])
    guess[5] = np.mean(lengths[0])
    from_guess = tmbs.forward(lengths, warm=False, initial_guess=guess)
    from_guess_deg = tmbs.forward(lengths, warm=False, initial_guess=in_degrees(guess),
                                  degrees=True)
    close(from_guess_deg.pose, in_degrees(from_guess.pose), 10.0)
    assert list(from_guess_deg.iterations) == list(from_guess.iterations)
    # As `tmbs pose --degrees`.
    rows, status = run_cli(["pose", "--degrees", "--input", "-"], csv_text(LENGTHS, lengths))
    assert status == 0
    close(column(rows, POSE), degrees.pose, 10.0)
    modes_rad = tmbs.assemblies(lengths[0])
    modes_deg = tmbs.assemblies(lengths[0], degrees=True)
    assert len(modes_deg.mode) == len(modes_rad.mode) > 0
    close(modes_deg.pose, in_degrees(modes_rad.pose), 100.0, "assemblies")


@pytest.mark.parametrize("seed", [21, 22])
def test_wrench_rates_jacobian_and_hold_in_degrees(seed):
    poses = generated(10, seed)
    forces = generated(10, seed + 100, angle=2e4, offset=2e4)
    rates = generated(10, seed + 200, angle=0.5, offset=5.0)
    w_rad = tmbs.wrench(poses, forces)
    w_deg = tmbs.wrench(in_degrees(poses), forces, degrees=True)
    close(w_deg.force, w_rad.force, 1e5, "force")
    close(w_deg.torque, w_rad.torque, 1e7, "torque")
    # The angular accelerations in deg/s^2.
    close(w_deg.angular_acceleration, np.degrees(w_rad.angular_acceleration), 1e3)
    rows, status = run_cli(["wrench", "--degrees", "--input", "-"],
                           csv_text(POSE + ["Q1", "Q2", "Q3", "Q4", "Q5", "Q6"],
                                    np.column_stack([in_degrees(poses), forces])))
    assert status == 0
    close(column(rows, ["ANGACX", "ANGACY", "ANGACZ"]), w_deg.angular_acceleration, 1e3)

    r_rad = tmbs.rates(poses, rates)
    r_deg = tmbs.rates(in_degrees(poses), in_degrees(rates), degrees=True)
    close(r_deg.LD, r_rad.LD, 10.0, "LD")
    close(r_deg.swivel_velocity, r_rad.swivel_velocity, 10.0, "swivel_velocity")
    rows, status = run_cli(["rates", "--degrees", "--input", "-"],
                           csv_text(POSE + RATES,
                                    np.column_stack([in_degrees(poses), in_degrees(rates)])))
    assert status == 0
    close(column(rows, [f"LD{i}" for i in range(1, 7)]), r_deg.LD, 10.0)

    j_rad = tmbs.jacobian(poses)
    j_deg = tmbs.jacobian(in_degrees(poses), degrees=True)
    for name, scale in (("S", 200.0), ("S_inv", 1.0), ("D", 1e3), ("cond_S", 10.0)):
        close(getattr(j_deg, name), getattr(j_rad, name), scale, name)

    h_rad = tmbs.hold(poses[0])
    h_deg = tmbs.hold(in_degrees(poses[0]), degrees=True)
    for name, scale in (("Q", 1e5), ("L", 200.0), ("DL", 200.0)):
        close(getattr(h_deg, name), getattr(h_rad, name), scale, name)
    assert h_deg.status == h_rad.status == "ok"


def angular_columns(command):
    """The columns of a command's CSV whose unit is rad, rad/s or rad/s^2 (from its header)."""
    completed = subprocess.run([EXECUTABLE, *command, "--format", "csv"], capture_output=True,
                               text=True, check=True)
    titles = completed.stdout.splitlines()[0].split(",")
    return {title.split(" [")[0] for title in titles if " [rad" in title}


def test_simulate_and_servo_in_degrees():
    pose = np.array([0.05, -0.03, 0.02, 1.0, 2.0, -3.0])
    rates = np.array([0.1, -0.2, 0.05, 1.0, 0.0, 2.0])
    radians = tmbs.simulate(end_time=0.2, pose=pose, rates=rates)
    degrees = tmbs.simulate(end_time=0.2, pose=in_degrees(pose), rates=in_degrees(rates),
                            degrees=True)
    angular = angular_columns(["simulate", "--end-time", "0.05"])
    assert {"EUx", "EUyD", "WX", "WDZ", "WDZB"} <= angular
    in_deg = degrees.columns()
    for name, value in radians.columns().items():
        if not isinstance(value, np.ndarray) or value.dtype != np.float64:
            continue
        expected = np.degrees(value) if name in angular else value
        # The integrator's steps do not depend on the units given: the same run, converted.
        close(in_deg[name], expected, max(1.0, float(np.nanmax(np.abs(expected)))), name)
    # The fields hold the same numbers: the pose's angles and the angular rates converted.
    close(degrees.pose[:, :3], np.degrees(radians.pose[:, :3]), 10.0, "pose")
    close(degrees.rates[:, :3], np.degrees(radians.rates[:, :3]), 10.0, "rates")
    close(degrees.L, radians.L, 200.0, "L")
    assert degrees.outcome == radians.outcome == "ok"

    step_rad = tmbs.servo(step=("EUx", 0.01), end_time=0.02)
    step_deg = tmbs.servo(step=("EUx", np.degrees(0.01)), end_time=0.02, degrees=True)
    close(step_deg.pose[:, 0], np.degrees(step_rad.pose[:, 0]), 1.0, "EUx")
    close(step_deg.ERR, step_rad.ERR, 1.0, "ERR")
    t = np.linspace(0.0, 0.05, 11)
    poses = np.zeros((11, 6))
    poses[:, 1] = 0.02 * t / 0.05
    command_rad = tmbs.servo(command=(t, poses), end_time=0.04)
    command_deg = tmbs.servo(command=(t, in_degrees(poses)), end_time=0.04, degrees=True)
    close(command_deg.pose[:, 1], np.degrees(command_rad.pose[:, 1]), 1.0, "EUy")
    close(command_deg.Q, command_rad.Q, 1e5, "Q")


def test_workspace_in_degrees():
    pose = np.array([0.1, 0.0, -0.05, 0.0, 2.0, 5.0])
    radians = tmbs.workspace(stroke=(130, 190), max_speed=10, pose=pose)
    degrees = tmbs.workspace(stroke=(130, 190), max_speed=10, pose=in_degrees(pose),
                             degrees=True)
    angle = [dof in ("EUx", "EUy", "EUz") for dof in radians.dof]
    for name in ("min", "max", "speed"):
        expected = np.where(angle, np.degrees(getattr(radians, name)), getattr(radians, name))
        close(getattr(degrees, name), expected, 100.0, name)
    assert [u for u, a in zip(degrees.unit, angle) if a] == ["deg"] * 3
    assert [u for u, a in zip(degrees.speed_unit, angle) if a] == ["deg/s"] * 3
    assert [u for u, a in zip(degrees.columns()["speed_unit"], angle) if a] == ["deg/s"] * 3


# --- tmbs.lengths's stroke check, as `tmbs lengths` ---------------------------------------------

def test_lengths_without_a_length_limit_check_nothing():
    poses = generated(5, 31)
    poses[3, 1] = np.nan
    got = tmbs.lengths(poses)
    # No limit applies: nothing was checked, and the table has no within_stroke column.
    assert got.within_stroke is None and "within_stroke" not in got.columns()
    assert got.L.shape == (5, 6) and got.L.dtype == np.float64
    # A row is ok when its lengths are finite numbers, as `tmbs lengths` says.
    assert list(got.status) == ["ok", "ok", "ok", "the lengths are not finite numbers", "ok"]
    assert np.isnan(got.L[3]).all() and np.isfinite(got.L[[0, 1, 2, 4]]).all()
    single = tmbs.lengths(poses[0])
    assert single.within_stroke is None and single.status == "ok"
    np.testing.assert_array_equal(single.L, got.L[0])


@pytest.mark.parametrize("seed", [41, 42, 43])
def test_lengths_check_the_stroke_as_the_command(seed):
    poses = generated(30, seed, angle=0.3, offset=25.0)
    plain = tmbs.lengths(poses).L
    # Limits inside the lengths' range, so that some rows are outside; one row exactly on them.
    low, high = np.quantile(plain, [0.1, 0.9])
    stroke = (float(low), float(high))
    checked = tmbs.lengths(poses, stroke=stroke)
    np.testing.assert_array_equal(checked.L, plain)
    within = ((plain >= low) & (plain <= high)).all(axis=1)
    assert 0 < within.sum() < len(poses)
    np.testing.assert_array_equal(checked.within_stroke, within)
    assert [s == "ok" for s in checked.status] == list(within)
    rows, status = run_cli(["lengths", "--input", "-", "--stroke", f"{low!r},{high!r}"],
                           csv_text(POSE, poses))
    assert status == 1  # a row outside the stroke fails
    assert [row["status"] for row in rows] == list(checked.status)
    assert [row["within_stroke"] == "true" for row in rows] == list(within)
    assert list(checked.columns()["within_stroke"]) == list(within)
    # A row whose lengths are exactly on the limits is within them.
    on = tmbs.lengths(poses[0], stroke=(float(plain[0].min()), float(plain[0].max())))
    assert on.within_stroke and on.status == "ok"
    # The option's text, as the command reads it.
    assert list(tmbs.lengths(poses, stroke=f"{low!r},{high!r}").status) == list(checked.status)


def test_lengths_check_the_platforms_limits(tmp_path):
    config = tmp_path / "limits.toml"
    with open(os.path.join(SOURCE_DIR, "data", "tmbs.toml"), encoding="utf-8") as source:
        config.write_text(source.read() + "\n[limits]\nmin_length = 135\nmax_length = 185\n")
    platform = tmbs.Platform.from_toml(str(config))
    poses = np.array([[0.349, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]])
    got = tmbs.lengths(poses, platform)
    rows, status = run_cli(["--config", str(config), "lengths", "--input", "-"],
                           csv_text(POSE, poses))
    assert status == 1
    assert list(got.status) == [row["status"] for row in rows]
    assert got.status[1] == "ok"
    assert list(got.within_stroke) == [False, True]
    # EUx = 0.349 rad stretches L5 beyond 185 in (the report's Table 5-2: about 186.1 in).
    l5 = got.L[0][4]
    assert l5 > 185
    assert got.status[0].startswith(f"outside the stroke: L5 = {l5:.6g} > max_length 185 in")
    # stroke replaces the platform's limits, as --stroke does.
    assert list(tmbs.lengths(poses, platform, stroke=(130, 190)).status) == ["ok", "ok"]


def test_lengths_refuse_a_bad_stroke():
    # The range is the core's check, in Python's words.
    with pytest.raises(ValueError, match=r"tmbs.lengths: stroke must be \(MIN, MAX\)"):
        tmbs.lengths(np.zeros(6), stroke=(190, 130))
    with pytest.raises(ValueError, match=r"tmbs.lengths: stroke must be two numbers \(MIN, MAX\)"):
        tmbs.lengths(np.zeros(6), stroke=(130, 150, 190))
