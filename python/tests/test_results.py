"""The tmbs result objects: for every function, each field's shape and dtype for no rows, one
row ((6,) and (1, 6)) and many; every column of columns() held by a field (the same numbers,
bit for bit) or, for the columns that echo the input, the input; columns() the command's CSV
bit for bit; a short repr; read-only fields."""

import dataclasses
import functools

import numpy as np
import pytest

import tmbs
from conftest import LENGTHS, POSE, assert_columns_match, cli_table, csv_text

RATES = ["WX", "WY", "WZ", "VX", "VY", "VZ"]
ACCELERATIONS = ["WDX", "WDY", "WDZ", "AX", "AY", "AZ"]
KINDS = ["none", "one", "one_row", "many"]
ROWS = {"none": 0, "one": 1, "one_row": 1, "many": 5}
SCALARS = {"f": (float, np.floating), "i": (int, np.integer), "b": (bool, np.bool_),
           "U": (str, np.str_)}
DTYPES = {"f": np.float64, "i": np.int64, "b": np.bool_}


def numbered(prefix, count=6):
    return [f"{prefix}{i}" for i in range(1, count + 1)]


def rows_of(kind, seed=3, scale=(0.2, 0.2, 0.2, 10.0, 10.0, 10.0)):
    """Poses (or numbers shaped as poses) for a kind: (0, 6), (6,), (1, 6) or (5, 6)."""
    rng = np.random.default_rng(seed)
    rows = rng.uniform(-1.0, 1.0, (ROWS[kind], 6)) * scale
    return rows[0] if kind == "one" else rows


def assert_field(value, rows, trailing, kind, name):
    """A field: (rows, *trailing) of the dtype, or without the row axis when rows is None
    (a scalar where nothing trails)."""
    if rows is None and trailing == ():
        assert isinstance(value, SCALARS[kind]) and not isinstance(value, np.ndarray), name
        assert kind == "b" or not isinstance(value, (bool, np.bool_)), name
        return
    shape = trailing if rows is None else (rows, *trailing)
    assert isinstance(value, np.ndarray) and value.shape == shape, (name, np.shape(value))
    if kind == "U":
        assert value.dtype.kind == "U", name
    else:
        assert value.dtype == DTYPES[kind], (name, value.dtype)


# The fields that are not per row: the run's, the matrices of a choice, the slices' grids.
NOT_PER_ROW = {"Simulation": {"D", "D_status", "outcome", "stop_time"},
               "ServoRun": {"D", "D_status", "outcome", "stop_time"},
               "Sweep": {"dof", "bandwidth", "summary"}, "Trajectory": {"summary"},
               "DataSheet": {"slices"}, "Slices": {"boundary", "u", "v", "condition"}}


def public_fields(result):
    """A result's fields and computed fields (properties: Lengths.CMD, Poses.status, ...)."""
    computed = [name for name, value in vars(type(result)).items()
                if isinstance(value, (property, functools.cached_property))]
    return [field.name for field in dataclasses.fields(result)
            if not field.name.startswith("_")] + computed


def assert_fields(result, spec, rows, partial=False):
    """Every field of `spec` (name: (trailing shape, dtype kind)) and, unless partial, no
    other per-row field."""
    for name, (trailing, kind) in spec.items():
        assert_field(getattr(result, name), rows, trailing, kind, name)
    if not partial:
        others = set(public_fields(result)) - set(spec)
        assert others <= NOT_PER_ROW.get(type(result).__name__, set()), others


def assert_represented(table, expected):
    """Every column of a columns() table is in `expected` (a field's numbers, or the input
    the column echoes) with the same values, bit for bit."""
    assert set(table) <= set(expected), sorted(set(table) - set(expected))
    for name, value in table.items():
        want = expected[name]
        if isinstance(value, list):
            assert value == [str(item) for item in want], name
        else:
            np.testing.assert_array_equal(value, np.asarray(want), err_msg=name)


def spread(names, array, width=None):
    """Columns `names` from an array whose last axes hold len(names) numbers a row."""
    rows = np.asarray(array).reshape(-1, width or len(names))
    return {name: rows[:, j] for j, name in enumerate(names)}


def per_row(**fields):
    return {name: np.atleast_1d(value) for name, value in fields.items()}


def assert_common(result, cli_args, stdin_text=None):
    """columns() is the command's CSV; the repr is short; the fields are read-only."""
    names, rows, _ = cli_table(cli_args, stdin_text)
    assert_columns_match(result.columns(), rows, names)
    text = repr(result)
    assert len(text) < 400 and "array(" not in text and "\n" not in text, text
    for name in ["_columns", *public_fields(result)]:
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(result, name, None)
    # The table is a copy: changing it leaves the result's.
    table = result.columns()
    table.clear()
    assert result.columns()


def axis(kind):
    return None if kind == "one" else ROWS[kind]


# --- the kinematics ----------------------------------------------------------------------------

@pytest.mark.parametrize("kind", KINDS)
def test_lengths(kind):
    poses = rows_of(kind)
    got = tmbs.lengths(poses, stroke=(150, 170))
    assert_fields(got, {"L": ((6,), "f"), "CMD": ((6,), "f"), "within_stroke": ((), "b"),
                        "status": ((), "U")}, axis(kind))
    table = got.columns()
    expected = {**spread(POSE, poses), **spread(LENGTHS, got.L), **spread(numbered("CMD"), got.CMD),
                **per_row(within_stroke=got.within_stroke, status=got.status)}
    assert_represented(table, expected)
    assert_common(got, ["lengths", "--input", "-", "--stroke", "150,170"],
                  csv_text(POSE, np.reshape(poses, (-1, 6))))
    # No limit: nothing checked.
    plain = tmbs.lengths(poses)
    assert plain.within_stroke is None and "within_stroke" not in plain.columns()
    assert_common(plain, ["lengths", "--input", "-"], csv_text(POSE, np.reshape(poses, (-1, 6))))


POSES_SPEC = {"pose": ((6,), "f"), "iterations": ((), "i"), "residual": ((), "f"),
              "converged": ((), "b"), "certified": ((), "b"), "unique_within": ((), "f"),
              "error_bound": ((), "f"), "start": ((), "U"), "branch": ((), "U"),
              "status": ((), "U")}


@pytest.mark.parametrize("kind", KINDS)
def test_forward(kind):
    lengths = tmbs.lengths(rows_of(kind)).L
    got = tmbs.forward(lengths)
    assert_fields(got, POSES_SPEC, axis(kind))
    expected = {**spread(LENGTHS, lengths), **spread(POSE, got.pose),
                **per_row(**{name: getattr(got, name) for name in POSES_SPEC if name != "pose"})}
    assert_represented(got.columns(), expected)
    assert_common(got, ["pose", "--input", "-"], csv_text(LENGTHS, np.reshape(lengths, (-1, 6))))
    quick = tmbs.forward(lengths, certify=False)
    assert quick.certified is None and quick.unique_within is None and quick.error_bound is None
    assert_fields(quick, {name: POSES_SPEC[name] for name in ("pose", "iterations", "status")},
                  axis(kind), partial=True)


ASSEMBLIES_SPEC = {"row": ((), "i"), "L": ((6,), "f"), "mode": ((), "i"), "pose": ((6,), "f"),
                   "residual": ((), "f"), "cond_S": ((), "f"), "above_base": ((), "b"),
                   "certified": ((), "b"), "unique_within": ((), "f"), "error_bound": ((), "f"),
                   "nearest": ((), "b"), "distance": ((), "f"), "path_failures": ((), "i"),
                   "status": ((), "U")}


@pytest.mark.parametrize("kind", KINDS)
def test_assemblies(kind):
    lengths = tmbs.lengths(rows_of(kind) if kind == "one" else rows_of(kind)[:3]).L
    got = tmbs.assemblies(lengths)
    # One row per mode, also for one length set (the modes are rows).
    count = len(got.mode)
    assert (count == 0) == (kind == "none")
    assert_fields(got, ASSEMBLIES_SPEC, count)
    np.testing.assert_array_equal(got.L, np.reshape(lengths, (-1, 6))[got.row])
    expected = {**spread(LENGTHS, got.L), **spread(POSE, got.pose),
                **{name: getattr(got, name) for name in ASSEMBLIES_SPEC}}
    assert_represented(got.columns(), expected)
    assert_common(got, ["assemblies", "--input", "-"],
                  csv_text(LENGTHS, np.reshape(lengths, (-1, 6))))


# --- the statics -------------------------------------------------------------------------------

@pytest.mark.parametrize("kind", KINDS)
def test_wrench(kind):
    poses = rows_of(kind)
    forces = rows_of(kind, seed=4, scale=(2e4,) * 6)
    got = tmbs.wrench(poses, forces)
    assert_fields(got, {"force": ((3,), "f"), "torque": ((3,), "f"),
                        "angular_acceleration": ((3,), "f"), "status": ((), "U")}, axis(kind))
    expected = {**spread(POSE, poses), **spread(numbered("Q"), forces),
                **spread(["FX", "FY", "FZ"], got.force), **spread(["TX", "TY", "TZ"], got.torque),
                **spread(["ANGACX", "ANGACY", "ANGACZ"], got.angular_acceleration),
                **per_row(status=got.status)}
    assert_represented(got.columns(), expected)
    table = np.column_stack([np.reshape(poses, (-1, 6)), np.reshape(forces, (-1, 6))])
    assert_common(got, ["wrench", "--input", "-"], csv_text(POSE + numbered("Q"), table))


@pytest.mark.parametrize("kind", KINDS)
def test_rates(kind):
    poses = rows_of(kind)
    rates = rows_of(kind, seed=6, scale=(0.5, 0.5, 0.5, 5.0, 5.0, 5.0))
    got = tmbs.rates(poses, rates)
    assert_fields(got, {"swivel_velocity": ((6, 3), "f"), "LD": ((6,), "f"),
                        "status": ((), "U")}, axis(kind))
    swivel = [f"SV{i}{a}" for i in range(1, 7) for a in "XYZ"]
    expected = {**spread(POSE, poses), **spread(RATES, rates),
                **spread(swivel, got.swivel_velocity), **spread(numbered("LD"), got.LD),
                **per_row(status=got.status)}
    assert_represented(got.columns(), expected)
    table = np.column_stack([np.reshape(poses, (-1, 6)), np.reshape(rates, (-1, 6))])
    assert_common(got, ["rates", "--input", "-"], csv_text(POSE + RATES, table))


@pytest.mark.parametrize("kind", KINDS)
def test_jacobian(kind):
    poses = rows_of(kind)
    got = tmbs.jacobian(poses)
    assert_fields(got, {"S": ((6, 6), "f"), "S_inv": ((6, 6), "f"), "D": ((6, 6), "f"),
                        "cond_S": ((), "f"), "D_eigenvalues": ((6,), "f"), "D_mass": ((), "f"),
                        "status": ((), "U")}, axis(kind))
    pairs = [f"{i}{j}" for i in range(1, 7) for j in range(1, 7)]
    expected = {**spread(POSE, poses), **spread([f"S{p}" for p in pairs], got.S, 36),
                **spread([f"Sinv{p}" for p in pairs], got.S_inv, 36),
                **spread([f"D{p}" for p in pairs], got.D, 36),
                **spread(numbered("DE"), got.D_eigenvalues),
                **per_row(cond_S=got.cond_S, D_mass=got.D_mass, status=got.status)}
    assert_represented(got.columns(), expected)
    assert_common(got, ["jacobian", "--input", "-"], csv_text(POSE, np.reshape(poses, (-1, 6))))


@pytest.mark.parametrize("kind", KINDS)
def test_hold(kind):
    pose = rows_of(kind)
    if kind != "one":
        # One pose only, as `tmbs hold --pose`.
        with pytest.raises(ValueError, match=r"^tmbs.hold: pose must be six numbers, shape \(6,\)"):
            tmbs.hold(pose)
        return
    got = tmbs.hold(pose)
    assert_fields(got, {"Q": ((6,), "f"), "L": ((6,), "f"), "DL": ((6,), "f"),
                        "status": ((), "U")}, None)
    assert got.status == "ok"
    expected = {**spread(numbered("Q"), got.Q), **spread(LENGTHS, got.L),
                **spread(numbered("DL"), got.DL)}
    assert_represented(got.columns(), expected)
    assert_common(got, ["hold", "--pose", ",".join(repr(float(v)) for v in pose)])


# --- the dynamics ------------------------------------------------------------------------------

RUN_SPEC = {"T": ((), "f"), "L": ((6,), "f"), "DL": ((6,), "f"), "LD": ((6,), "f"),
            "pose": ((6,), "f"), "euler_rates": ((3,), "f"), "rates": ((6,), "f"),
            "accelerations": ((6,), "f"), "omega_base": ((3,), "f"),
            "omega_dot_base": ((3,), "f"), "euler_parameters": ((4,), "f"),
            "quaternion": ((4,), "f")}
# Settings giving no report (a start outside the stroke stops the run at t = 0), one (a run
# that ends where it starts) and several.
RUNS = {"none": ["--stroke", "160.1,170"], "one": ["--end-time", "0"],
        "many": ["--end-time", "0.2", "--interval", "0.05"]}


def run_columns(got):
    """The columns a run's fields hold, by the command's names."""
    expected = {"T": got.T, **spread(LENGTHS, got.L), **spread(numbered("DL"), got.DL),
                **spread(numbered("LD"), got.LD), **spread(POSE, got.pose),
                **spread(["EUxD", "EUyD", "EUzD"], got.euler_rates),
                **spread(RATES, got.rates), **spread(ACCELERATIONS, got.accelerations),
                **spread(["WXB", "WYB", "WZB"], got.omega_base),
                **spread(["WDXB", "WDYB", "WDZB"], got.omega_dot_base),
                **spread(["E0", "E1", "E2", "E3"], got.euler_parameters),
                **spread(["QUAT0", "QUAT1", "QUAT2", "QUAT3"], got.quaternion)}
    if got.D is not None:
        expected.update(spread([f"D{i}{j}" for i in range(1, 7) for j in range(1, 7)], got.D, 36))
        expected["D_STATUS"] = got.D_status
    return expected


def options(cli):
    """The command's options (flags with numbers) as the function's keywords."""
    out = {}
    for flag, value in zip(cli[::2], cli[1::2]):
        numbers = [float(v) for v in value.split(",")]
        name = {"--from": "from_hz", "--to": "to_hz"}.get(flag, flag[2:].replace("-", "_"))
        out[name] = numbers[0] if len(numbers) == 1 else tuple(numbers)
    if "points" in out:
        out["points"] = int(out["points"])
    return out


@pytest.mark.parametrize("kind", ["none", "one", "many"])
@pytest.mark.parametrize("d_matrix", [False, True])
def test_simulate(kind, d_matrix):
    got = tmbs.simulate(d_matrix=d_matrix, **options(RUNS[kind]))
    count = {"none": 0, "one": 1, "many": 5}[kind]
    assert_fields(got, RUN_SPEC, count)
    if d_matrix:
        assert_fields(got, {"D": ((6, 6), "f"), "D_status": ((), "U")}, count, partial=True)
    else:
        assert got.D is None and got.D_status is None
    # The run-level values: how the run ended and when.
    assert isinstance(got.outcome, str) and isinstance(got.stop_time, float)
    assert (got.outcome == "ok") == (kind != "none")
    assert got.stop_time == {"none": 0.0, "one": 0.0, "many": 0.2}[kind]
    assert "outcome" not in got.columns() and "stop_time" not in got.columns()
    assert_represented(got.columns(), run_columns(got))
    assert_common(got, ["simulate", *RUNS[kind], *(["--d-matrix"] if d_matrix else [])])


@pytest.mark.parametrize("kind", ["one", "many"])
def test_servo(kind):
    end = {"one": 0.0, "many": 0.04}[kind]
    got = tmbs.servo(step=("Z", 1.0), end_time=end, interval=0.01)
    count = {"one": 1, "many": 5}[kind]
    assert_fields(got, {**RUN_SPEC, "CMD_L": ((6,), "f"), "ERR": ((6,), "f"),
                        "Q": ((6,), "f")}, count)
    assert got.outcome == "ok" and got.stop_time == end and got.D is None
    expected = {**run_columns(got), **spread(numbered("CMD_L"), got.CMD_L),
                **spread(numbered("ERR"), got.ERR), **spread(numbered("Q"), got.Q)}
    assert_represented(got.columns(), expected)
    assert_common(got, ["servo", "--step", "Z,1", "--end-time", repr(end), "--interval", "0.01"])


def test_servo_of_no_command_rows_is_refused():
    with pytest.raises(ValueError, match="^tmbs.servo: .*command.*no rows"):
        tmbs.servo(command=(np.zeros(0), np.zeros((0, 6))))


@pytest.mark.parametrize("points", [0, 1, 3])
def test_sweep(points):
    band = ["--from", "1", "--to", "1" if points == 1 else "8", "--points", str(points)]
    if points == 0:
        with pytest.raises(ValueError, match=r"^tmbs.sweep: the number of sweep points must"):
            tmbs.sweep("Z", **options(band))
        return
    got = tmbs.sweep("Y", **options(band))
    assert_fields(got, {"frequency": ((), "f"), "gain": ((), "f"), "phase": ((), "f"),
                        "response": ((6,), "f"), "status": ((), "U")}, points)
    assert got.dof == "Y" and isinstance(got.bandwidth, float) and isinstance(got.summary, str)
    assert np.isnan(got.bandwidth) == (points == 1)
    np.testing.assert_array_equal(got.response[:, 4], got.gain)
    expected = {"frequency": got.frequency, "gain": got.gain, "phase": got.phase,
                "status": got.status, **spread([f"to_{dof}" for dof in POSE], got.response)}
    assert "to_Y" not in got.columns()  # the swept degree of freedom's is gain
    assert_represented(got.columns(), expected)
    assert_common(got, ["servo", "--sweep", "Y", *band])


# --- the motion and the data sheet -------------------------------------------------------------

SUMMARY_SPEC = {"quantity": ((), "U"), "actuator": ((), "i"), "unit": ((), "U"),
                "min": ((), "f"), "T_min": ((), "f"), "max": ((), "f"), "T_max": ((), "f"),
                "limit_min": ((), "f"), "limit_max": ((), "f"), "violating_rows": ((), "i"),
                "T_first_violation": ((), "f"), "share_within": ((), "f"),
                "checked": ((), "U")}


@pytest.mark.parametrize("kind", KINDS)
def test_trajectory(kind):
    n = ROWS[kind]
    t = np.arange(n) * 0.01
    poses, rates, accelerations = (np.reshape(rows_of(kind, seed), (-1, 6)) * 0.1
                                   for seed in (7, 8, 9))
    if kind == "one":
        # Rows of a motion, (N, 6), also for one sample.
        with pytest.raises(ValueError, match=r"^tmbs.trajectory: poses must have shape \(N, 6\)"):
            tmbs.trajectory(t, poses[0], rates[0], accelerations[0])
        return
    got = tmbs.trajectory(t, poses, rates, accelerations, stroke=(150, 170))
    six = {name: ((6,), "f") for name in ("pose", "L", "CMD", "LD", "LDD", "Q", "P")}
    assert_fields(got, {"T": ((), "f"), **six, "status": ((), "U")}, n)
    expected = {"T": got.T, **spread(POSE, got.pose), "status": got.status}
    for name in ("L", "CMD", "LD", "LDD", "Q", "P"):
        expected.update(spread(numbered(name), getattr(got, name)))
    assert_represented(got.columns(), expected)
    stdin_text = csv_text(["T", *POSE, *RATES, *ACCELERATIONS],
                          np.column_stack([t, poses, rates, accelerations]))
    assert_common(got, ["trajectory", "--input", "-", "--stroke", "150,170"], stdin_text)
    # The summary: 5 quantities by 6 actuators, and the run.
    summary = got.summary
    assert_fields(summary, SUMMARY_SPEC, 31)
    assert summary.quantity[-1] == "all"
    assert_represented(summary.columns(), {name: getattr(summary, name) for name in SUMMARY_SPEC})
    if kind == "none":
        # No row violates anything. (The command writes no summary of no rows.)
        assert not summary.violating_rows.any()
        # Without the exact rates the derivatives need 3 or more rows.
        with pytest.raises(ValueError, match="^tmbs.trajectory: 0 rows: rates and acc"):
            tmbs.trajectory(t, poses)
        return
    assert_common(summary, ["trajectory", "--input", "-", "--stroke", "150,170", "--summary"],
                  stdin_text)


SHEET_TEXTS = ("dof", "unit", "min_limit", "max_limit", "speed_unit", "speed_limit",
               "force_unit", "force_min_limit", "force_max_limit", "status")
SHEET_NUMBERS = ("min", "max", "speed", "force_min", "force_max", "force_min_no_weight",
                 "force_max_no_weight")
SLICES_SPEC = {"plane": ((), "U"), "level": ((), "f"), "size": ((), "f"),
               "size_error": ((), "f"), "size_unit": ((), "U"), "min_cond_S": ((), "f"),
               "min_cond_X": ((), "f"), "min_cond_Y": ((), "f"), "min_cond_Z": ((), "f"),
               "samples": ((), "i"), "status": ((), "U")}


@pytest.mark.parametrize("cli", [["--stroke", "130,190"],
                                 ["--stroke", "130,190", "--max-speed", "10", "--force",
                                  "-50000,50000"]])
def test_workspace(cli):
    got = tmbs.workspace(**options(cli))
    # Seven rows always: EUx .. Z and the payload.
    assert_fields(got, {**{name: ((), "U") for name in SHEET_TEXTS},
                        **{name: ((), "f") for name in SHEET_NUMBERS}}, 7)
    assert list(got.dof) == [*POSE, "payload"] and got.slices is None
    table = got.columns()
    # The command's rows: the payload's only with force limits.
    count = len(table["dof"])
    assert count == (7 if "--force" in cli else 6)
    expected = {name: getattr(got, name)[:count] for name in SHEET_TEXTS + SHEET_NUMBERS}
    # The command writes a unit only beside a number; the field names it on every row of a
    # degree of freedom.
    for name, numbers in (("speed_unit", got.speed), ("force_unit", got.force_max)):
        expected[name] = np.where(np.isnan(numbers), "", getattr(got, name))[:count]
    assert list(got.speed_unit[:6]) == ["rad/s"] * 3 + ["in/s"] * 3
    assert list(got.force_unit) == ["in lb"] * 3 + ["lb"] * 4
    assert_represented(table, expected)
    assert_common(got, ["workspace", *cli])


def test_workspace_slices():
    cli = ["--stroke", "130,190", "--slices", "--levels", "0,10", "--rays", "16", "--grid",
           "5", "--cells", "4"]
    got = tmbs.workspace(stroke=(130, 190), slices=True, levels=[0, 10], rays=16, grid=5,
                         cells=4)
    slices = got.slices
    # Two X-Y slices, X-Z, Y-Z and the volume.
    assert_fields(slices, SLICES_SPEC, 5)
    assert list(slices.plane) == ["XY", "XY", "XZ", "YZ", "volume"]
    for name in ("boundary", "u", "v", "condition"):
        assert isinstance(getattr(slices, name), list) and len(getattr(slices, name)) == 4
    for k in range(4):
        assert slices.boundary[k].shape == (16, 2) and slices.boundary[k].dtype == np.float64
        assert slices.u[k].shape == slices.v[k].shape == (5,)
        assert slices.condition[k].shape == (5, 5)
    assert_represented(slices.columns(), {name: getattr(slices, name) for name in SLICES_SPEC})
    assert_common(slices, ["workspace", *cli])
    sheet_names, sheet_rows, _ = cli_table(["workspace", "--stroke", "130,190"])
    assert_columns_match(got.columns(), sheet_rows, sheet_names)
