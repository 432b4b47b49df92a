"""tmbs.lengths and tmbs.trajectory with degrees=True against radians (1e-12), and what
tmbs.trajectory says it checked: "unchecked" rows and no share within the limits when no
limit is given, as `tmbs trajectory` says."""

import math

import numpy as np
import pytest

import tmbs
from conftest import POSE, csv_text, run_cli


def generated_poses(n, seed):
    rng = np.random.default_rng(seed)
    poses = np.empty((n, 6))
    poses[:, :3] = rng.uniform(-0.3, 0.3, (n, 3))
    poses[:, 3:] = rng.uniform(-10, 10, (n, 3))
    return poses


def in_degrees(rows):
    out = np.array(rows, dtype=float, copy=True)
    out[..., :3] = np.degrees(out[..., :3])
    return out


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_lengths_in_degrees_match_radians(seed):
    poses = generated_poses(20, seed)
    # Degrees to radians rounds once (1 ulp of the angle); lengths of ~150 in move by at most
    # ~100 in/rad: far inside 1e-12 relative.
    np.testing.assert_allclose(tmbs.lengths(in_degrees(poses), degrees=True).L,
                               tmbs.lengths(poses).L, rtol=1e-12, atol=0)
    np.testing.assert_allclose(tmbs.lengths(in_degrees(poses[0]), degrees=True).L,
                               tmbs.lengths(poses[0]).L, rtol=1e-12, atol=0)
    # The same numbers as the command with --degrees.
    rows, status = run_cli(["lengths", "--degrees", "--input", "-"],
                           csv_text(POSE, in_degrees(poses)))
    assert status == 0
    got = tmbs.lengths(in_degrees(poses), degrees=True)
    np.testing.assert_allclose([float(row["L3"]) for row in rows], got.L[:, 2], rtol=1e-15)


def motion(n=40):
    t = np.arange(n) / 100.0
    poses = np.zeros((n, 6))
    poses[:, 0] = 0.1 * np.sin(2 * math.pi * 0.5 * t)
    poses[:, 2] = 0.05 * np.cos(2 * math.pi * 0.3 * t)
    poses[:, 5] = 6 * np.sin(2 * math.pi * 0.4 * t)
    return t, poses


def test_trajectory_in_degrees_matches_radians_in_and_out():
    t, poses = motion()
    radians = tmbs.trajectory(t, poses)
    degrees = tmbs.trajectory(t, in_degrees(poses), degrees=True)
    for name in ("L", "LD", "LDD", "Q", "P"):
        np.testing.assert_allclose(getattr(degrees, name), getattr(radians, name), rtol=1e-12,
                                   atol=1e-9, err_msg=name)
    np.testing.assert_allclose(degrees.pose[:, 0], np.degrees(radians.pose[:, 0]), rtol=1e-15)
    # Exact rates in deg/s.
    rates = np.zeros((len(t), 6))
    rates[:, 0] = 0.2
    rates[:, 5] = 1.5
    accelerations = np.zeros((len(t), 6))
    accelerations[:, 1] = 0.4
    in_rad = tmbs.trajectory(t, poses, rates, accelerations)
    in_deg = tmbs.trajectory(t, in_degrees(poses), in_degrees(rates), in_degrees(accelerations),
                             degrees=True)
    np.testing.assert_allclose(in_deg.Q, in_rad.Q, rtol=1e-12)


def test_trajectory_without_limits_is_unchecked():
    t, poses = motion()
    free = tmbs.trajectory(t, poses)
    assert set(free.status) == {"unchecked"}
    assert np.isnan(free.summary.share_within).all()
    assert set(free.summary.checked) == {"none"}
    # Some limits: ok rows, and the summary names them.
    stroke = (free.L.min(), free.L.max())  # exactly on the extremes: within
    checked = tmbs.trajectory(t, poses, stroke=stroke)
    assert set(checked.status) == {"ok"}
    summary = checked.summary
    run = list(summary.quantity).index("all")
    assert summary.share_within[run] == 1.0
    assert summary.checked[run] == "min_length,max_length"
    # The command agrees.
    rows, status = run_cli(["trajectory", "--input", "-", "--summary"],
                           csv_text(["T", *POSE], np.column_stack([t, poses])))
    assert status == 0
    assert all(row["share_within"] == "" for row in rows)


def test_jacobian_names_the_mass_of_d():
    poses = generated_poses(5, 7)
    got = tmbs.jacobian(poses)
    rows, status = run_cli(["jacobian", "--input", "-"], csv_text(POSE, poses))
    assert status == 0
    # The platform's mass (mass_dynamics), as the command writes it in D_mass.
    np.testing.assert_array_equal(got.D_mass, [192.0] * len(poses))
    assert all(float(row["D_mass"]) == 192.0 for row in rows)
    np.testing.assert_array_equal(got.columns()["D_mass"], [float(row["D_mass"]) for row in rows])
    s_inv = got.S_inv
    diagonal = np.diag([59000.0, 59000.0, 118000.0, 192.0, 192.0, 192.0])
    expected = np.einsum("nki,kl,nlj->nij", s_inv, diagonal, s_inv)
    np.testing.assert_allclose(got.D, expected, rtol=1e-10, atol=1e-9)
