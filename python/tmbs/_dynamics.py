"""tmbs.simulate and tmbs.servo: the report's dynamics run and the closed loop of `tmbs simulate`
and `tmbs servo`, with their results."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any, Optional, Tuple

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import ArrayLike, Pair
from ._core import Platform
from ._table import (ACCELERATIONS, POSE, RATES, FloatArray, Result, StrArray, numbered, stack,
                     strings, text_column)

# The fields of a run's table and the columns each stacks, in the command's order.
_RUN_FIELDS: dict[str, Tuple[str, ...]] = {
    "L": numbered("L"), "DL": numbered("DL"), "LD": numbered("LD"), "pose": POSE,
    "euler_rates": ("EUxD", "EUyD", "EUzD"), "rates": RATES, "accelerations": ACCELERATIONS,
    "omega_base": ("WXB", "WYB", "WZB"), "omega_dot_base": ("WDXB", "WDYB", "WDZB"),
    "euler_parameters": ("E0", "E1", "E2", "E3"),
    "quaternion": ("QUAT0", "QUAT1", "QUAT2", "QUAT3")}
_SERVO_FIELDS: dict[str, Tuple[str, ...]] = {
    "CMD_L": numbered("CMD_L"), "ERR": numbered("ERR"), "Q": numbered("Q")}
_D_COLUMNS = tuple(f"D{i}{j}" for i in range(1, 7) for j in range(1, 7))
_RUN_LEVEL = ("status", "stop_time")


def _run_fields(table: Mapping[str, Any], fields: Mapping[str, Tuple[str, ...]]) -> dict[str, Any]:
    return {name: stack(table, names).reshape(-1, len(names)) for name, names in fields.items()}


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Simulation(Result):
    """The reports of a dynamics run (tmbs.simulate; the table of `tmbs simulate`), one row
    each communication interval, up to the run's end or its stop.

    Attributes
    ----------
    T : ndarray, (N,)
        Time [s].
    L, DL, LD : ndarray, (N, 6)
        Actuator lengths [in], L - DNEUTRAL [in], rates of extension [in/s].
    pose : ndarray, (N, 6)
        EUx, EUy, EUz [rad], X, Y, Z [in].
    euler_rates : ndarray, (N, 3)
        EUxD, EUyD, EUzD [rad/s].
    rates : ndarray, (N, 6)
        WX, WY, WZ [rad/s] (platform frame), VX, VY, VZ [in/s] (base frame).
    accelerations : ndarray, (N, 6)
        WDX, WDY, WDZ [rad/s^2] (platform frame), AX, AY, AZ [in/s^2] (base frame).
    omega_base, omega_dot_base : ndarray, (N, 3)
        The angular velocity [rad/s] and acceleration [rad/s^2] in the base frame.
    euler_parameters, quaternion : ndarray, (N, 4)
        E0..E3 (the report's), QUAT0..QUAT3 (scalar first).
    D : ndarray, (N, 6, 6), or None
        The D matrix at each report (d_matrix=True), NaN where it is missing.
    D_status : ndarray of str, (N,), or None
        "ok", or why D is missing (d_matrix=True).
    outcome : str
        "ok", or why the run stopped (the reports before it are the rows).
    stop_time : float
        The time the run ended or stopped [s].

    Angles, angular rates and accelerations in deg, deg/s and deg/s^2 with degrees=True.
    """

    T: FloatArray
    L: FloatArray
    DL: FloatArray
    LD: FloatArray
    pose: FloatArray
    euler_rates: FloatArray
    rates: FloatArray
    accelerations: FloatArray
    omega_base: FloatArray
    omega_dot_base: FloatArray
    euler_parameters: FloatArray
    quaternion: FloatArray
    D: Optional[FloatArray]
    D_status: Optional[StrArray]  # noqa: N815
    outcome: str
    stop_time: float


def _simulation_fields(answer: Mapping[str, Any]) -> dict[str, Any]:
    table = {name: answer[name] for name in answer if name not in _RUN_LEVEL}
    if "D_STATUS" in table:
        table["D_STATUS"] = text_column(table["D_STATUS"])
    fields = _run_fields(table, _RUN_FIELDS)
    fields["T"] = np.asarray(table["T"], dtype=np.float64)
    fields["D"] = (stack(table, _D_COLUMNS).reshape(-1, 6, 6) if "D11" in table else None)
    fields["D_status"] = strings(table["D_STATUS"]) if "D_STATUS" in table else None
    fields["outcome"] = answer["status"]
    fields["stop_time"] = float(answer["stop_time"])
    fields["_columns"] = table
    return fields


_INTEGRATORS = ("dopri5", "rk4")


def simulate(*, forces: Optional[ArrayLike] = None, end_time: float = 5.0,
             interval: float = 0.05, pose: Optional[ArrayLike] = None,
             rates: Optional[ArrayLike] = None, gyroscopic: bool = True,
             integrator: str = "dopri5", step: float = 1e-3, rtol: float = 1e-10,
             atol: float = 1e-10, max_euy: float = 89.9, stroke: Optional[Pair] = None,
             d_matrix: bool = False, platform: Optional[Platform] = None,
             degrees: bool = False) -> Simulation:
    """The report's dynamics run (section 5.9), as `tmbs simulate`: constant actuator forces
    on the free platform.

    Parameters
    ----------
    forces : array_like (6,), optional
        Q1..Q6 [lb] (default: the report's).
    end_time, interval : float
        The run's end [s] and the communication interval [s].
    pose : array_like (6,), optional
        The initial pose EUx, EUy, EUz [rad], X, Y, Z [in] (default: neutral).
    rates : array_like (6,), optional
        The initial WX, WY, WZ [rad/s] (platform frame), VX, VY, VZ [in/s] (base frame).
    gyroscopic : bool
        Keep w x (I w) (Eq 78); False drops it (Eq 79).
    integrator : {"dopri5", "rk4"}
        Adaptive Dormand-Prince with rtol, atol, or fixed-step RK4 with its largest step [s].
    step, rtol, atol : float
        The integrator's settings.
    max_euy : float
        Stop where |EUy| reaches it [deg] (the Euler angles' singularity at 90 deg).
    stroke : (float, float) or str, optional
        Stop where a length leaves (MIN, MAX) [in].
    d_matrix : bool
        The D matrix at each report (D, D_status).
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS).
    degrees : bool
        The pose's angles and the rates' WX, WY, WZ given, and the angles and angular rates
        returned, in deg, deg/s and deg/s^2.

    Returns
    -------
    Simulation
    """
    name = "simulate"
    answer = _core.simulate(
        forces=None if forces is None else check.one_row6(forces, name, "forces"),
        end_time=check.number(end_time, name, "end_time"),
        interval=check.number(interval, name, "interval"),
        pose=None if pose is None else check.one_row6(pose, name, "pose"),
        rates=None if rates is None else check.one_row6(rates, name, "rates"),
        gyroscopic=check.boolean(gyroscopic, name, "gyroscopic"),
        integrator=check.choice(integrator, name, "integrator", _INTEGRATORS),
        step=check.number(step, name, "step"), rtol=check.number(rtol, name, "rtol"),
        atol=check.number(atol, name, "atol"), max_euy=check.number(max_euy, name, "max_euy"),
        stroke=check.pair(stroke, name, "stroke"),
        d_matrix=check.boolean(d_matrix, name, "d_matrix"),
        platform=check.platform(platform, name), degrees=check.boolean(degrees, name, "degrees"))
    return Simulation(**_simulation_fields(answer))
