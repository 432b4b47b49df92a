"""tmbs.trajectory, tmbs.workspace and tmbs.servo against `tmbs trajectory`, `tmbs workspace`
and `tmbs servo`: the same numbers, bit for bit (CSV carries shortest round-trip numbers, so
float() of a field is the exact double), the same statuses and messages, and clear errors for
wrong arrays and options."""

import concurrent.futures
import json
import os
import subprocess

import numpy as np
import pytest

import tmbs
from conftest import EXECUTABLE, POSE, SOURCE_DIR, assert_columns_match, csv_text, run_cli

RATES = ["WX", "WY", "WZ", "VX", "VY", "VZ"]
ACCELERATIONS = ["WDX", "WDY", "WDZ", "AX", "AY", "AZ"]


def sine_motion(n=201, rate=100.0):
    """A sinusoidal motion at `rate` Hz: roll 0.1 rad and heave 8 in at 0.5 Hz, sway 3 in."""
    t = np.arange(n) / rate
    w = 2 * np.pi * 0.5
    poses = np.zeros((n, 6))
    poses[:, 0] = 0.1 * np.sin(w * t)
    poses[:, 4] = 3 * np.sin(2 * w * t)
    poses[:, 5] = 8 * np.sin(w * t)
    return t, poses


# --- trajectory -------------------------------------------------------------------------------

TRAJECTORY_OPTIONS = [
    {"cli": [], "py": {}},
    {"cli": ["--stroke", "150,170", "--force", "0,16500"], "py": {"stroke": (150, 170),
                                                                  "force": (0, 16500)}},
    {"cli": ["--max-speed", "10", "--max-acceleration", "30", "--no-gyroscopic"],
     "py": {"max_speed": 10, "max_acceleration": 30, "gyroscopic": False}},
    {"cli": ["--smooth", "3", "--stroke", "130,190"], "py": {"smooth": 3, "stroke": "130,190"}},
]


@pytest.mark.parametrize("options", TRAJECTORY_OPTIONS)
def test_trajectory_matches_the_command(options):
    t, poses = sine_motion()
    rows, status = run_cli(["trajectory", "--input", "-", *options["cli"]],
                           csv_text(["T", *POSE], np.column_stack([t, poses])))
    assert status in (0, 1)
    got = tmbs.trajectory(t, poses, **options["py"])
    assert_columns_match(got.columns(), rows)
    assert got.L.shape == (len(t), 6) and got.Q.dtype == np.float64
    # The summary as `--summary` writes it.
    summary, summary_status = run_cli(["trajectory", "--input", "-", "--summary",
                                       *options["cli"]],
                                      csv_text(["T", *POSE], np.column_stack([t, poses])))
    assert summary_status == status
    assert_columns_match(got.summary.columns(), summary)
    # Exit status 1 exactly when some row is outside the limits; no limit: every row unchecked.
    assert (status == 1) == any(s not in ("ok", "unchecked") for s in got.status)
    limited = any(o in options["cli"] for o in ("--stroke", "--force", "--max-speed"))
    assert (not limited) == all(s == "unchecked" for s in got.status)


def test_trajectory_with_the_exact_columns_of_simulate():
    # tmbs.simulate's output with its rates and accelerations is valid input, as on the
    # command line (`tmbs simulate -f csv | tmbs trajectory --input -`).
    sim = tmbs.simulate(end_time=0.5, interval=0.01)
    names = ["T", *POSE, *RATES, *ACCELERATIONS]
    columns = sim.columns()
    table = np.column_stack([columns[name] for name in names])
    # The fields are those columns: pose EUx..Z, rates WX..VZ, accelerations WDX..AZ.
    np.testing.assert_array_equal(table, np.column_stack([sim.T, sim.pose, sim.rates,
                                                          sim.accelerations]))
    rows, status = run_cli(["trajectory", "--input", "-", "--force", "-1e6,1e6"],
                           csv_text(names, table))
    assert status == 0
    got = tmbs.trajectory(sim.T, sim.pose, sim.rates, sim.accelerations, force=(-1e6, 1e6))
    assert_columns_match(got.columns(), rows)
    # The inverse problem gives back simulate's constant forces (1e-6 lb of ~1.6e4: the
    # round trip is 3e-13 relative, README "tmbs trajectory").
    np.testing.assert_allclose(got.Q[:, 0], 16735.55, rtol=1e-9)
    np.testing.assert_allclose(got.Q[:, 5], 14735.55, rtol=1e-9)
    # Only the rates given: the accelerations are derived, as with only WX..VZ in the file.
    rows, _ = run_cli(["trajectory", "--input", "-"],
                      csv_text(["T", *POSE, *RATES], np.column_stack([sim.T, sim.pose,
                                                                      sim.rates])))
    assert_columns_match(tmbs.trajectory(sim.T, sim.pose, sim.rates).columns(), rows)
    # from_poses ignores them.
    derived = tmbs.trajectory(sim.T, sim.pose)
    ignored = tmbs.trajectory(sim.T, sim.pose, sim.rates, sim.accelerations, from_poses=True)
    np.testing.assert_array_equal(ignored.Q, derived.Q)


def test_trajectory_layouts_and_dtypes():
    t, poses = sine_motion(60)
    reference = tmbs.trajectory(t, poses)
    wide = np.zeros((len(t), 12))
    wide[:, ::2] = poses
    for given_t, given_poses in [(t, np.asfortranarray(poses)), (t, wide[:, ::2]),
                                 (list(t), poses.tolist()),
                                 (np.repeat(t, 2)[::2], poses)]:
        got = tmbs.trajectory(given_t, given_poses)
        for name in ("pose", "L", "CMD", "LD", "LDD", "Q", "P", "status"):
            np.testing.assert_array_equal(getattr(got, name), getattr(reference, name),
                                          err_msg=name)


@pytest.mark.parametrize("args, message", [
    ((np.zeros((3, 2)), np.zeros((3, 6))), "T must be a 1-D array"),
    ((np.arange(3.0), np.zeros((4, 6))), r"poses must have shape \(N, 6\) with N = 3"),
    ((np.arange(3.0), np.zeros(6)), r"poses must have shape \(N, 6\)"),
    ((np.arange(3.0), np.zeros((3, 5))), r"poses must have shape \(N, 6\) or \(6,\)"),
    ((np.arange(3.0), np.zeros((3, 6)), np.zeros((2, 6))), r"rates must have shape \(N, 6\)"),
])
def test_trajectory_wrong_shapes(args, message):
    with pytest.raises(ValueError, match="tmbs.trajectory: " + message):
        tmbs.trajectory(*args)


def cli_message(args, stdin_text=None):
    """The message of a failed command (stderr without its 'tmbs <command>: ' prefix)."""
    completed = subprocess.run([EXECUTABLE, *args], input=stdin_text, capture_output=True,
                               text=True, check=False)
    assert completed.returncode == 2, completed.stderr
    return completed.stderr.strip().split(": ", 1)[1]


def in_python_words(message, words):
    """The command's message with the settings it names (pairs of the command line's words and
    the Python module's) as the Python module names them."""
    for cli, py in words:
        assert cli in message, message
        message = message.replace(cli, py)
    return message


@pytest.mark.parametrize("cli, py, words", [
    (["--stroke", "190,130"], {"stroke": (190, 130)}, []),
    (["--force", "5,1"], {"force": (5, 1)}, []),
    (["--max-speed", "-1"], {"max_speed": -1}, []),
    (["--smooth", "1"], {"smooth": 1}, [("--smooth 1", "smooth=1")]),
])
def test_trajectory_bad_options_have_the_commands_message(cli, py, words):
    t, poses = sine_motion(20)
    text = csv_text(["T", *POSE], np.column_stack([t, poses]))
    expected = in_python_words(cli_message(["trajectory", "--input", "-", *cli], text), words)
    with pytest.raises(ValueError) as raised:
        tmbs.trajectory(t, poses, **py)
    assert str(raised.value) == "tmbs.trajectory: " + expected


def test_trajectory_bad_input_is_refused_with_the_row():
    t, poses = sine_motion(20)
    back = t.copy()
    back[7] = back[6]
    with pytest.raises(ValueError, match=r"row 7: the time T = .* is not after the previous"):
        tmbs.trajectory(back, poses)
    low = poses.copy()
    low[4, 5] = -500.0
    with pytest.raises(ValueError, match="row 4: the pose puts the platform origin at or below"):
        tmbs.trajectory(t, low)
    bad = poses.copy()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match="row 2: EUy = nan is not a finite number"):
        tmbs.trajectory(t, bad)
    with pytest.raises(ValueError, match="2 rows: rates and accelerations need 3 or more"):
        tmbs.trajectory(t[:2], poses[:2])
    # With the exact columns two rows, or one, are enough (no derivatives needed).
    one = tmbs.trajectory(t[:1], poses[:1], np.zeros((1, 6)), np.zeros((1, 6)))
    # At rest the forces are hold's (1e-9 relative: the same equilibrium by Newton-Euler
    # through the wrench map and by the statics, each to round-off of forces ~1.6e4 lb).
    np.testing.assert_allclose(one.Q[0], tmbs.hold(poses[0]).Q, rtol=1e-9)


# --- workspace --------------------------------------------------------------------------------

WORKSPACE_OPTIONS = [
    {"cli": ["--stroke", "130,190"], "py": {"stroke": (130, 190)}},
    {"cli": ["--stroke", "130,190", "--max-speed", "10", "--force", "-50000,50000"],
     "py": {"stroke": (130, 190), "max_speed": 10, "force": (-50000, 50000)}},
    {"cli": ["--max-speed", "12.5", "--pose", "0.1,0,0.05,2,-3,10"],
     "py": {"max_speed": 12.5, "pose": [0.1, 0, 0.05, 2, -3, 10]}},
    {"cli": ["--force", "-30000,40000", "--pose", "0,0,0,0,0,-10"],
     "py": {"force": "-30000,40000", "pose": np.array([0, 0, 0, 0, 0, -10.0])}},
]


@pytest.mark.parametrize("options", WORKSPACE_OPTIONS)
def test_workspace_matches_the_command(options):
    rows, status = run_cli(["workspace", *options["cli"]])
    assert status == 0
    got = tmbs.workspace(**options["py"])
    table = got.columns()
    assert_columns_match(table, rows)
    assert list(got.dof[:6]) == POSE and got.dof[6] == "payload"
    # JSON too (null for NaN and for a cell without a value: NaN or "" here).
    completed = subprocess.run([EXECUTABLE, "workspace", *options["cli"], "--format", "json"],
                               capture_output=True, text=True, check=True)
    for k, row in enumerate(json.loads(completed.stdout)):
        for name, value in row.items():
            if isinstance(value, float):
                assert table[name][k] == value, name
            elif value is None:
                assert table[name][k] == "" if isinstance(table[name], list) else \
                    np.isnan(table[name][k]), name


def test_workspace_slices_match_the_command():
    cli = ["--stroke", "130,190", "--slices", "--levels", "-10,0,12", "--rays", "64",
           "--grid", "9", "--cells", "8"]
    rows, status = run_cli(["workspace", *cli])
    assert status == 0
    got = tmbs.workspace(stroke=(130, 190), slices=True, levels=[-10, 0, 12], rays=64, grid=9,
                         cells=8)
    slices = got.slices
    assert_columns_match(slices.columns(), rows)
    assert list(slices.plane) == ["XY", "XY", "XY", "XZ", "YZ", "volume"]
    np.testing.assert_array_equal(slices.level[:3], [-10, 0, 12])
    assert len(slices.boundary) == 5 and slices.boundary[0].shape == (64, 2)
    assert slices.condition[0].shape == (9, 9)
    assert slices.u[0].shape == (9,) and slices.v[0].shape == (9,)
    # The smallest cond S of a slice is the smallest of its grid (NaN outside).
    for k in range(5):
        assert np.nanmin(slices.condition[k]) == slices.min_cond_S[k]
    # The sheet comes with the slices.
    assert_columns_match(got.columns(), run_cli(["workspace", "--stroke", "130,190"])[0])


@pytest.mark.parametrize("cli, py, words", [
    ([], {}, [("--stroke MIN,MAX", "stroke=(MIN, MAX)"), ("--max-speed V", "max_speed=V"),
              ("--force MIN,MAX", "force=(MIN, MAX)")]),
    (["--stroke", "190,130"], {"stroke": (190, 130)},
     [("--stroke must be MIN,MAX", "stroke must be (MIN, MAX)"), ("got 190,130", "got (190, 130)")]),
    (["--force", "1,2"], {"force": (1, 2)},
     [("--force must be MIN,MAX", "force must be (MIN, MAX)"), ("got 1,2", "got (1, 2)")]),
    (["--stroke", "130,190", "--slices", "--rays", "7"],
     {"stroke": (130, 190), "slices": True, "rays": 7}, [("--rays", "rays")]),
    (["--stroke", "130,190", "--rays", "64"], {"stroke": (130, 190), "rays": 64},
     [("--rays", "rays"), ("give --slices", "give slices=True")]),
    (["--max-speed", "1", "--slices"], {"max_speed": 1, "slices": True},
     [("--slices", "slices=True"), ("--stroke MIN,MAX", "stroke=(MIN, MAX)")]),
    (["--stroke", "130,190", "--pose", "0,0,0,0,0,60"], {"stroke": (130, 190),
                                                        "pose": [0, 0, 0, 0, 0, 60]}, []),
])
def test_workspace_bad_options_have_the_commands_message(cli, py, words):
    expected = in_python_words(cli_message(["workspace", *cli]), words)
    with pytest.raises(ValueError) as raised:
        tmbs.workspace(**py)
    assert str(raised.value) == "tmbs.workspace: " + expected


def test_workspace_wrong_shapes():
    with pytest.raises(ValueError, match=r"tmbs.workspace: pose must be six numbers, shape \(6,\)"):
        tmbs.workspace(stroke=(130, 190), pose=np.zeros(5))
    with pytest.raises(ValueError,
                       match=r"tmbs.workspace: stroke must be two numbers \(MIN, MAX\)"):
        tmbs.workspace(stroke=(130, 150, 190))


def test_workspace_reads_the_platforms_limits(tmp_path):
    config = tmp_path / "limits.toml"
    with open(os.path.join(SOURCE_DIR, "data", "tmbs.toml"), encoding="utf-8") as source:
        config.write_text(source.read() + "\n[limits]\nmin_length = 135\nmax_length = 185\n")
    rows, status = run_cli(["--config", str(config), "workspace"])
    assert status == 0
    got = tmbs.workspace(platform=tmbs.Platform.from_toml(str(config)))
    assert_columns_match(got.columns(), rows)
    # The platform's stroke limits stop the excursions: the fields have the table's numbers.
    np.testing.assert_array_equal(got.max[:6], got.columns()["max"])
    assert np.isfinite(got.max[:6]).all() and list(got.status[:6]) == ["ok"] * 6


# --- servo ------------------------------------------------------------------------------------

SERVO_OPTIONS = [
    {"cli": ["--step", "Z,1"], "py": {"step": ("Z", 1.0)}},
    {"cli": ["--step", "EUx,0.05", "--control", "decentralized", "--integral"],
     "py": {"step": "EUx,0.05", "control": "decentralized", "integral": True}},
    {"cli": ["--sine", "Y,2,1.5", "--actuator", "lag", "--actuator-bandwidth", "15",
             "--force", "-30000,30000", "--frequency", "4", "--damping", "0.8"],
     "py": {"sine": ("Y", 2, 1.5), "actuator": "lag", "actuator_bandwidth": 15,
            "force": (-30000, 30000), "frequency": 4, "damping": 0.8}},
]


@pytest.mark.parametrize("options", SERVO_OPTIONS)
def test_servo_matches_the_command(options):
    timing = ["--end-time", "0.3", "--interval", "0.01"]
    rows, status = run_cli(["servo", *options["cli"], *timing])
    assert status == 0
    got = tmbs.servo(**options["py"], end_time=0.3, interval=0.01)
    assert got.outcome == "ok" and got.stop_time == pytest.approx(0.3)
    assert_columns_match(got.columns(), rows)
    assert got.T.shape == (31,) and got.CMD_L.shape == (31, 6)


def test_servo_columns_hold_what_their_names_say():
    got = tmbs.servo(step=("Z", 1.0), end_time=1.0, interval=0.01)
    # The commanded lengths of a 1 in heave step are the lengths of that pose (1e-9 in: the
    # same Eq 6-9 of lengths ~160 in, by the servo's inverse kinematics and tmbs.lengths).
    commanded = got.CMD_L
    np.testing.assert_allclose(commanded[1:], np.tile(tmbs.lengths([0, 0, 0, 0, 0, 1.0]).L,
                                                      (len(commanded) - 1, 1)), atol=1e-9)
    # ERR = CMD_L - L, and the decoupled loop has settled Z to 1 in by t = 1 s (1e-6 in; its
    # error decays as e^(-22 t)).
    np.testing.assert_allclose(got.ERR, got.CMD_L - got.L, atol=1e-9)
    assert abs(got.pose[-1, 5] - 1.0) < 1e-6


def test_servo_command_trajectory_matches_the_file(tmp_path):
    t, poses = sine_motion(41, rate=20.0)
    path = tmp_path / "motion.csv"
    path.write_text(csv_text(["T", *POSE], np.column_stack([t, poses])))
    timing = ["--end-time", "0.5", "--interval", "0.02"]
    rows, status = run_cli(["servo", "--command", str(path), *timing])
    assert status == 0
    for command in [(t, poses), {"T": t, **{name: poses[:, k] for k, name in enumerate(POSE)}},
                    str(path)]:
        got = tmbs.servo(command=command, end_time=0.5, interval=0.02)
        assert_columns_match(got.columns(), rows)
    # A result with T and pose is a command too: a trajectory of the same samples.
    got = tmbs.servo(command=tmbs.trajectory(t, poses), end_time=0.5, interval=0.02)
    assert_columns_match(got.columns(), rows)


def test_servo_hydraulic_from_the_configuration():
    config = os.path.join(SOURCE_DIR, "data", "hydraulic-example.toml")
    timing = ["--end-time", "0.05", "--interval", "0.005"]
    rows, status = run_cli(["--config", config, "servo", "--step", "Z,0.5", "--actuator",
                            "hydraulic", *timing])
    assert status in (0, 1)
    got = tmbs.servo(step=("Z", 0.5), actuator="hydraulic", config=config, end_time=0.05,
                     interval=0.005)
    assert_columns_match(got.columns(), rows)
    with pytest.raises(ValueError, match="not both"):
        tmbs.servo(step=("Z", 0.5), config=config, platform=tmbs.Platform.default())


def test_servo_sweep_matches_the_command():
    cli = ["--sweep", "Z", "--from", "1", "--to", "8", "--points", "3"]
    completed = subprocess.run([EXECUTABLE, "servo", *cli, "--format", "csv"],
                               capture_output=True, text=True, check=False)
    assert completed.returncode == 0
    rows, _ = run_cli(["servo", *cli])
    got = tmbs.sweep("Z", from_hz=1, to_hz=8, points=3)
    assert_columns_match(got.columns(), rows)
    assert got.summary in completed.stderr
    assert np.isnan(got.bandwidth) or 1 <= got.bandwidth <= 8
    # The response's Z column is the gain; the others are the command's to_EUx .. to_Y.
    np.testing.assert_array_equal(got.response[:, 5], got.gain)
    np.testing.assert_array_equal(got.response[:, 1], got.columns()["to_EUy"])
    assert got.dof == "Z" and list(got.status) == ["ok"] * 3


@pytest.mark.parametrize("cli, py, words", [
    (["--step", "Q,1"], {"step": ("Q", 1)}, [("--step", "step")]),
    (["--step", "Z,1", "--sine", "Z,1,1"], {"step": ("Z", 1), "sine": ("Z", 1, 1)},
     [("--step, --sine, --command and --sweep", "step, sine, command and sweep")]),
    (["--actuator", "hydraulic"], {"actuator": "hydraulic"},
     [("--actuator hydraulic", 'actuator="hydraulic"'), ("--config FILE", "config=FILE")]),
    (["--force", "5,1"], {"force": (5, 1)},
     [("--force MIN,MAX", "force=(MIN, MAX)"), ("got 5,1", "got (5, 1)")]),
    (["--interval", "0"], {"interval": 0}, []),
])
def test_servo_bad_options_have_the_commands_message(cli, py, words):
    expected = in_python_words(cli_message(["servo", *cli]), words)
    with pytest.raises(ValueError) as raised:
        tmbs.servo(**py)
    assert str(raised.value) == "tmbs.servo: " + expected


def test_sweep_bad_band_has_the_commands_message():
    expected = in_python_words(cli_message(["servo", "--sweep", "Z", "--from", "10", "--to", "1"]),
                               [("--from <= --to", "from_hz <= to_hz")])
    with pytest.raises(ValueError) as raised:
        tmbs.sweep("Z", from_hz=10, to_hz=1)
    assert str(raised.value) == "tmbs.sweep: " + expected


@pytest.mark.parametrize("function, cli, keyword, word", [
    (tmbs.servo, ["servo", "--control", "ideal"], "control", "ideal"),
    (tmbs.servo, ["servo", "--actuator", "magic"], "actuator", "magic"),
    (tmbs.simulate, ["simulate", "--integrator", "euler"], "integrator", "euler"),
    (tmbs.sweep, ["servo", "--sweep", "Q"], "dof", "Q"),
])
def test_a_wrong_word_is_named_with_the_commands_words(function, cli, keyword, word):
    # The package checks the words: its message names the argument, the word given and the
    # words the command accepts (those its message lists).
    expected = cli_message(cli)
    with pytest.raises(ValueError) as raised:
        function(**{keyword: word})
    message = str(raised.value)
    assert message.startswith(f"tmbs.{function.__name__}: {keyword} must be one of "), message
    assert repr(word) in message
    allowed = message.split(" must be one of ")[1].split(", got ")[0]
    for accepted in allowed.replace('"', "").split(", "):
        assert accepted in expected, (accepted, expected)


def test_servo_wrong_command_shapes():
    with pytest.raises(ValueError, match=r"command's poses must have shape \(N, 6\) for the 3"):
        tmbs.servo(command=(np.arange(3.0), np.zeros((4, 6))))
    with pytest.raises(ValueError, match="command has no column EUz"):
        tmbs.servo(command={"T": [0.0], "EUx": [0.0], "EUy": [0.0]})
    with pytest.raises(TypeError, match="tmbs.servo: step's DOF must be a string, got float"):
        tmbs.servo(step=(1.0, 2.0))
    with pytest.raises(TypeError, match=r"tmbs.servo: step must be a tuple \(DOF, AMPLITUDE\)"):
        tmbs.servo(step=("Z", 1.0, 2.0))


# --- simulate through the command's option code ------------------------------------------------

@pytest.mark.parametrize("cli, py, words", [
    (["--max-euy", "95"], {"max_euy": 95}, [("--max-euy", "max_euy")]),
    (["--stroke", "190,130"], {"stroke": (190, 130)},
     [("--stroke MIN,MAX", "stroke=(MIN, MAX)"), ("got 190,130", "got (190, 130)")]),
    (["--interval", "-1"], {"interval": -1}, []),
])
def test_simulate_bad_options_have_the_commands_message(cli, py, words):
    expected = in_python_words(cli_message(["simulate", *cli]), words)
    with pytest.raises(ValueError) as raised:
        tmbs.simulate(**py)
    assert str(raised.value) == "tmbs.simulate: " + expected


def test_simulate_options_match_the_command():
    cli = ["--end-time", "0.2", "--interval", "0.02", "-q", "16000,16100,16200,16300,16400,14000",
           "--pose", "0.01,0,0,0,0,1", "--rates", "0,0.1,0,1,0,0", "--integrator", "rk4"]
    rows, status = run_cli(["simulate", *cli])
    assert status == 0
    got = tmbs.simulate(end_time=0.2, interval=0.02,
                        forces=[16000, 16100, 16200, 16300, 16400, 14000],
                        pose=[0.01, 0, 0, 0, 0, 1], rates=[0, 0.1, 0, 1, 0, 0], integrator="rk4")
    assert_columns_match(got.columns(), rows)
    # The initial state given is the first report's.
    np.testing.assert_array_equal(got.pose[0], [0.01, 0, 0, 0, 0, 1])
    np.testing.assert_array_equal(got.rates[0], [0, 0.1, 0, 1, 0, 0])


# --- threads ----------------------------------------------------------------------------------

def test_the_new_functions_give_the_same_results_from_threads():
    t, poses = sine_motion(200)

    def work(_):
        return (tmbs.trajectory(t, poses, force=(0, 17000)).Q,
                tmbs.workspace(stroke=(130, 190), max_speed=10).max,
                tmbs.servo(step=("Z", 1), end_time=0.1, interval=0.01).ERR)

    expected = work(None)
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        for got in pool.map(work, range(12)):
            for a, b in zip(got, expected):
                np.testing.assert_array_equal(a, b)


def test_docstrings_read_like_the_command_help():
    assert "tmbs trajectory" in tmbs.trajectory.__doc__ and "[in/s^2]" in tmbs.trajectory.__doc__
    assert "tmbs workspace" in tmbs.workspace.__doc__ and "[lb]" in tmbs.workspace.__doc__
    assert "tmbs servo" in tmbs.servo.__doc__ and "[Hz]" in tmbs.servo.__doc__
