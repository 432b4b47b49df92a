"""Shared helpers of the tmbs Python tests: the tmbs executable run as a user runs it."""

import csv
import io
import os
import subprocess

import numpy as np
import pytest

EXECUTABLE = os.environ.get("TMBS_EXECUTABLE", "tmbs")
SOURCE_DIR = os.environ.get("TMBS_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def run_cli(args, stdin_text=None):
    """Runs tmbs with args; returns (rows as dicts keyed by bare column names, exit status)."""
    completed = subprocess.run([EXECUTABLE, *args, "--format", "csv"], input=stdin_text,
                               capture_output=True, text=True, check=False)
    reader = csv.reader(io.StringIO(completed.stdout))
    header = next(reader, None)
    if header is None:
        return [], completed.returncode
    names = [name.split(" [")[0] for name in header]
    return [dict(zip(names, row)) for row in reader], completed.returncode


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
