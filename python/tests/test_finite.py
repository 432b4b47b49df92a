"""One finiteness rule in the Python module as on the command line: a row is ok only when its
numbers are finite, overflowing options are refused with the quantity named, and options that
shape nothing (the slices' without slices) are refused."""

import numpy as np
import pytest

import tmbs
from conftest import POSE, csv_text, run_cli

RATES = ["WX", "WY", "WZ", "VX", "VY", "VZ"]


@pytest.mark.parametrize("column,value", [(0, 1e160), (1, 1e200), (5, 1e305), (3, -1e160)])
def test_trajectory_overflowing_exact_rates_fail_their_row(column, value):
    # Breaks when an exact rate whose square overflows leaves the row "ok" with NaN or
    # infinite accelerations, forces or powers (it gave "LDD1": null, "status": "ok").
    t = np.arange(5) * 0.01
    poses = np.zeros((5, 6))
    poses[:, 5] = np.linspace(0, 0.4, 5)
    rates = np.zeros((5, 6))
    rates[2, column] = value
    got = tmbs.trajectory(t, poses, rates)
    # No limits given: the computed rows are unchecked, the overflowing one failed.
    assert list(got.status[:2]) == ["unchecked", "unchecked"]
    assert got.status[2] not in ("ok", "unchecked")
    assert "not a finite number" in got.status[2]
    # The row's overflowed numbers are NaN (no infinity is written), at least one of them.
    values = np.concatenate([got.LD[2], got.LDD[2], got.Q[2], got.P[2]])
    assert not np.isinf(values).any()
    assert np.isnan(values).any()
    rows, status = run_cli(["trajectory", "--input", "-"],
                           csv_text(["T", *POSE, *RATES], np.column_stack([t, poses, rates])))
    assert status == 1
    assert rows[2]["status"] == got.status[2] == got.columns()["status"][2]


@pytest.mark.parametrize("options", [{"force": (-1e308, 1e308)},
                                     {"max_speed": 10, "pose": [0, 0, 0, 1e200, 0, 0]}])
def test_workspace_overflowing_options_are_refused(options):
    # Breaks when the data sheet gives inf speeds, forces or payload as numbers. The message
    # names the setting that overflows.
    named = "force=" if "force" in options else "max_speed="
    with pytest.raises(ValueError, match=f"not finite numbers .*{named}"):
        tmbs.workspace(**options)


@pytest.mark.parametrize("name", ["rays", "grid", "cells", "levels"])
def test_workspace_slice_options_need_slices(name):
    # Breaks when rays, grid, cells or levels are ignored without slices=True.
    value = [0.0] if name == "levels" else 16
    with pytest.raises(ValueError, match="give slices=True too"):
        tmbs.workspace(stroke=(130, 190), **{name: value})
