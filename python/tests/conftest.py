"""Shared helpers of the tmbs Python tests: the tmbs executable run as a user runs it."""

import csv
import io
import os
import subprocess

import numpy as np
import pytest

EXECUTABLE = os.environ.get("TMBS_EXECUTABLE", "tmbs")
SOURCE_DIR = os.environ.get("TMBS_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def cli_table(args, stdin_text=None):
    """Runs tmbs with args; returns (bare column names, rows as dicts keyed by them, exit
    status). The names come from the header, so a table without rows has them too."""
    completed = subprocess.run([EXECUTABLE, *args, "--format", "csv"], input=stdin_text,
                               capture_output=True, text=True, check=False)
    reader = csv.reader(io.StringIO(completed.stdout))
    header = next(reader, None)
    if header is None:
        return [], [], completed.returncode
    names = [name.split(" [")[0] for name in header]
    return names, [dict(zip(names, row)) for row in reader], completed.returncode


def run_cli(args, stdin_text=None):
    """Runs tmbs with args; returns (rows as dicts keyed by bare column names, exit status)."""
    _, rows, status = cli_table(args, stdin_text)
    return rows, status


def assert_columns_match(got, rows, names=None, skip=()):
    """A result's columns() `got` is the command's CSV `rows`: the same column names in the
    same order (`names`, the header, when given; else the first row's), numbers bit for bit
    (CSV carries shortest round-trip numbers, so float() of a field is the exact double; an
    empty field is NaN), words as lists of str, true/false as bools, counts as int64."""
    if names is None:
        assert rows, "the command wrote no rows"
        names = list(rows[0])
    assert [name for name in got if name not in skip] == [n for n in names if n not in skip]
    for name in names:
        if name in skip:
            continue
        fields = [row[name] for row in rows]
        value = got[name]
        if isinstance(value, list):
            assert all(isinstance(item, str) for item in value), name
            assert value == fields, name
            continue
        assert isinstance(value, np.ndarray) and value.shape == (len(rows),), name
        if value.dtype == np.bool_:
            assert list(value) == [field == "true" for field in fields], name
        elif value.dtype == np.int64:
            assert list(value) == [int(field) for field in fields], name
        else:
            assert value.dtype == np.float64, name
            numbers = [float(field) if field != "" else float("nan") for field in fields]
            np.testing.assert_array_equal(value, numbers, err_msg=name)


def csv_text(columns, rows):
    """CSV text with a header; numbers in repr form (shortest round trip, exact)."""
    lines = [",".join(columns)]
    lines += [",".join(repr(float(v)) for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def column(rows, names):
    """The columns `names` of CLI rows as a float64 array (N, len(names)); nan as written."""
    return np.array([[float(row[name]) for name in names] for row in rows], dtype=np.float64)


POSE = ["EUx", "EUy", "EUz", "X", "Y", "Z"]
LENGTHS = [f"L{i}" for i in range(1, 7)]


@pytest.fixture
def random_poses():
    """Poses of the TMBS's working range (angles to 0.5/0.5/0.8 rad, offsets to 30 in), seeded."""
    rng = np.random.default_rng(19900601)
    n = 200
    scale = np.array([0.5, 0.5, 0.8, 30.0, 30.0, 30.0])
    return rng.uniform(-1.0, 1.0, size=(n, 6)) * scale
