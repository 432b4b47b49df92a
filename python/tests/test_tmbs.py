"""tmbs.lengths, tmbs.forward and tmbs.assemblies against the tmbs commands: the same numbers,
bit for bit (CSV carries shortest round-trip numbers, so float() of a field is the exact
double), the same statuses, and clear errors for wrong arrays."""

import concurrent.futures
import os

import numpy as np
import pytest

import tmbs
from conftest import LENGTHS, POSE, SOURCE_DIR, assert_columns_match, column, csv_text, run_cli


def test_lengths_match_the_command_bit_for_bit():
    # Both run the batched core (actuator_lengths_batch), the command one pose a call and the
    # module 512 at a time: a pose's lengths do not depend on its place in a batch. 2,000
    # poses: the scalar path differed from the batch in the last bit on ~1 % of the numbers.
    rng = np.random.default_rng(20260617)
    poses = rng.uniform(-1.0, 1.0, size=(2000, 6)) * [0.5, 0.5, 0.8, 30.0, 30.0, 30.0]
    rows, status = run_cli(["lengths", "--input", "-"], csv_text(POSE, poses))
    assert status == 0
    expected = column(rows, LENGTHS)
    result = tmbs.lengths(poses)
    got = result.L
    assert got.shape == (len(poses), 6) and got.dtype == np.float64
    # Exact: the same double-precision computation (report Eq 6-9) in both.
    np.testing.assert_array_equal(got, expected)
    # The leg commands are L - DNEUTRAL.
    np.testing.assert_array_equal(column(rows, [f"CMD{i}" for i in range(1, 7)]),
                                  got - tmbs.Platform.default().dneutral)
    np.testing.assert_array_equal(result.CMD, got - tmbs.Platform.default().dneutral)
    # And the whole table, every column.
    assert_columns_match(result.columns(), rows)
    # And the numbers are Eq 6-9: |R p_i + (X, Y, HGT + Z) - b_i| with R = Rz Ry Rx, written
    # out here in NumPy (1e-12 in: round-off of lengths ~200 in and of two sin/cos kernels).
    np.testing.assert_allclose(got, lengths_by_numpy(poses), rtol=0, atol=1e-12)


def lengths_by_numpy(poses):
    """Report Eq 4, 6-9 in NumPy, independent of the module: (N, 6) poses to (N, 6) lengths."""
    platform = tmbs.Platform.default()
    ax, ay, az = poses[:, 0], poses[:, 1], poses[:, 2]
    sx, cx, sy, cy, sz, cz = np.sin(ax), np.cos(ax), np.sin(ay), np.cos(ay), np.sin(az), np.cos(az)
    zero, one = np.zeros_like(ax), np.ones_like(ax)
    rx = np.stack([one, zero, zero, zero, cx, -sx, zero, sx, cx], axis=-1).reshape(-1, 3, 3)
    ry = np.stack([cy, zero, sy, zero, one, zero, -sy, zero, cy], axis=-1).reshape(-1, 3, 3)
    rz = np.stack([cz, -sz, zero, sz, cz, zero, zero, zero, one], axis=-1).reshape(-1, 3, 3)
    rotation = rz @ ry @ rx
    origin = poses[:, 3:] + [0.0, 0.0, platform.hgt]
    legs = (np.einsum("nij,kj->nki", rotation, platform.platform_joints) + origin[:, None, :]
            - platform.base_joints[None, :, :])
    return np.linalg.norm(legs, axis=-1)


def test_lengths_of_table_5_2_row():
    # Report Table 5-2, EUx = 0.349 rad: 136.6, 137.9, 157.9, 162.7, 186.1, 180.9 (one decimal).
    got = tmbs.lengths([0.349, 0, 0, 0, 0, 0]).L
    assert got.shape == (6,)
    np.testing.assert_allclose(got, [136.6, 137.9, 157.9, 162.7, 186.1, 180.9], atol=0.05)


def lengths_of(poses):
    return tmbs.lengths(poses).L


def test_layouts_give_the_same_numbers(random_poses):
    reference = lengths_of(np.ascontiguousarray(random_poses))
    fortran = np.asfortranarray(random_poses)
    np.testing.assert_array_equal(lengths_of(fortran), reference)
    wide = np.zeros((len(random_poses), 12))
    wide[:, ::2] = random_poses
    np.testing.assert_array_equal(lengths_of(wide[:, ::2]), reference)
    np.testing.assert_array_equal(lengths_of(random_poses[::-1])[::-1], reference)
    np.testing.assert_array_equal(lengths_of(random_poses[:, ::-1][:, ::-1]), reference)
    np.testing.assert_array_equal(lengths_of(random_poses[::3]), reference[::3])
    # Numbers not aligned to 8 bytes (a view into a byte buffer): copied once, same numbers.
    np.testing.assert_array_equal(lengths_of(misaligned(random_poses)), reference)
    np.testing.assert_array_equal(tmbs.forward(misaligned(reference[:5])).pose,
                                  tmbs.forward(reference[:5]).pose)
    np.testing.assert_array_equal(lengths_of(random_poses.tolist()), reference)
    np.testing.assert_array_equal(lengths_of(random_poses.astype(np.float32).astype(np.float64)),
                                  lengths_of(random_poses.astype(np.float32)))
    # The table's pose columns are the poses given, whatever their layout and dtype.
    np.testing.assert_array_equal(tmbs.lengths(fortran).columns()["EUz"], random_poses[:, 2])
    assert lengths_of(np.zeros((0, 6))).shape == (0, 6)
    assert lengths_of(np.zeros((3, 6), dtype=np.int64)).shape == (3, 6)


def misaligned(array):
    """A float64 copy of `array` at an odd address."""
    buffer = np.zeros(array.size * 8 + 1, dtype=np.uint8)
    copy = np.ndarray(array.shape, dtype=np.float64, buffer=buffer, offset=1)
    copy[...] = array
    assert not copy.flags.aligned
    return copy


@pytest.mark.parametrize("shape", [(5,), (7,), (3, 5), (2, 3, 6), ()])
def test_wrong_shapes_are_refused_by_name(shape):
    with pytest.raises(ValueError, match=r"tmbs.lengths: poses must have shape \(N, 6\) or \(6,\)"):
        tmbs.lengths(np.zeros(shape))


@pytest.mark.parametrize("bad", [np.zeros((2, 6), dtype=complex), np.array([["a"] * 6]),
                                 "abcdef", {"EUx": 0}])
def test_wrong_types_are_refused_by_name(bad):
    with pytest.raises((TypeError, ValueError), match="tmbs.lengths: poses"):
        tmbs.lengths(bad)


POSE_COLUMNS = ["iterations", "residual", "converged", "certified", "unique_within",
                "error_bound", "start", "branch", "status"]


def certificate_column(rows, name):
    """A certificate's column of CLI rows: NaN where the cell is empty (not certified)."""
    return np.array([float(row[name]) if row[name] != "" else np.nan for row in rows])


def assert_forward_matches_pose(got, rows):
    """tmbs.forward's result equals `tmbs pose`'s rows, every column, bit for bit: its fields
    and its columns()."""
    assert len(rows) == len(got.status)
    np.testing.assert_array_equal(got.pose, column(rows, POSE))
    np.testing.assert_array_equal(got.residual, column(rows, ["residual"])[:, 0])
    for name in ["unique_within", "error_bound"]:
        np.testing.assert_array_equal(getattr(got, name), certificate_column(rows, name))
    assert got.iterations.dtype == np.int64
    assert list(got.iterations) == [int(row["iterations"]) for row in rows]
    assert list(got.converged) == [row["converged"] == "true" for row in rows]
    assert list(got.certified) == [row["certified"] == "true" for row in rows]
    assert list(got.start) == [row["start"] for row in rows]
    assert list(got.branch) == [row["branch"] for row in rows]
    assert list(got.status) == [row["status"] for row in rows]
    assert_columns_match(got.columns(), rows)


def trajectory_poses(n=101):
    """A smooth motion sampled at n instants over 1 s (angles to 0.2 rad, offsets to 10 in)."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    return np.hstack([0.2 * np.sin(2 * np.pi * t), 0.1 * np.cos(2 * np.pi * t), 0.05 * t,
                      5 * t, -3 * t, 10 * np.sin(np.pi * t)])


def test_forward_matches_the_command_along_a_trajectory():
    poses = trajectory_poses(1001)  # at 1 kHz
    lengths = tmbs.lengths(poses).L
    rows, status = run_cli(["pose", "--input", "-"], csv_text(LENGTHS, lengths))
    assert status == 0
    got = tmbs.forward(lengths)
    assert_forward_matches_pose(got, rows)
    # A trajectory: the first row cold, the others warm; every pose certified. (At 100 Hz,
    # trajectory_poses(101), about half the warm starts are not proven and restart.)
    assert list(got.start) == ["cold"] + ["warm"] * (len(poses) - 1)
    assert got.certified.all() and (got.unique_within > 0).all()
    # The error bound bounds the distance from the generating pose's exact solution: the
    # printed pose is within it (the generating pose itself differs from that solution by
    # the rounding of the lengths, about 1e-13 in, below the bound's 1e-9 in tolerance here).
    assert (got.error_bound < got.unique_within).all()
    # And the poses are the generating ones (round trip, 1e-9 in / rad: far above the solve's
    # 1e-12 tolerance amplified by cond(T) ~ 1e2, far below any visible error).
    np.testing.assert_allclose(got.pose, poses, atol=1e-9)
    cold = tmbs.forward(lengths, warm=False)
    rows, status = run_cli(["pose", "--cold", "--input", "-"], csv_text(LENGTHS, lengths))
    assert status == 0
    assert_forward_matches_pose(cold, rows)
    assert list(cold.start) == ["cold"] * len(poses)
    np.testing.assert_allclose(cold.pose, poses, atol=1e-9)
    # The certified radius: warm rows share a box proven once for several rows, so theirs is
    # the largest box around the pose inside it (the boxes are 0.5 to 2 in, to round-off, and
    # the test needs room for the spread of Krawczyk's operator: above 1e-3 in); a cold row's
    # own box is a few Newton steps wide (about 1e-10 in; below 1e-6 in).
    warm_radius = got.unique_within[1:]
    assert (warm_radius > 1e-3).all() and (warm_radius <= 2 * (1 + 1e-12)).all()
    assert got.unique_within[0] < 1e-6 and (cold.unique_within < 1e-6).all()
    # The error bounds, far below the uniqueness radii, cold rows' about round-off.
    assert (cold.error_bound < 1e-10).all() and (got.error_bound[1:] < 1e-9).all()


def test_forward_matches_the_command_on_random_rows(random_poses):
    # Random rows are no trajectory: most lie too far from the previous row for a warm start
    # to be proven and are solved cold without one, the rest try it and are restarted; every
    # row still gets the pose it came from (the cold one).
    lengths = tmbs.lengths(random_poses).L
    rows, status = run_cli(["pose", "--input", "-"], csv_text(LENGTHS, lengths))
    assert status == 0
    got = tmbs.forward(lengths)
    assert_forward_matches_pose(got, rows)
    assert (got.start == "cold").sum() > len(lengths) // 2
    np.testing.assert_allclose(got.pose, random_poses, atol=1e-9)


@pytest.mark.parametrize("options", [
    {"cli": ["--solver", "faithful"], "py": {"solver": "faithful"}},
    {"cli": ["--iterations", "3"], "py": {"iterations": 3}},
    {"cli": ["--iterations", "12"], "py": {"iterations": 12}},
    {"cli": ["--max-iterations", "4"], "py": {"max_iterations": 4}},
    {"cli": ["--tolerance", "1e-6"], "py": {"tolerance": 1e-6}},
    {"cli": ["--tolerance", "1e-6,1e-7,1e-8,1e-3,1e-4,1e-5"],
     "py": {"tolerance": [1e-6, 1e-7, 1e-8, 1e-3, 1e-4, 1e-5]}},
    {"cli": ["--initial-guess", "0.1,0,0,0,0,5"], "py": {"initial_guess": [0.1, 0, 0, 0, 0, 5]}},
    {"cli": ["--cold", "--solver", "faithful", "--iterations", "5"],
     "py": {"warm": False, "solver": "faithful", "iterations": 5}},
])
def test_forward_options_match_the_command(options):
    lengths = tmbs.lengths(trajectory_poses(21)).L
    rows, _ = run_cli(["pose", "--input", "-", *options["cli"]], csv_text(LENGTHS, lengths))
    assert_forward_matches_pose(tmbs.forward(lengths, **options["py"]), rows)


def test_forward_failed_rows_match_the_command():
    good = tmbs.lengths(trajectory_poses(1001)[:4]).L
    lengths = np.vstack([good[:2],
                         [-good[0, 0], *good[0, 1:]],     # negative
                         [0.0, *good[0, 1:]],             # zero
                         [100, 300, 100, 300, 100, 300],  # legs' triangle inequality broken
                         [10.0] * 6,                      # below the base
                         good[2:]])
    rows, status = run_cli(["pose", "--input", "-"], csv_text(LENGTHS, lengths))
    assert status == 1
    got = tmbs.forward(lengths)
    assert_forward_matches_pose(got, rows)
    assert got.status[2].startswith("no pose: L1 = -") and "not positive" in got.status[2]
    assert got.status[3] == "no pose: L1 = 0 is not positive"
    assert "the distance its joints allow" in got.status[4]
    assert not any(status == "ok" for status in got.status[2:6])
    assert np.isnan(got.pose[2:6]).all() and np.isnan(got.unique_within[2:6]).all()
    assert np.isnan(got.error_bound[2:6]).all()
    assert not got.certified[2:6].any()
    # After failed rows the warm start is from the last solved row (README "tmbs pose").
    assert list(got.start[6:]) == ["warm", "warm"]
    np.testing.assert_allclose(got.pose[6:], trajectory_poses(1001)[2:4], atol=1e-9)


def test_forward_non_finite_rows_are_statuses():
    # (`tmbs pose` takes a nan field as a row failed upstream and does not solve it.)
    good = tmbs.lengths(trajectory_poses(1001)[:3]).L
    got = tmbs.forward(np.vstack([good[0], [np.nan, *good[0, 1:]], [np.inf] * 6, good[1:]]))
    assert got.status[1] == "no pose: L1 is not a finite number"
    assert got.status[2] == "no pose: L1 is not a finite number"
    assert np.isnan(got.pose[1:3]).all() and list(got.status[3:]) == ["ok", "ok"]
    # One row, shape (6,): no row axis, the per-row fields are scalars.
    single = tmbs.forward(good[0])
    assert single.pose.shape == (6,) and single.status == "ok"
    assert isinstance(single.iterations, int) and isinstance(single.certified, bool)
    assert single.start == "cold" and single.unique_within > 0
    assert 0 < single.error_bound < single.unique_within
    np.testing.assert_array_equal(single.pose, got.pose[0])
    assert single.columns()["status"] == ["ok"] and single.columns()["EUx"].shape == (1,)


def test_forward_without_certification():
    lengths = tmbs.lengths(trajectory_poses(1001)[:50]).L
    full = tmbs.forward(lengths)
    quick = tmbs.forward(lengths, certify=False)
    # Not checked: no certificate fields and no certificate columns.
    assert quick.certified is None and quick.unique_within is None
    assert quick.error_bound is None
    table = quick.columns()
    assert not {"certified", "unique_within", "error_bound"} & set(table)
    empty = tmbs.forward(np.zeros((0, 6)))
    assert empty.pose.shape == (0, 6) and empty.status.shape == (0,)
    assert empty.start.shape == (0,)
    # The rest is the certified run's, bit for bit.
    for name in ("pose", "iterations", "residual", "converged", "start", "branch", "status"):
        np.testing.assert_array_equal(getattr(quick, name), getattr(full, name), err_msg=name)
    full_table = full.columns()
    for key, value in table.items():
        if isinstance(value, np.ndarray):
            np.testing.assert_array_equal(value, full_table[key], err_msg=key)
        else:
            assert value == full_table[key], key


def test_forward_threads_give_the_one_thread_answers(random_poses):
    # Scattered rows (chains cut at rows too far from the row before), walks from them, a
    # refused row among them, over more than one block of 1024 rows; warm and cold; every
    # field the same bits on 2, 3 and all cores as on one thread.
    rng = np.random.default_rng(20261224)
    walks = np.repeat(random_poses[:25], 60, axis=0) + rng.uniform(-0.01, 0.01, (1500, 6))
    lengths = tmbs.lengths(np.vstack([random_poses, walks])).L
    lengths[700, 2] = -1.0
    for warm in (True, False):
        one = tmbs.forward(lengths, warm=warm, threads=1)
        if warm:  # rows after far ones (their branch set where the chains join)
            assert "unproven" in one.branch and "kept" in one.branch
        for threads in (0, 2, 3):
            got = tmbs.forward(lengths, warm=warm, threads=threads)
            for name in ("pose", "iterations", "residual", "converged", "certified",
                         "unique_within", "error_bound", "start", "branch", "status"):
                np.testing.assert_array_equal(getattr(got, name), getattr(one, name),
                                              err_msg=f"{name}, threads {threads}")


def test_forward_argument_errors():
    with pytest.raises(ValueError, match="tolerance"):
        tmbs.forward(np.full(6, 160.0), tolerance=0.0)
    with pytest.raises(ValueError, match="tolerance must be one number or six"):
        tmbs.forward(np.full(6, 160.0), tolerance=[1e-9] * 5)
    with pytest.raises(ValueError, match="tolerance must be positive"):
        tmbs.forward(np.full(6, 160.0), tolerance=[1e-9] * 5 + [np.nan])
    with pytest.raises(TypeError, match="tolerance"):
        tmbs.forward(np.full(6, 160.0), tolerance="tight")
    assert tmbs.forward(np.full(6, 160.0033), tolerance=np.float32(1e-6)).status == "ok"
    with pytest.raises(ValueError, match="solver"):
        tmbs.forward(np.full(6, 160.0), solver="quick")
    with pytest.raises(ValueError, match="max_iterations"):
        tmbs.forward(np.full(6, 160.0), max_iterations=0)
    with pytest.raises(ValueError, match="iterations"):
        tmbs.forward(np.full(6, 160.0), iterations=-1)
    with pytest.raises(ValueError, match="initial_guess"):
        tmbs.forward(np.full(6, 160.0), initial_guess=np.zeros((2, 6)))
    with pytest.raises(ValueError, match="tmbs.forward: lengths must have shape"):
        tmbs.forward(np.full(5, 160.0))
    with pytest.raises(ValueError, match="tmbs.forward: threads must lie in 0..64, got 65"):
        tmbs.forward(np.full(6, 160.0), threads=65)
    with pytest.raises(ValueError, match="threads must lie in 0..64, got -1"):
        tmbs.forward(np.full(6, 160.0), threads=-1)
    with pytest.raises(TypeError, match="threads must be an integer"):
        tmbs.forward(np.full(6, 160.0), threads=2.0)


def test_platform_from_the_configuration_file():
    platform = tmbs.Platform.from_toml(os.path.join(SOURCE_DIR, "data", "tmbs.toml"))
    default = tmbs.Platform.default()
    np.testing.assert_array_equal(platform.base_joints, default.base_joints)
    np.testing.assert_array_equal(platform.platform_joints, default.platform_joints)
    assert platform.hgt == default.hgt and platform.mass_dynamics == 192.0
    assert platform.base_joints.shape == (6, 3)
    poses = np.zeros((2, 6))
    np.testing.assert_array_equal(tmbs.lengths(poses, platform).L, tmbs.lengths(poses).L)


def test_configuration_errors_name_the_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[geometry]\nhgt = -1\n")
    with pytest.raises(tmbs.ConfigError, match="bad.toml"):
        tmbs.Platform.from_toml(str(bad))
    assert issubclass(tmbs.ConfigError, ValueError)
    with pytest.raises(tmbs.ConfigError, match="missing.toml"):
        tmbs.Platform.from_toml(str(tmp_path / "missing.toml"))


def test_assemblies_match_the_command():
    poses = np.array([[0.1, -0.05, 0.2, 3.0, -4.0, 10.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]])
    # Then lengths no pose has (the legs' triangle inequality broken), and a negative length.
    lengths = np.vstack([tmbs.lengths(poses).L, [100, 300, 100, 300, 100, 300], [-160.0] * 6])
    rows, status = run_cli(["assemblies", "--input", "-"], csv_text(LENGTHS, lengths))
    assert status == 1  # the last two rows have no mode
    got = tmbs.assemblies(lengths)
    assert len(got.mode) == len(rows)
    np.testing.assert_array_equal(got.pose, column(rows, POSE))
    np.testing.assert_array_equal(got.L, column(rows, LENGTHS))
    for name in ("mode", "residual", "cond_S"):
        np.testing.assert_array_equal(getattr(got, name), column(rows, [name])[:, 0])
    for name in ("above_base", "certified", "nearest"):
        assert list(getattr(got, name)) == [row[name] == "true" for row in rows]
    assert list(got.status) == [row["status"] for row in rows]
    assert_columns_match(got.columns(), rows)
    # Each mode's row is the length set it solves.
    np.testing.assert_array_equal(got.L, lengths[got.row])
    assert list(got.row[-2:]) == [2, 3]
    # Both refused before any path is tracked, with tmbs pose's messages.
    assert got.mode[-2] == 0 and got.status[-2].startswith("no pose: L2 - L3 = 200 in exceeds")
    assert got.mode[-1] == 0 and got.status[-1] == "no pose: L1 = -160 is not positive"
    assert np.isnan(got.pose[-1]).all() and not got.above_base[-1]


def test_assemblies_contain_the_generating_pose():
    pose = np.array([0.1, -0.05, 0.2, 3.0, -4.0, 10.0])
    modes = tmbs.assemblies(tmbs.lengths(pose).L)
    assert len(modes.mode) > 0 and all(status == "ok" for status in modes.status)
    assert (modes.row == 0).all()
    # The generating pose is among the modes (1e-8: the polished roots are at ~1e-12).
    distances = np.max(np.abs(modes.pose - pose), axis=1)
    assert distances.min() < 1e-8
    # The mode marked nearest is the pose tmbs.forward reaches cold (1e-9: both converged).
    assert np.count_nonzero(modes.nearest) == 1
    np.testing.assert_allclose(modes.pose[modes.nearest][0],
                               tmbs.forward(tmbs.lengths(pose).L, warm=False).pose, atol=1e-9)
    # A planar base and platform: every mode has its mirror across the base plane.
    assert np.count_nonzero(modes.above_base) * 2 == len(modes.mode)
    # Each mode has the given lengths (1e-9 in, the polished residual's scale).
    np.testing.assert_allclose(tmbs.lengths(modes.pose).L,
                               np.tile(tmbs.lengths(pose).L, (len(modes.mode), 1)), atol=1e-9)


def test_assemblies_of_dietmaiers_platform():
    # Dietmaier 1998: 40 real modes for these lengths (data/dietmaier.toml).
    platform = tmbs.Platform.from_toml(os.path.join(SOURCE_DIR, "data", "dietmaier.toml"))
    lengths = [1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071]
    modes = tmbs.assemblies(lengths, platform)
    assert len(modes.mode) == 40 and all(status == "ok" for status in modes.status)
    assert list(modes.mode) == list(range(1, 41))


def test_threads_give_the_same_results(random_poses):
    lengths = tmbs.lengths(random_poses).L
    expected_lengths = lengths.copy()
    expected_pose = tmbs.forward(lengths, warm=False).pose

    def work(_):
        return tmbs.lengths(random_poses).L, tmbs.forward(lengths, warm=False).pose

    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        for got_lengths, got_pose in pool.map(work, range(16)):
            np.testing.assert_array_equal(got_lengths, expected_lengths)
            np.testing.assert_array_equal(got_pose, expected_pose)


def test_help_reads_like_the_command_help():
    assert "Eq 6-9" in tmbs.lengths.__doc__ and "[in]" in tmbs.lengths.__doc__
    assert "tmbs pose" in tmbs.forward.__doc__
