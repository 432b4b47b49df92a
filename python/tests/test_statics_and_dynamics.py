"""tmbs.wrench, tmbs.rates, tmbs.jacobian, tmbs.hold and tmbs.simulate against the tmbs
commands: the same numbers, bit for bit (CSV and JSON carry shortest round-trip numbers, so
float() of a field is the exact double), the same statuses, every column of the tables."""

import json
import subprocess

import numpy as np
import pytest

import tmbs
from conftest import EXECUTABLE, POSE, assert_columns_match, column, csv_text, run_cli


def test_wrench_matches_the_command(random_poses):
    rng = np.random.default_rng(7)
    forces = rng.uniform(0.0, 20000.0, size=random_poses.shape)
    q = [f"Q{i}" for i in range(1, 7)]
    rows, status = run_cli(["wrench", "--input", "-", "--weight"],
                           csv_text(POSE + q, np.hstack([random_poses, forces])))
    assert status == 0
    got = tmbs.wrench(random_poses, forces, weight=True)
    np.testing.assert_array_equal(got.force, column(rows, ["FX", "FY", "FZ"]))
    np.testing.assert_array_equal(got.torque, column(rows, ["TX", "TY", "TZ"]))
    np.testing.assert_array_equal(got.angular_acceleration,
                                  column(rows, ["ANGACX", "ANGACY", "ANGACZ"]))
    assert list(got.status) == ["ok"] * len(rows)
    assert_columns_match(got.columns(), rows)
    # One row of forces for every pose: the table has it on every row.
    one = tmbs.wrench(random_poses[:3], forces[0])
    assert one.force.shape == (3, 3)
    np.testing.assert_array_equal(one.columns()["Q4"], [forces[0, 3]] * 3)
    np.testing.assert_array_equal(one.force[1], tmbs.wrench(random_poses[1], forces[0]).force)
    with pytest.raises(ValueError, match="forces has 2 rows for 3 poses"):
        tmbs.wrench(random_poses[:3], forces[:2])


def test_rates_match_the_command(random_poses):
    rng = np.random.default_rng(8)
    rates = rng.uniform(-1.0, 1.0, size=random_poses.shape) * [0.5, 0.5, 0.5, 10, 10, 10]
    names = ["WX", "WY", "WZ", "VX", "VY", "VZ"]
    rows, status = run_cli(["rates", "--input", "-"],
                           csv_text(POSE + names, np.hstack([random_poses, rates])))
    assert status == 0
    got = tmbs.rates(random_poses, rates)
    np.testing.assert_array_equal(got.LD, column(rows, [f"LD{i}" for i in range(1, 7)]))
    sv = column(rows, [f"SV{i}{a}" for i in range(1, 7) for a in "XYZ"]).reshape(-1, 6, 3)
    np.testing.assert_array_equal(got.swivel_velocity, sv)
    assert_columns_match(got.columns(), rows)


def test_jacobian_matches_the_command(random_poses):
    poses = random_poses[:20]
    rows, status = run_cli(["jacobian", "--input", "-"], csv_text(POSE, poses))
    assert status == 0
    got = tmbs.jacobian(poses)
    for key, prefix in (("S", "S"), ("S_inv", "Sinv"), ("D", "D")):
        names = [f"{prefix}{i}{j}" for i in range(1, 7) for j in range(1, 7)]
        np.testing.assert_array_equal(getattr(got, key), column(rows, names).reshape(-1, 6, 6))
    np.testing.assert_array_equal(got.cond_S, column(rows, ["cond_S"])[:, 0])
    np.testing.assert_array_equal(got.D_eigenvalues, column(rows, [f"DE{i}" for i in range(1, 7)]))
    assert_columns_match(got.columns(), rows)
    single = tmbs.jacobian(np.zeros(6))
    assert single.S.shape == (6, 6) and single.status == "ok"
    # S S^-1 = I (1e-12: entries of S up to ~1e2, of S^-1 up to ~1e0, 36 terms of round-off).
    np.testing.assert_allclose(single.S @ single.S_inv, np.eye(6), atol=1e-12)


def test_jacobian_singular_pose_is_a_status():
    # EUz = 90 deg makes S singular for the TMBS (README "Bad input").
    got = tmbs.jacobian(np.array([0, 0, np.pi / 2, 0, 0, 0]))
    assert got.status.startswith("S is singular") and np.isnan(got.D).all()
    assert np.isnan(got.S_inv).all() and got.cond_S > 1e15


def test_hold_matches_the_command():
    pose = [0.1, -0.05, 0.2, 3.0, -4.0, 10.0]
    completed = subprocess.run([EXECUTABLE, "hold", "--pose", ",".join(map(repr, pose)),
                                "--format", "json"], capture_output=True, text=True, check=True)
    row = json.loads(completed.stdout)[0]
    got = tmbs.hold(pose)
    np.testing.assert_array_equal(got.Q, [row[f"Q{i}"] for i in range(1, 7)])
    np.testing.assert_array_equal(got.L, [row[f"L{i}"] for i in range(1, 7)])
    np.testing.assert_array_equal(got.DL, [row[f"DL{i}"] for i in range(1, 7)])
    assert got.status == "ok"
    # The table is the JSON row's numbers, in its order.
    table = got.columns()
    assert list(table) == list(row)
    np.testing.assert_array_equal([table[name][0] for name in row], list(row.values()))
    # At the neutral pose each actuator holds 15735.3745 lb (README; 1e-4 lb: the printed digits).
    np.testing.assert_allclose(tmbs.hold().Q, 15735.3745, atol=1e-4)


def test_simulate_matches_the_command():
    rows, status = run_cli(["simulate", "--end-time", "0.5", "--interval", "0.05", "--d-matrix"])
    assert status == 0
    got = tmbs.simulate(end_time=0.5, interval=0.05, d_matrix=True)
    assert got.outcome == "ok" and got.stop_time == 0.5
    assert_columns_match(got.columns(), rows)
    assert list(got.D_status) == [row["D_STATUS"] for row in rows]
    d = column(rows, [f"D{i}{j}" for i in range(1, 7) for j in range(1, 7)]).reshape(-1, 6, 6)
    np.testing.assert_array_equal(got.D, d)
    np.testing.assert_array_equal(got.T, column(rows, ["T"])[:, 0])
    np.testing.assert_array_equal(got.pose, column(rows, POSE))


def test_simulate_stop_is_a_status():
    got = tmbs.simulate(end_time=5.0, interval=0.1)
    assert got.outcome.startswith("stopped at t = 2.378")
    assert 2.378 <= got.stop_time < 2.379
    assert got.T[-1] < 2.38 and len(got.T) == 24 and got.pose.shape == (24, 6)
    with pytest.raises(ValueError, match="integrator"):
        tmbs.simulate(integrator="euler")
