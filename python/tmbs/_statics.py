"""tmbs.wrench, tmbs.rates, tmbs.jacobian and tmbs.hold: the statics and rates of `tmbs wrench`,
`tmbs rates`, `tmbs jacobian` and `tmbs hold`, with their results."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any, Optional, Union

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import ArrayLike
from ._core import Platform
from ._table import (POSE, RATES, AnyArray, FloatArray, Result, StrArray, numbered, text_column,
                     texts)


def _rows(array: AnyArray, width: int) -> AnyArray:
    return np.asarray(array, dtype=np.float64).reshape(-1, width)


def _named(names: Sequence[str], array: AnyArray) -> dict[str, Any]:
    """Columns named `names` from an array whose last axes hold len(names) numbers a row."""
    rows = _rows(array, len(names))
    return {name: rows[:, j] for j, name in enumerate(names)}


def _none_for_no_poses(poses: AnyArray, second: AnyArray) -> AnyArray:
    """The second argument's rows for no poses: none. (The core pairs a single row with every
    pose, and for no poses computes one row at a pose that is not there.)"""
    if poses.ndim == 2 and poses.shape[0] == 0 and _rows(second, 6).shape[0] == 1:
        return np.zeros((0, 6))
    return second


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Wrench(Result):
    """Net force and torque from actuator forces (tmbs.wrench; report Eq 11-15).

    Attributes
    ----------
    force : ndarray, (N, 3)
        FX, FY, FZ [lb], base frame (weight=True: less mass_dynamics * gravity in FZ).
    torque : ndarray, (N, 3)
        TX, TY, TZ [in lb], platform frame.
    angular_acceleration : ndarray, (N, 3)
        T / I [rad/s^2] (deg/s^2 with degrees=True).
    status : ndarray of str, (N,)
        "ok", or why the row has no numbers.
    """

    force: FloatArray
    torque: FloatArray
    angular_acceleration: FloatArray
    status: Union[StrArray, str]


def wrench(poses: ArrayLike, forces: ArrayLike,
           platform: Optional[Platform] = None, *, weight: bool = False,
           degrees: bool = False) -> Wrench:
    """Net force and torque on the platform from the actuator forces, as `tmbs wrench`.

    Parameters
    ----------
    poses : array_like, (N, 6) or (6,)
        EUx, EUy, EUz [rad], X, Y, Z [in].
    forces : array_like, (N, 6) or (6,)
        Q1..Q6 [lb] (positive pushes), one row for every pose or one per pose.
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS).
    weight : bool
        Subtract the platform's weight, mass_dynamics * gravity, from FZ (Eq 12).
    degrees : bool
        The poses' angles in degrees, angular_acceleration in deg/s^2.

    Returns
    -------
    Wrench
    """
    given = check.rows6(poses, "wrench", "poses")
    q = _none_for_no_poses(given, check.rows6(forces, "wrench", "forces"))
    answer = _core.wrench(given, q, check.platform(platform, "wrench"),
                          check.boolean(weight, "wrench", "weight"),
                          degrees=check.boolean(degrees, "wrench", "degrees"))
    # The rows computed: one per pose (a single row of forces serves every pose, none too).
    count = _rows(answer["force"], 3).shape[0]
    table = _named(POSE, np.broadcast_to(_rows(given, 6), (count, 6)))
    table.update(_named(numbered("Q"), np.broadcast_to(_rows(q, 6), (count, 6))))
    table.update(_named(("FX", "FY", "FZ"), answer["force"]))
    table.update(_named(("TX", "TY", "TZ"), answer["torque"]))
    table.update(_named(("ANGACX", "ANGACY", "ANGACZ"), answer["angular_acceleration"]))
    table["status"] = text_column(answer["status"])
    return Wrench(table, answer["force"], answer["torque"], answer["angular_acceleration"],
                  texts(answer["status"]))


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Rates(Result):
    """Actuator rates from platform rates (tmbs.rates; report Eq 16-20).

    Attributes
    ----------
    swivel_velocity : ndarray, (N, 6, 3)
        SV1..SV6 [in/s], the velocities of the platform joints, base frame.
    LD : ndarray, (N, 6)
        LD1..LD6 [in/s], the actuators' rates of extension.
    status : ndarray of str, (N,)
        "ok", or why the row has no numbers.
    """

    swivel_velocity: FloatArray
    LD: FloatArray  # noqa: N815 (the command's column name)
    status: Union[StrArray, str]


def rates(poses: ArrayLike, rates: ArrayLike,
          platform: Optional[Platform] = None, *, degrees: bool = False) -> Rates:
    """Actuator rates LD1..LD6 from the platform's rates, as `tmbs rates`.

    Parameters
    ----------
    poses : array_like, (N, 6) or (6,)
        EUx, EUy, EUz [rad], X, Y, Z [in].
    rates : array_like, (N, 6) or (6,)
        WX, WY, WZ [rad/s] (platform frame), VX, VY, VZ [in/s] (base frame).
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS).
    degrees : bool
        The poses' angles in degrees and WX, WY, WZ in deg/s.

    Returns
    -------
    Rates
    """
    given = check.rows6(poses, "rates", "poses")
    velocity = _none_for_no_poses(given, check.rows6(rates, "rates", "rates"))
    answer = _core.rates(given, velocity, check.platform(platform, "rates"),
                         degrees=check.boolean(degrees, "rates", "degrees"))
    # The rows computed: one per pose (a single row of rates serves every pose, none too).
    count = _rows(answer["length_rate"], 6).shape[0]
    table = _named(POSE, np.broadcast_to(_rows(given, 6), (count, 6)))
    table.update(_named(RATES, np.broadcast_to(_rows(velocity, 6), (count, 6))))
    swivel = [f"SV{i}{axis}" for i in range(1, 7) for axis in "XYZ"]
    table.update(_named(swivel, answer["swivel_velocity"]))
    table.update(_named(numbered("LD"), answer["length_rate"]))
    table["status"] = text_column(answer["status"])
    return Rates(table, answer["swivel_velocity"], answer["length_rate"],
                 texts(answer["status"]))


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Jacobian(Result):
    """S, S^-1 and D at poses (tmbs.jacobian; report Eq 21-43). (N, 6, 6) for N poses, (6, 6)
    for one.

    Attributes
    ----------
    S : ndarray, (N, 6, 6)
        LD = S (WX, WY, WZ [rad/s], VX, VY, VZ [in/s]); per radian with degrees=True too.
    S_inv : ndarray, (N, 6, 6)
        S^-1; NaN where S is singular.
    D : ndarray, (N, 6, 6)
        The D matrix [lb s^2/in] (with the platform's mass_dynamics); NaN where S is singular.
    cond_S : ndarray, (N,)
        The 2-norm condition number of S.
    D_eigenvalues : ndarray, (N, 6)
        D's eigenvalues, ascending.
    D_mass : ndarray, (N,)
        The mass of D [lb s^2/in].
    status : ndarray of str, (N,)
        "ok", or why S, S^-1 or D are missing.
    """

    S: FloatArray
    S_inv: FloatArray  # noqa: N815
    D: FloatArray
    cond_S: Union[FloatArray, float]  # noqa: N815
    D_eigenvalues: FloatArray  # noqa: N815
    D_mass: Union[FloatArray, float]  # noqa: N815
    status: Union[StrArray, str]


def jacobian(pose: ArrayLike, platform: Optional[Platform] = None, *,
             degrees: bool = False) -> Jacobian:
    """S, S^-1 and D at poses, as `tmbs jacobian` (D with mass_dynamics, as the dynamics use
    it; the menu's option 4 uses mass_menu).

    Parameters
    ----------
    pose : array_like, (6,) or (N, 6)
        EUx, EUy, EUz [rad], X, Y, Z [in].
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS).
    degrees : bool
        The poses' angles in degrees (S, S^-1 and D stay per radian).

    Returns
    -------
    Jacobian
    """
    given = check.rows6(pose, "jacobian", "pose")
    answer = _core.jacobian(given, check.platform(platform, "jacobian"),
                            degrees=check.boolean(degrees, "jacobian", "degrees"))
    table = _named(POSE, given)
    for name, prefix in (("S", "S"), ("S_inv", "Sinv"), ("D", "D")):
        table.update(_named([f"{prefix}{i}{j}" for i in range(1, 7) for j in range(1, 7)],
                            answer[name]))
    table["cond_S"] = np.atleast_1d(answer["cond_S"])
    table.update(_named(numbered("DE"), answer["D_eigenvalues"]))
    # The core gives the platform's mass once; the command writes it on every row.
    mass = float(answer["D_mass"])
    d_mass: Union[FloatArray, float] = mass if given.ndim == 1 else np.full(given.shape[0], mass)
    table["D_mass"] = np.atleast_1d(d_mass)
    table["status"] = text_column(answer["status"])
    return Jacobian(table, answer["S"], answer["S_inv"], answer["D"], answer["cond_S"],
                    answer["D_eigenvalues"], d_mass, texts(answer["status"]))


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Hold(Result):
    """The actuator forces that hold the platform at rest at a pose (tmbs.hold; Eq 12-15).

    Attributes
    ----------
    Q : ndarray, (6,)
        Q1..Q6 [lb] (positive pushes).
    L : ndarray, (6,)
        L1..L6 [in].
    DL : ndarray, (6,)
        L - DNEUTRAL [in].
    status : str
        "ok", or why the actuators cannot hold the platform there.
    """

    Q: FloatArray
    L: FloatArray
    DL: FloatArray
    status: str


def hold(pose: Optional[ArrayLike] = None, platform: Optional[Platform] = None, *,
         degrees: bool = False) -> Hold:
    """The six forces that hold the platform at rest at a pose, as `tmbs hold`.

    Parameters
    ----------
    pose : array_like, (6,), optional
        EUx, EUy, EUz [rad], X, Y, Z [in] (default: neutral).
    platform : tmbs.Platform, optional
        The motion base (mass_dynamics, gravity; default: the report's TMBS).
    degrees : bool
        The pose's angles in degrees.

    Returns
    -------
    Hold
    """
    given = None if pose is None else check.pose6(pose, "hold", "pose")
    answer = _core.hold(given, check.platform(platform, "hold"),
                        degrees=check.boolean(degrees, "hold", "degrees"))
    table = _named(numbered("Q"), answer["Q"])
    table.update(_named(numbered("L"), answer["L"]))
    table.update(_named(numbered("DL"), answer["DL"]))
    return Hold(table, answer["Q"], answer["L"], answer["DL"], answer["status"])
