"""tmbs.trajectory and tmbs.workspace: a motion checked against the actuator limits, and the
data sheet, as `tmbs trajectory` and `tmbs workspace`, with their results."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any, Optional

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import ArrayLike, Pair
from ._core import Platform
from ._table import (ACCELERATIONS, POSE, RATES, FloatArray, IntArray, Result, StrArray,
                     numbered, stack, strings, text_column)

_TRAJECTORY_FIELDS = {"pose": POSE, "L": numbered("L"), "CMD": numbered("CMD"),
                      "LD": numbered("LD"), "LDD": numbered("LDD"), "Q": numbered("Q"),
                      "P": numbered("P")}


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class TrajectorySummary(Result):
    """Each quantity's extremes and limits along a motion (the table of `tmbs trajectory
    --summary`), one row per quantity and actuator; the last row, quantity "all", is the run.

    Attributes
    ----------
    quantity : ndarray of str, (K,)
        "L", "LD", "LDD", "Q", "P" or "all".
    actuator : ndarray of int64, (K,)
        1..6 (0 on the row "all").
    unit : ndarray of str, (K,)
    min, T_min, max, T_max : ndarray, (K,)
        The extremes and their times [s].
    limit_min, limit_max : ndarray, (K,)
        The limits (NaN where none was given).
    violating_rows : ndarray of int64, (K,)
    T_first_violation : ndarray, (K,)
        [s]; NaN where no row violates.
    share_within : ndarray, (K,)
        The share of the rows within the limits (NaN where no limit was given).
    checked : ndarray of str, (K,)
        The limits checked on the quantity, or "none".
    """

    quantity: StrArray
    actuator: IntArray
    unit: StrArray
    min: FloatArray
    T_min: FloatArray
    max: FloatArray
    T_max: FloatArray
    limit_min: FloatArray
    limit_max: FloatArray
    violating_rows: IntArray
    T_first_violation: FloatArray
    share_within: FloatArray
    checked: StrArray


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Trajectory(Result):
    """A motion's actuator lengths, rates, accelerations, forces and powers, each row checked
    against the limits given (tmbs.trajectory; the table of `tmbs trajectory`).

    Attributes
    ----------
    T : ndarray, (N,)
        [s].
    pose : ndarray, (N, 6)
        EUx, EUy, EUz [rad], X, Y, Z [in].
    L, CMD : ndarray, (N, 6)
        Lengths and L - DNEUTRAL [in].
    LD, LDD : ndarray, (N, 6)
        Rates [in/s] and accelerations [in/s^2] of extension.
    Q : ndarray, (N, 6)
        Actuator forces [lb] (Newton-Euler, Eq 77-79, through the wrench map).
    P : ndarray, (N, 6)
        Powers Q LD [in lb/s].
    status : ndarray of str, (N,)
        "ok" within the limits given, "unchecked" when no limit was given, the limits violated
        (e.g. "L6<min_length; Q2>max_force"), or why the row has no forces.
    summary : TrajectorySummary
    """

    T: FloatArray
    pose: FloatArray
    L: FloatArray
    CMD: FloatArray
    LD: FloatArray
    LDD: FloatArray
    Q: FloatArray
    P: FloatArray
    status: StrArray
    summary: TrajectorySummary


def _summary(table: Mapping[str, Any]) -> TrajectorySummary:
    fields: dict[str, Any] = {}
    for field in dataclasses.fields(TrajectorySummary):
        if field.name.startswith("_"):
            continue
        value = table[field.name]
        fields[field.name] = strings(value) if isinstance(value, list) else np.asarray(value)
    return TrajectorySummary(dict(table), **fields)


def trajectory(T: ArrayLike, poses: ArrayLike,
               rates: Optional[ArrayLike] = None,
               accelerations: Optional[ArrayLike] = None,
               platform: Optional[Platform] = None, *,
               stroke: Optional[Pair] = None, max_speed: Optional[float] = None,
               max_acceleration: Optional[float] = None, force: Optional[Pair] = None,
               smooth: int = 0, from_poses: bool = False, gyroscopic: bool = True,
               degrees: bool = False) -> Trajectory:
    """Actuator lengths, rates, accelerations, forces and powers along a motion, each row
    checked against the actuator limits, as `tmbs trajectory` (the inverse problem of the
    report's dynamics, section 5.9).

    Parameters
    ----------
    T : array_like, (N,)
        Sample times [s], strictly increasing (not necessarily uniform).
    poses : array_like, (N, 6)
        EUx, EUy, EUz [rad], X, Y, Z [in].
    rates : array_like, (N, 6), optional
        Exact WX, WY, WZ [rad/s] (platform frame), VX, VY, VZ [in/s] (base frame); absent: from
        the poses (a polynomial through 5 samples, O(h^4)).
    accelerations : array_like, (N, 6), optional
        Exact WDX, WDY, WDZ [rad/s^2], AX, AY, AZ [in/s^2]; absent: from the poses (O(h^3)).
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS); its [limits] apply under the options.
    stroke, force : (float, float) or str, optional
        (MIN, MAX) actuator lengths [in] and forces [lb] (or the text "130,190").
    max_speed, max_acceleration : float, optional
        The largest |LD| [in/s] and |LDD| [in/s^2].
    smooth : int
        N: a cubic fitted to the 2N+1 samples around each row (measured, noisy poses); 0: off.
    from_poses : bool
        Derive the rates and accelerations from the poses even where given.
    gyroscopic : bool
        False drops w x (I w) (Eq 79 instead of Eq 78).
    degrees : bool
        EUx..EUz [deg], WX..WZ [deg/s], WDX..WDZ [deg/s^2], in and out.

    Returns
    -------
    Trajectory
    """
    name = "trajectory"
    answer = _core.trajectory(
        check.times(T, name),
        check.finite_rows(poses, name, "poses", POSE),
        check.optional_finite_rows(rates, name, "rates", RATES),
        check.optional_finite_rows(accelerations, name, "accelerations", ACCELERATIONS),
        check.platform(platform, name), stroke=check.pair(stroke, name, "stroke"),
        max_speed=check.optional_number(max_speed, name, "max_speed"),
        max_acceleration=check.optional_number(max_acceleration, name, "max_acceleration"),
        force=check.pair(force, name, "force"), smooth=check.integer(smooth, name, "smooth"),
        from_poses=check.boolean(from_poses, name, "from_poses"),
        gyroscopic=check.boolean(gyroscopic, name, "gyroscopic"),
        degrees=check.boolean(degrees, name, "degrees"))
    table = {key: value for key, value in answer.items() if key != "summary"}
    table["status"] = text_column(table["status"])
    fields = {key: stack(table, names).reshape(-1, 6) for key, names in _TRAJECTORY_FIELDS.items()}
    return Trajectory(table, np.asarray(table["T"], dtype=np.float64), status=strings(
        table["status"]), summary=_summary(answer["summary"]), **fields)
