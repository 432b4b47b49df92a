"""tmbs.replay: the drive that makes the closed loop reproduce a target motion, as
`tmbs replay`, with its result."""

from __future__ import annotations

import dataclasses
from typing import Any, Optional

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import Pair
from ._core import Platform
from ._servo import _LOOP_DOC, _loop
from ._table import (POSE, BoolArray, FloatArray, IntArray, Result, StrArray, columns_of, stack,
                     strings)


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Replay(Result):
    """A replay (tmbs.replay; the table of `tmbs replay` is the iterations').

    Attributes
    ----------
    iteration : ndarray of int, (M,)
        0: the target itself as the command, 1: the first drive (the inverse response of the
        target), then the corrections.
    rms, peak : ndarray, (M, 6)
        The RMS and the largest |target - response| per degree of freedom [rad or in; deg with
        degrees=True]; NaN for an iteration whose run did not reach the target's end.
    share : ndarray, (M, 6)
        rms over the target's RMS (or a tenth of the largest, angles as arcs at the joint
        radius).
    worst : ndarray, (M,)
        The largest share of each iteration.
    kept : ndarray of bool, (M,)
        The iteration whose drive is kept.
    status : ndarray of str, (M,)
        "within tolerance", "above tolerance", or why the run stopped.
    T : ndarray, (N,)
        The target's instants [s].
    drive : ndarray, (N, 6)
        The kept drive, the command for `tmbs servo --command` [rad, in; deg with degrees=True].
    response : ndarray, (N, 6)
        The loop's response to it at the same instants.
    reproduced : bool
        Whether the kept drive's worst share meets the tolerance.
    summary : str
        The outcome in words, as `tmbs replay` says it.
    band : float
        The highest frequency of the identified response [Hz].
    coherence : float
        The lowest coherence of the identified response's diagonal (1: a loop that repeats
        itself period after period).
    drive_limits, response_limits : str
        The limits of the drive and of its response, in words: within them, or the first
        violation, its time, row and limits.
    drive_first_time, response_first_time : float
        The time of the first row outside the limits [s], NaN when none.
    within_limits : bool or None
        Whether the drive and its response are within the limits; None when no limit was given
        (nothing was checked).
    """

    iteration: IntArray
    rms: FloatArray
    peak: FloatArray
    share: FloatArray
    worst: FloatArray
    kept: BoolArray
    status: StrArray
    T: FloatArray  # noqa: N815
    drive: FloatArray
    response: FloatArray
    reproduced: bool
    summary: str
    band: float
    coherence: float
    drive_limits: str
    response_limits: str
    drive_first_time: float
    response_first_time: float
    within_limits: Optional[bool]


def _limits(answer: dict[str, Any]) -> tuple[str, str, float, float, Optional[bool]]:
    words = []
    times = []
    within = True
    checked = False
    for part in ("_drive", "_response"):
        if f"{part}_limits" not in answer:
            words.append("not checked: the run did not reach the target's end")
            times.append(float("nan"))
            within = False
            continue
        words.append(str(answer[f"{part}_limits"]))
        times.append(float(answer[f"{part}_first_time"]))
        checked = checked or bool(answer[f"{part}_checked"])
        within = within and int(answer[f"{part}_first_row"]) < 0
    return words[0], words[1], times[0], times[1], (within if checked else None)


def replay(T: Any, target: Any, *, tolerance: float = 0.02, gain: float = 0.6,
           gain_cap: float = 10.0, iterations: int = 8, band: Optional[float] = None,
           period: float = 12.0, stroke: Optional[Pair] = None,
           max_speed: Optional[float] = None, max_acceleration: Optional[float] = None,
           control: str = "decoupled", feedforward: Optional[str] = None,
           integral: bool = False, frequency: float = 5.0, damping: float = 0.7,
           actuator: str = "ideal", actuator_bandwidth: float = 20.0,
           force: Optional[Pair] = None, rtol: float = 1e-7, atol: float = 1e-7,
           config: Optional[str] = None, platform: Optional[Platform] = None,
           degrees: bool = False, pressure_feedback: Optional[float] = None,
           velocity_feedforward: Optional[float] = None) -> Replay:
    """The drive that makes the closed loop reproduce `target`, as `tmbs replay`: the loop's
    response identified by multisines, the first drive through its regularised inverse, then
    corrections until the tolerance; the drive and its response checked against the limits.

    Parameters
    ----------
    T : array_like, (N,)
        The target's instants [s]: from 0, equally spaced.
    target : array_like, (N, 6)
        The poses to reproduce [rad, in; deg with degrees=True].
    tolerance : float
        The RMS error per degree of freedom as a share of the target's RMS.
    gain : float
        The share of each correction applied, in (0, 1].
    gain_cap : float
        The largest gain of the inverse response (at least 1).
    iterations : int
        Corrections at most after the first drive (0 to 100).
    band : float, optional
        The band identified and corrected [Hz] (default: from the target).
    period : float
        The identification's period [s].
    stroke : (float, float) or str, optional
        Length limits (MIN, MAX) [in] checked on the drive and the response.
    max_speed, max_acceleration : float, optional
        Limits on |LD| [in/s] and |LDD| [in/s^2] checked.
    {loop}
    degrees : bool
        The target given and the drive and response returned in deg.

    Returns
    -------
    Replay
    """
    name = "replay"
    loop = _loop(name, control, feedforward, integral, frequency, damping, actuator,
                 actuator_bandwidth, force, rtol, atol, config, platform, degrees,
                 pressure_feedback, velocity_feedforward)
    answer = _core.replay(
        check.times(T, name), check.finite_rows(target, name, "target", POSE),
        tolerance=check.number(tolerance, name, "tolerance"),
        gain=check.number(gain, name, "gain"), gain_cap=check.number(gain_cap, name, "gain_cap"),
        iterations=check.integer(iterations, name, "iterations"),
        band=0.0 if band is None else check.number(band, name, "band"),
        period=check.number(period, name, "period"), stroke=check.pair(stroke, name, "stroke"),
        max_speed=check.optional_number(max_speed, name, "max_speed"),
        max_acceleration=check.optional_number(max_acceleration, name, "max_acceleration"),
        **loop)
    table = columns_of(answer, [key for key in answer if key.startswith("_")])
    drive_limits, response_limits, drive_time, response_time, within = _limits(answer)
    rows = len(np.asarray(table["iteration"]))
    return Replay(
        table, np.asarray(table["iteration"], dtype=np.int64),
        stack(table, [f"RMS_{dof}" for dof in POSE]).reshape(rows, 6),
        stack(table, [f"PEAK_{dof}" for dof in POSE]).reshape(rows, 6),
        stack(table, [f"SHARE_{dof}" for dof in POSE]).reshape(rows, 6),
        np.asarray(table["worst"], dtype=np.float64), np.asarray(table["kept"], dtype=np.bool_),
        strings(table["status"]), np.asarray(answer["_T"], dtype=np.float64),
        np.asarray(answer["_drive"], dtype=np.float64).reshape(-1, 6),
        np.asarray(answer["_response"], dtype=np.float64).reshape(-1, 6),
        bool(answer["_reproduced"]), str(answer["_summary"]), float(answer["_band"]),
        float(answer["_coherence"]), drive_limits, response_limits, drive_time, response_time,
        within)


replay.__doc__ = (replay.__doc__ or "").replace("{loop}", _LOOP_DOC)
