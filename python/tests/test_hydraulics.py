"""tmbs.hydraulics, tmbs.sine_limits and tmbs.envelope against `tmbs hydraulics` (its modes,
--at and --envelope) bit for bit, their fields against the columns, heave's closed forms (the
symmetric TMBS at neutral: every leg moves HGT / L per inch of heave), and their errors."""

import math
import os

import numpy as np
import pytest

import tmbs
from conftest import SOURCE_DIR, assert_columns_match, cli_table, csv_text

CONFIG = os.path.join(SOURCE_DIR, "data", "hydraulic-example.toml")
DOFS = ["EUx", "EUy", "EUz", "X", "Y", "Z"]
POSE_COLUMNS = DOFS


def test_modes_are_the_commands_at_neutral_and_at_rows():
    got = tmbs.hydraulics(config=CONFIG)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG])
    assert status == 0
    assert_columns_match(got.columns(), rows, names)
    assert got.frequency.shape == (6,) and got.shares.shape == (6, 6)
    # The example's legs at mid-stroke: 4 beta A^2 / Vt = 4e5 * 2500 / 3000 lb/in.
    np.testing.assert_allclose(got.stiffness, 4 * 1e5 * 50.0**2 / 3000.0, rtol=1e-12)
    assert got.status == "ok" and got.within_stroke is None
    poses = np.array([[0.05, -0.02, 0.1, 3.0, -2.0, 5.0], [0.0, 0.0, 0.0, 0.0, 0.0, 40.0]])
    many = tmbs.hydraulics(poses, config=CONFIG)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--input", "-"],
                                    csv_text(POSE_COLUMNS, poses))
    assert status == 1  # the second row is at an end of stroke
    assert_columns_match(many.columns(), rows, names)
    assert many.frequency.shape == (2, 6) and many.shares.shape == (2, 6, 6)
    # Field j of the shares is the mode's row of columns Mj_EUx..Mj_Z.
    np.testing.assert_array_equal(many.shares[:, 2, 5], many.columns()["M3_Z"])
    assert many.status[0] == "ok" and many.status[1].startswith("end of stroke")


def test_sine_limits_are_the_commands_and_heaves_closed_form():
    got = tmbs.sine_limits(10.0, config=CONFIG)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--at", "10"])
    assert status == 0
    assert_columns_match(got.columns(), rows, names)
    # Heave at 10 Hz, limited by the valves: Kv sqrt(Ps) / A over (HGT / L) 2 pi 10 [in].
    platform = tmbs.Platform.default()
    leg = np.array([0.0, 0.0, platform.hgt]) + platform.platform_joints[0] - \
        platform.base_joints[0]
    rated = 25.0 * math.sqrt(3000.0) / 50.0
    flow_in = rated / (2 * math.pi * 10.0 * leg[2] / np.linalg.norm(leg))
    assert math.isclose(got.flow[5], flow_in, rel_tol=1e-12)
    assert got.amplitude[5] == got.flow[5] and got.limit[5] == "valve flow"
    np.testing.assert_array_equal(got.amplitude, np.minimum(np.minimum(got.stroke, got.flow),
                                                            got.force))


def test_the_envelope_is_the_commands_and_its_regimes_meet_where_the_limits_do():
    got = tmbs.envelope("Z", config=CONFIG, from_hz=0.1, to_hz=100.0, points=13)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--envelope", "Z",
                                     "--from", "0.1", "--to", "100", "--points", "13"])
    assert status == 0
    assert_columns_match(got.columns(), rows, names)
    assert got.frequency.shape == (13,) and got.limit.shape == (13,)
    # The flow's amplitude is its velocity over omega, the force's its acceleration over
    # omega^2: where two laws meet is a crossover (the same quotients: 1e-12 relative).
    omega = 2 * math.pi * got.frequency
    velocity = got.flow[0] * omega[0]
    acceleration = got.force[0] * omega[0] ** 2
    assert math.isclose(got.stroke_to_flow_hz, velocity / got.stroke[0] / (2 * math.pi),
                        rel_tol=1e-12)
    assert math.isclose(got.flow_to_force_hz, acceleration / velocity / (2 * math.pi),
                        rel_tol=1e-12)
    below = got.frequency < got.stroke_to_flow_hz
    above = got.frequency > got.flow_to_force_hz
    assert set(got.limit[below]) == {"stroke"} and set(got.limit[above]) == {"force"}
    assert set(got.limit[~below & ~above]) == {"valve flow"}
    assert got.regimes.startswith("Z: stroke below 0.1453 Hz")


def test_the_closed_loop_is_the_commands_and_the_design_without_gravitys_stiffness(tmp_path):
    # The example with gravity 1 in/s^2: the weight's stiffness against the loops, ~3 % of Kp
    # at 386.4 in/s^2, is 386 times smaller, ~1e-4 of Kp: 5e-3 dB and 0.05 deg hold the rest.
    weak = tmp_path / "weak.toml"
    with open(CONFIG, encoding="utf-8") as example:
        weak.write_text(example.read().replace("gravity = 386.40000000000003", "gravity = 1.0"))
    pose = [0.05, -0.03, 0.1, 4.0, -2.0, 6.0]
    got = tmbs.sine_limits(3.0, pose, config=str(weak), loop_frequency=4.0, damping=0.5,
                           actuator="lag", actuator_bandwidth=15.0)
    names, rows, status = cli_table(["hydraulics", "--config", str(weak), "--at", "3",
                                     "--pose", ",".join(str(q) for q in pose), "--frequency",
                                     "4", "--damping", "0.5", "--actuator", "lag",
                                     "--actuator-bandwidth", "15"])
    assert status == 0
    assert_columns_match(got.columns(), rows, names)
    wn, zeta, a, s = 2 * math.pi * 4.0, 0.5, 2 * math.pi * 15.0, 2j * math.pi * 3.0
    design = a * wn**2 / (s**3 + a * s**2 + a * 2 * zeta * wn * s + a * wn**2)
    np.testing.assert_allclose(got.gain, 20 * math.log10(abs(design)), atol=5e-3)
    np.testing.assert_allclose(got.phase, math.degrees(np.angle(design)), atol=0.05)
    assert got.loop == "decoupled, lag actuators of 15 Hz, 4 Hz, zeta 0.5, the weight fed forward"
    band = tmbs.envelope("Z", config=CONFIG, from_hz=1.0, to_hz=20.0, points=9,
                         actuator="hydraulic")
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--envelope", "Z",
                                     "--from", "1", "--to", "20", "--points", "9",
                                     "--actuator", "hydraulic"])
    assert status == 0
    assert_columns_match(band.columns(), rows, names)
    np.testing.assert_array_equal(band.loop, np.where(band.gain >= -3.0, "follows", "limits"))
    assert "follows to -3 dB up to 2.324 Hz" in band.loop_band


def test_the_sizing_is_the_commands_and_reaches_its_target():
    got = tmbs.size("Z", 1.0, 10.0, config=CONFIG)
    names, rows, status = cli_table(["hydraulics", "--config", CONFIG, "--size", "Z,1,10"])
    assert status == 0
    assert_columns_match(got.columns(), rows, names)
    assert got.status == "ok" and got.summary.startswith("Z 1 in at 10 Hz takes pistons of")
    # The flow the valves rate, Kv sqrt(Ps), passes the legs' speed through the third of the
    # supply the peak load pressure (two thirds of it) leaves.
    assert math.isclose(got.rated_flow, got.valve_gain * math.sqrt(got.supply_pressure),
                        rel_tol=1e-15)
    assert math.isclose(got.rated_flow * math.sqrt(1.0 / 3.0), got.piston_area * got.leg_speed,
                        rel_tol=1e-12)
    # With the example's 30 in cylinders the oil columns set the area at 10 Hz: the lowest
    # mode at 3 x 10 Hz (the eigensolver's round-off, 1e-10), the stroke kept, the chambers
    # the swept volume and a fifth of it again.
    assert got.area_set_by == "oil column"
    assert math.isclose(got.lowest_mode, 30.0, rel_tol=1e-10)
    assert got.leg_stroke == 30.0 and got.supply_pressure < 3000.0
    assert math.isclose(got.total_volume, 2 * got.piston_area * got.leg_stroke * 1.2,
                        rel_tol=1e-12)
    bare = tmbs.size("Z", 1.0, 10.0, config=CONFIG, dead_volume=0.0)
    assert math.isclose(got.piston_area / bare.piston_area, 1.2, rel_tol=1e-9)
    # The simulated check: the command's numbers, the amplitude within 5 %, the pressure below
    # the relief, the flow below the rated.
    assert got.confirmed and got.sim_check == "confirmed"
    assert abs(got.sim_amplitude - 1.0) <= 0.05
    assert got.sim_peak_pressure < got.supply_pressure and got.sim_peak_flow < got.rated_flow
    assert "the sizing is confirmed" in got.check
    # 20 in of heave at 1 Hz: the force at two thirds of the supply pressure sets it.
    slow = tmbs.size("Z", 20.0, 1.0, config=CONFIG)
    assert slow.area_set_by == "force" and slow.supply_pressure == 3000.0
    assert math.isclose(slow.piston_area * slow.supply_pressure * 2.0 / 3.0, slow.leg_force,
                        rel_tol=1e-12)
    roll = tmbs.size("EUx", 1.5, 10.0, config=CONFIG, degrees=True)
    assert roll.columns()["amplitude"][0] == 1.5
    assert math.isclose(roll.lowest_mode, 30.0, rel_tol=1e-10)


def test_a_trajectory_on_the_hydraulic_platform_checks_the_valves_and_the_supply():
    # 0.5 in of heave at 10 Hz: near the peaks of speed the legs push against the platform's
    # inertia, and the valves' flow at that load pressure is short of the speed.
    t = np.arange(0.0, 0.5 + 1e-9, 0.0025)
    poses = np.zeros((t.size, 6))
    poses[:, 5] = 0.5 * np.sin(2 * np.pi * 10 * t)
    got = tmbs.trajectory(t, poses, platform=tmbs.Platform.from_toml(CONFIG))
    names, rows, status = cli_table(["trajectory", "--config", CONFIG, "--input", "-"],
                                    csv_text(["T"] + POSE_COLUMNS, np.column_stack([t, poses])))
    assert status == 1
    assert_columns_match(got.columns(), rows, names)
    # The rows the valves cannot follow, from the result's own rates and forces.
    speed = 25.0 * np.sqrt(np.maximum(0.0, 3000.0 - np.sign(got.LD) * got.Q / 50.0)) / 50.0
    short = (np.abs(got.LD) > speed).any(axis=1)
    assert short.any()
    assert list(got.status != "ok") == list(short)
    assert all("valve_flow" in text for text in got.status[short])
    checked = dict(zip(got.summary.quantity, got.summary.checked))
    assert checked["LD"] == "valve_flow" and checked["Q"] == "supply_pressure"


def test_degrees_read_and_write_the_angles():
    radians = tmbs.sine_limits(5.0, [0.01, 0, 0, 0, 0, 0], config=CONFIG)
    degrees = tmbs.sine_limits(5.0, [math.degrees(0.01), 0, 0, 0, 0, 0], config=CONFIG,
                               degrees=True)
    np.testing.assert_allclose(degrees.amplitude[:3], np.degrees(radians.amplitude[:3]),
                               rtol=1e-12)
    np.testing.assert_allclose(degrees.amplitude[3:], radians.amplitude[3:], rtol=1e-12)


@pytest.mark.parametrize("call, error, words", [
    (lambda: tmbs.hydraulics(config=os.path.join(SOURCE_DIR, "data", "tmbs.toml")),
     tmbs.ConfigError, "[actuator]"),
    (lambda: tmbs.hydraulics(config=5), TypeError, "config"),
    (lambda: tmbs.hydraulics(), TypeError, "config"),
    (lambda: tmbs.sine_limits(0.0, config=CONFIG), ValueError, "frequency"),
    (lambda: tmbs.sine_limits("10", config=CONFIG), TypeError, "frequency"),
    (lambda: tmbs.envelope("Q", config=CONFIG), ValueError, "dof"),
    (lambda: tmbs.envelope("Z", config=CONFIG, from_hz=10.0, to_hz=1.0), ValueError, "to_hz"),
    (lambda: tmbs.envelope("Z", config=CONFIG, points=0), ValueError, "points"),
    (lambda: tmbs.envelope("Z", config=CONFIG, points=2.5), TypeError, "points"),
    (lambda: tmbs.envelope("Z", config=CONFIG, pose=[0, 0, 0]), ValueError, "pose"),
    (lambda: tmbs.sine_limits(10.0, config=CONFIG, control="central"), ValueError, "control"),
    (lambda: tmbs.envelope("Z", config=CONFIG, damping="0.7"), TypeError, "damping"),
    (lambda: tmbs.envelope("Z", config=CONFIG, loop_frequency=-1.0), ValueError,
     "loop frequency"),
    (lambda: tmbs.size("Z", -1.0, 10.0, config=CONFIG), ValueError, "amplitude"),
    (lambda: tmbs.size("Z", 1.0, 10.0, config=CONFIG, mode_ratio="3"), TypeError,
     "mode_ratio"),
])
def test_bad_arguments_say_what_is_wrong(call, error, words):
    with pytest.raises(error) as raised:
        call()
    assert words in str(raised.value) and "--" not in str(raised.value)
