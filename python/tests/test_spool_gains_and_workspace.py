"""The hydraulic spool's gains as keywords of the loop's functions (tmbs.servo, tmbs.sweep,
tmbs.replay, tmbs.sine_limits, tmbs.envelope), the [actuator] table's pressure_feedback and
velocity_feedforward, against `tmbs servo` and `tmbs hydraulics` with --pressure-feedback and
--velocity-feedforward bit for bit; and tmbs.hydraulics(workspace=True) against `tmbs
hydraulics --workspace`."""

import os
import subprocess

import numpy as np
import pytest

import tmbs
from conftest import EXECUTABLE, SOURCE_DIR, assert_columns_match, cli_table

CONFIG = os.path.join(SOURCE_DIR, "data", "hydraulic-example.toml")


def test_the_envelope_and_the_sines_take_the_spool_gains_as_the_command_does():
    band = tmbs.envelope("Z", config=CONFIG, from_hz=1.0, to_hz=20.0, points=9,
                         actuator="hydraulic", velocity_feedforward=1.0)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--envelope", "Z",
                                     "--from", "1", "--to", "20", "--points", "9",
                                     "--actuator", "hydraulic", "--velocity-feedforward", "1"])
    assert status == 0
    assert_columns_match(band.columns(), rows, names)
    # The velocity fed forward lifts heave's -3 dB point from 2.32 Hz to 5.57 Hz
    # (docs/control.md, the spool gains).
    assert "follows to -3 dB up to 5.574 Hz" in band.loop_band
    plain = tmbs.envelope("Z", config=CONFIG, from_hz=1.0, to_hz=20.0, points=9,
                          actuator="hydraulic")
    assert "follows to -3 dB up to 2.324 Hz" in plain.loop_band
    at = tmbs.sine_limits(10.0, config=CONFIG, actuator="hydraulic", pressure_feedback=2e-4)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--at", "10",
                                     "--actuator", "hydraulic", "--pressure-feedback", "2e-4"])
    assert status == 0
    assert_columns_match(at.columns(), rows, names)
    without = tmbs.sine_limits(10.0, config=CONFIG, actuator="hydraulic")
    assert not np.array_equal(at.gain, without.gain)  # the feedback changes the loop


def test_a_servo_run_and_a_sweep_take_the_spool_gains():
    run = tmbs.servo(step=("Z", 1.0), end_time=0.3, interval=0.05, actuator="hydraulic",
                     config=CONFIG, pressure_feedback=2e-4, velocity_feedforward=0.5)
    names, rows, status = cli_table(["servo", "--step", "Z,1", "--end-time", "0.3",
                                     "--interval", "0.05", "--actuator", "hydraulic",
                                     "--config", CONFIG, "--pressure-feedback", "2e-4",
                                     "--velocity-feedforward", "0.5"])
    assert status == 0
    assert_columns_match(run.columns(), rows, names)
    table = tmbs.servo(step=("Z", 1.0), end_time=0.3, interval=0.05, actuator="hydraulic",
                       config=CONFIG)
    assert not np.array_equal(run.pose, table.pose)  # not the table's gains (0 and 0)
    swept = tmbs.sweep("Z", from_hz=2.0, to_hz=8.0, points=2, actuator="hydraulic",
                       config=CONFIG, velocity_feedforward=1.0)
    names, rows, status = cli_table(["servo", "--sweep", "Z", "--from", "2", "--to", "8",
                                     "--points", "2", "--actuator", "hydraulic", "--config",
                                     CONFIG, "--velocity-feedforward", "1"])
    assert status == 0
    assert_columns_match(swept.columns(), rows, names)


def test_bad_spool_gains_are_refused_by_every_loop_as_by_the_command():
    message = "must be finite numbers >= 0"
    completed = subprocess.run([EXECUTABLE, "servo", "--step", "Z,1", "--actuator", "hydraulic",
                                "--config", CONFIG, "--pressure-feedback", "-1"],
                               capture_output=True, text=True, check=False)
    assert completed.returncode == 2 and message in completed.stderr
    t = np.arange(0.0, 1.0, 0.005)
    target = np.zeros((t.size, 6))
    target[:, 5] = 0.1 * np.sin(2 * np.pi * t)
    for call in (
            lambda: tmbs.servo(step=("Z", 1.0), actuator="hydraulic", config=CONFIG,
                               pressure_feedback=-1.0),
            lambda: tmbs.replay(t, target, actuator="hydraulic", config=CONFIG,
                                velocity_feedforward=-1.0),
            lambda: tmbs.envelope("Z", config=CONFIG, actuator="hydraulic",
                                  velocity_feedforward=-1.0),
            lambda: tmbs.sine_limits(10.0, config=CONFIG, actuator="hydraulic",
                                     pressure_feedback=-1.0)):
        with pytest.raises(ValueError, match=message):
            call()
    with pytest.raises(TypeError, match="pressure_feedback"):
        tmbs.servo(step=("Z", 1.0), actuator="hydraulic", config=CONFIG, pressure_feedback="1")


def test_the_workspace_mode_is_the_commands():
    got = tmbs.hydraulics(config=CONFIG, workspace=True, grid=3)
    completed = subprocess.run([EXECUTABLE, "hydraulics", "--config", CONFIG, "--workspace",
                                "--grid", "3", "--format", "csv"],
                               capture_output=True, text=True, check=False)
    assert completed.returncode == 0
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--workspace",
                                     "--grid", "3"])
    assert_columns_match(got.columns(), rows, names)
    assert got.summary in completed.stderr
    assert got.status == "ok" and got.reachable <= got.checked == 3**6
    # The lowest mode over the grid is no higher than at its centre, neutral (6.94 Hz).
    assert got.frequency <= tmbs.hydraulics(config=CONFIG).frequency[0]
    assert got.pose.shape == (6,) and got.shape.shape == (6,)
    spanned = tmbs.hydraulics(config=CONFIG, workspace=True, grid=3,
                              span=[0.05, 0.05, 0.05, 2.0, 2.0, 2.0], degrees=False)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--workspace",
                                     "--grid", "3", "--span", "0.05,0.05,0.05,2,2,2"])
    assert status == 0
    assert_columns_match(spanned.columns(), rows, names)
    with pytest.raises(ValueError, match="grid"):
        tmbs.hydraulics(config=CONFIG, workspace=True, grid=12)
    with pytest.raises(ValueError, match="workspace=True"):
        tmbs.hydraulics(config=CONFIG, grid=3)
