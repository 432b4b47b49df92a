"""tmbs.replay against `tmbs replay` and `tmbs.servo`: the iterations' table is the command's
CSV bit for bit, the drive is the command's --drive file, the drive played by tmbs.servo alone
reproduces the target (the error computed here), and bad arguments are refused by name."""

import os
import subprocess

import numpy as np
import pytest

import tmbs
from conftest import EXECUTABLE, assert_columns_match, cli_table, csv_text

DT = 0.01
T = np.arange(0, 401) * DT  # 4 s at 100 Hz
FADE = np.sin(np.pi * T / T[-1]) ** 2  # at rest at neutral at both ends
TARGET = np.zeros((T.size, 6))
TARGET[:, 5] = 0.4 * FADE * (np.sin(2 * np.pi * 1.5 * T) + 0.5 * np.sin(2 * np.pi * 3.5 * T))
TARGET[:, 1] = 0.01 * FADE * np.sin(2 * np.pi * 2.5 * T + 1.0)
JOINT_RADIUS = 100.0  # the TMBS platform circle RP [in] (data/tmbs.toml)


def worst_share(target, achieved):
    """The largest RMS error over the six degrees of freedom, each against the target's RMS or
    a tenth of the largest (angles as arcs at the joint radius): tmbs replay's measure."""
    arc = np.array([JOINT_RADIUS] * 3 + [1.0] * 3)
    rms_target = np.sqrt(np.mean((target * arc) ** 2, axis=0))
    rms_error = np.sqrt(np.mean(((target - achieved) * arc) ** 2, axis=0))
    return float(np.max(rms_error / np.maximum(rms_target, 0.1 * rms_target.max())))


@pytest.fixture(scope="module")
def result():
    return tmbs.replay(T, TARGET, feedforward="weight")


@pytest.fixture(scope="module")
def target_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("replay") / "target.csv"
    path.write_text(csv_text(["T", "EUx", "EUy", "EUz", "X", "Y", "Z"],
                             np.column_stack([T, TARGET])))
    return str(path)


def test_the_fields_have_the_shapes_of_the_data(result):
    m = result.iteration.size
    assert m >= 2 and result.iteration.dtype == np.int64
    assert list(result.iteration) == list(range(m))
    for field in (result.rms, result.peak, result.share):
        assert field.shape == (m, 6) and field.dtype == np.float64
    assert result.worst.shape == (m,) and result.kept.dtype == np.bool_
    assert result.kept.sum() == 1
    assert result.drive.shape == (T.size, 6) and result.response.shape == (T.size, 6)
    np.testing.assert_array_equal(result.T, T)
    assert result.reproduced and result.summary.startswith("reproduced within 2 %")
    # No limit was given: nothing was checked, and the result does not say it was.
    assert result.within_limits is None
    assert result.drive_limits.startswith("not checked")
    np.testing.assert_array_equal(result.worst, result.share.max(axis=1))


def test_the_table_is_the_commands_and_the_drive_its_drive_file(result, target_file, tmp_path):
    drive_file = str(tmp_path / "drive.csv")
    names, rows, status = cli_table(["replay", "--target", target_file, "--feedforward",
                                     "weight", "--drive", drive_file])
    assert status == 0
    assert_columns_match(result.columns(), rows, names)
    _, drive_rows, _ = cli_table(["trajectory", "--input", drive_file, "--columns",
                                  "T,EUx,EUy,EUz,X,Y,Z"])
    drive = np.array([[float(row[name]) for name in ("EUx", "EUy", "EUz", "X", "Y", "Z")]
                      for row in drive_rows])
    np.testing.assert_array_equal(drive, result.drive)


def test_the_drive_played_alone_reproduces_the_target_ten_times_better(result):
    played = tmbs.servo(command=(T, result.drive), feedforward="weight", end_time=T[-1],
                        interval=DT)
    plain = tmbs.servo(command=(T, TARGET), feedforward="weight", end_time=T[-1], interval=DT)
    with_drive = worst_share(TARGET, played.pose)
    without = worst_share(TARGET, plain.pose)
    # servo integrates at 1e-10, replay at 1e-7: ~1e-6 of the motion apart, far below 2 %.
    assert with_drive <= 0.02
    assert 10 * with_drive <= without
    assert result.worst[0] == pytest.approx(without, rel=1e-3)


def test_limits_say_where_the_drive_first_leaves_them():
    far = tmbs.replay(T, 8 * TARGET, feedforward="weight", stroke=(158, 162))
    assert far.within_limits is False
    assert far.drive_first_time == far.drive_first_time  # a time, not NaN
    assert "max_length" in far.drive_limits
    check = tmbs.trajectory(T, far.drive, stroke=(158, 162))
    first = int(np.argmax(check.status != "ok"))
    assert check.status[first] != "ok"
    assert T[first] == far.drive_first_time


def test_degrees_give_the_same_drive_in_degrees(result):
    in_degrees = tmbs.replay(T, np.column_stack([np.degrees(TARGET[:, :3]), TARGET[:, 3:]]),
                             feedforward="weight", degrees=True)
    np.testing.assert_allclose(np.radians(in_degrees.drive[:, :3]), result.drive[:, :3],
                               rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("keywords, error, words", [
    ({"T": T + 1.0}, ValueError, "target: T must start at 0"),
    ({"T": T[:1], "target": TARGET[:1]}, ValueError, "at least two rows"),
    ({"target": TARGET[:, :5]}, ValueError, "target"),
    ({"T": "0,1"}, TypeError, "T"),
    ({"gain": 0.0}, ValueError, "the gain must be in (0, 1]"),
    ({"gain": "half"}, TypeError, "gain"),
    ({"iterations": 2.5}, TypeError, "iterations"),
    ({"tolerance": float("nan")}, ValueError, "tolerance"),
    ({"actuator": "hydrolic"}, ValueError, "actuator"),
])
def test_bad_arguments_are_refused_by_name(keywords, error, words):
    arguments = {"T": T, "target": TARGET, **keywords}
    with pytest.raises(error) as raised:
        tmbs.replay(arguments.pop("T"), arguments.pop("target"), **arguments)
    assert words in str(raised.value)
    assert "--" not in str(raised.value)
