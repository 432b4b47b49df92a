"""tmbs.lengths, tmbs.forward and tmbs.assemblies: the kinematics of `tmbs lengths`, `tmbs pose`
and `tmbs assemblies`, with their results."""

from __future__ import annotations

import dataclasses
import functools
from typing import Any, Optional, Union

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import ArrayLike, Pair
from ._core import Platform
from ._table import (POSE, AnyArray, BoolArray, FloatArray, IntArray, Result, StrArray, numbered,
                     strings, text_column, texts)

LENGTHS = numbered("L")
_DEFAULT_DNEUTRAL = _core.Platform.default().dneutral  # the report's TMBS


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Lengths(Result):
    """Actuator lengths at poses (tmbs.lengths; the table of `tmbs lengths`).

    For an (N, 6) input every per-row field has N rows; for one pose, shape (6,), the row axis
    is left out (L and CMD (6,), within_stroke and status scalars).

    Attributes
    ----------
    L : ndarray, (N, 6)
        Actuator lengths L1..L6 [in] (report Eq 6-9); NaN where the pose is not finite.
    CMD : ndarray, (N, 6)
        Leg commands L - DNEUTRAL [in].
    within_stroke : ndarray of bool, (N,), or None
        Each row's lengths within the length limits (a length on its limit is within them);
        None when no length limit applies: nothing was checked.
    status : ndarray of str, (N,)
        "ok", "the lengths are not finite numbers", or the lengths outside the stroke, e.g.
        "outside the stroke: L6 = 190.2 > max_length 190 in", as the command's status column.
    """

    L: FloatArray
    _poses: AnyArray = dataclasses.field(repr=False)
    _dneutral: float = dataclasses.field(repr=False)
    _checked: Optional[dict[str, Any]] = dataclasses.field(repr=False)

    @functools.cached_property
    def CMD(self) -> FloatArray:  # noqa: N802 (the command's column name)
        return self.L - self._dneutral

    @property
    def within_stroke(self) -> Optional[Union[BoolArray, bool]]:
        if self._checked is None:
            return None
        return self._checked["within_stroke"]  # type: ignore[no-any-return]

    @functools.cached_property
    def status(self) -> Union[StrArray, str]:
        if self._checked is not None:
            given = self._checked["status"]
            return given if isinstance(given, str) else strings(given)
        finite = np.isfinite(self.L).all(axis=-1)
        texts = np.where(finite, "ok", _core.LENGTHS_NOT_FINITE)
        return str(texts) if texts.ndim == 0 else texts

    def columns(self) -> dict[str, Any]:
        rows = np.atleast_2d(np.asarray(self._poses, dtype=np.float64))
        lengths = np.atleast_2d(self.L)
        out: dict[str, Any] = {name: rows[:, j] for j, name in enumerate(POSE)}
        out.update({name: lengths[:, j] for j, name in enumerate(LENGTHS)})
        out.update({f"CMD{j + 1}": lengths[:, j] - self._dneutral for j in range(6)})
        if self._checked is not None:
            out["within_stroke"] = np.atleast_1d(self._checked["within_stroke"])
        out["status"] = list(np.atleast_1d(self.status))
        return out


def lengths(poses: ArrayLike, platform: Optional[Platform] = None, *,
            degrees: bool = False, stroke: Optional[Pair] = None) -> Lengths:
    """Actuator lengths at poses (report Eq 6-9), as `tmbs lengths`.

    Parameters
    ----------
    poses : array_like, (N, 6) or (6,)
        EUx, EUy, EUz [rad] (Euler angles with R = Rz(EUz) Ry(EUy) Rx(EUx)), X, Y, Z [in]
        (offsets of the platform origin from neutral, base frame). float64 arrays of any
        layout are read without a copy; a NaN pose gives NaN lengths.
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS).
    degrees : bool
        EUx, EUy, EUz in degrees (as ``tmbs lengths --degrees``).
    stroke : (float, float) or str, optional
        (MIN, MAX) actuator length limits [in] (or the text "130,190"), over the platform's
        [limits] or [geometry.stroke].

    Returns
    -------
    Lengths
        L, CMD, within_stroke (None when no limit applies), status.

    Examples
    --------
    >>> tmbs.lengths([0.349, 0, 0, 0, 0, 0]).L[:2]
    array([136.6019..., 137.9424...])
    """
    given = check.rows6(poses, "lengths", "poses")
    chosen = check.platform(platform, "lengths")
    degrees = check.boolean(degrees, "lengths", "degrees")
    limits = check.pair(stroke, "lengths", "stroke")
    answer = _core.lengths(given, chosen, degrees=degrees, stroke=limits)
    dneutral = chosen.dneutral if chosen is not None else _DEFAULT_DNEUTRAL
    if isinstance(answer, dict):
        return Lengths._build(_columns={}, L=answer["lengths"], _poses=given,
                              _dneutral=dneutral, _checked=answer)
    return Lengths._build(_columns={}, L=answer, _poses=given, _dneutral=dneutral,
                          _checked=None)


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Poses(Result):
    """Poses from actuator lengths (tmbs.forward; the table of `tmbs pose`).

    Per-row fields have N rows for an (N, 6) input and no row axis for a (6,) input.

    Attributes
    ----------
    pose : ndarray, (N, 6)
        EUx, EUy, EUz [rad] (canonical: EUx, EUz in (-pi, pi], EUy in [-pi/2, pi/2]; deg with
        degrees=True), X, Y, Z [in]; NaN where the row has no pose.
    iterations : ndarray of int64, (N,)
        The updates of every solve of the row.
    residual : ndarray, (N,)
        max |F_i| [in^2] at the pose.
    converged : ndarray of bool, (N,)
        The last update and the next both below the tolerance.
    certified : ndarray of bool, (N,), or None
        Krawczyk's interval test passed (None with certify=False: not checked).
    unique_within : ndarray, (N,), or None
        [in] No other pose has these lengths within this of the pose in X, Y, Z (angles:
        unique_within / r_P [rad], r_P the platform's joint radius); NaN when not certified.
        Not an error bound.
    error_bound : ndarray, (N,), or None
        [in] The exact solution is within this of the returned pose in X, Y, Z (angles:
        / r_P [rad]), rounding included; NaN when not certified.
    start : ndarray of str, (N,)
        "cold" (no warm start tried: the first row, warm=False, or lengths too far from
        the previous row's for one to be proven), "warm" or "restarted" (a warm start tried,
        not proven, solved again from the initial guess).
    branch : ndarray of str, (N,)
        Against the previous row's assembly mode: "kept", "changed", "unproven", or "".
    status : ndarray of str, (N,)
        "ok", or why the row has no pose (the command's status column).
    """

    pose: FloatArray
    iterations: Union[IntArray, int]
    residual: Union[FloatArray, float]
    converged: Union[BoolArray, bool]
    certified: Optional[Union[BoolArray, bool]]
    unique_within: Optional[Union[FloatArray, float]]
    error_bound: Optional[Union[FloatArray, float]]
    _lengths: AnyArray = dataclasses.field(repr=False)

    @functools.cached_property
    def start(self) -> Union[StrArray, str]:
        return texts(self._columns["start"])

    @functools.cached_property
    def branch(self) -> Union[StrArray, str]:
        return texts(self._columns["branch"])

    @functools.cached_property
    def status(self) -> Union[StrArray, str]:
        return texts(self._columns["status"])

    def columns(self) -> dict[str, Any]:
        lengths_in = np.atleast_2d(np.asarray(self._lengths, dtype=np.float64))
        pose = np.atleast_2d(self.pose)
        out: dict[str, Any] = {name: lengths_in[:, j] for j, name in enumerate(LENGTHS)}
        out.update({name: pose[:, j] for j, name in enumerate(POSE)})
        for name in ("iterations", "residual", "converged", "certified", "unique_within",
                     "error_bound"):
            if name in self._columns:
                out[name] = np.atleast_1d(self._columns[name])
        for name in ("start", "branch", "status"):
            out[name] = text_column(self._columns[name])
        return out


_SOLVERS = ("fast", "faithful")


def forward(lengths: ArrayLike, platform: Optional[Platform] = None, *,
            warm: bool = True, tolerance: Union[float, ArrayLike] = 1e-12,
            max_iterations: int = 100, iterations: Optional[int] = None, solver: str = "fast",
            initial_guess: Optional[ArrayLike] = None, certify: bool = True,
            degrees: bool = False, threads: int = 0) -> Poses:
    """Poses from actuator lengths by Newton-Raphson (report Eq 45-76), as `tmbs pose`.

    Parameters
    ----------
    lengths : array_like, (N, 6) or (6,)
        L1..L6 [in], in order (a trajectory, or any rows).
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS).
    warm : bool
        Solve each row first from the previous row's pose and keep that result only when
        Kantorovich's test proves it the solution nearest the previous pose; otherwise, and
        for the first row and a row after a failed one, solve from the initial guess (cold).
        False is ``tmbs pose --cold``.
    tolerance : float or array_like (6,)
        Stop when every update is below it: one number, or six (EUx, EUy, EUz [rad], X, Y,
        VERT [in]).
    max_iterations : int
        The cap on the updates of a solve.
    iterations : int, optional
        Exactly this many updates instead (the menu's mode 1); a row is still ok only when it
        converged.
    solver : {"fast", "faithful"}
        "faithful" is the menu's, update for update (the same pose to 1e-12).
    initial_guess : array_like (6,), optional
        The pose [rad, in] every cold solve starts from (default: zero angles and offsets
        with VERT the mean length).
    certify : bool
        Run Krawczyk's interval test on every pose (about 0.8 us a cold row, 0.3 us a warm
        row of a 1 kHz trajectory); False leaves certified, unique_within and error_bound
        None.
    degrees : bool
        The angles of initial_guess and of the returned pose in degrees (tolerance stays in
        rad).
    threads : int
        Threads for the rows, as ``tmbs pose --threads``: 0 (default) one per core, 1 every
        row after the one before on the calling thread; 0 to 64. Rows too far from the row
        before for a warm start begin chains solved at once; the answers are the same, bit
        for bit, for any number.

    Returns
    -------
    Poses
        pose, iterations, residual, converged, certified, unique_within, error_bound, start,
        branch, status.

    Examples
    --------
    >>> tmbs.forward(tmbs.lengths([0.349, 0, 0, 0, 0, 0]).L).pose  # to 1e-12
    array([0.349, 0., 0., 0., 0., 0.])
    """
    name = "forward"
    given = check.rows6(lengths, name, "lengths")
    epsilon: Union[float, AnyArray]
    if type(tolerance) is float or (isinstance(tolerance, (int, np.floating, np.integer))
                                    and not isinstance(tolerance, (bool, np.bool_))):
        epsilon = check.number(tolerance, name, "tolerance")
    else:
        epsilon = check.real_array(tolerance, name, "tolerance")
    # Real numbers of a row's shape; the core says when it is not one pose or not finite.
    guess = None if initial_guess is None else check.rows6(initial_guess, name, "initial_guess")
    thread_count = check.integer(threads, name, "threads")
    if not 0 <= thread_count <= _core.MAX_ROW_THREADS:
        raise ValueError(f"tmbs.{name}: threads must lie in 0..{_core.MAX_ROW_THREADS}, "
                         f"got {thread_count}")
    answer = _core.forward(
        given, check.platform(platform, name), check.boolean(warm, name, "warm"), epsilon,
        check.integer(max_iterations, name, "max_iterations"),
        check.optional_integer(iterations, name, "iterations"),
        check.choice(solver, name, "solver", _SOLVERS), guess,
        check.boolean(certify, name, "certify"), degrees=check.boolean(degrees, name, "degrees"),
        threads=thread_count)
    return Poses._build(_columns=answer, pose=answer["pose"], iterations=answer["iterations"],
                        residual=answer["residual"], converged=answer["converged"],
                        certified=answer.get("certified"),
                        unique_within=answer.get("unique_within"),
                        error_bound=answer.get("error_bound"), _lengths=given)


_MODE_NUMBERS = ("residual", "cond_S", "unique_within", "error_bound", "distance")
_MODE_FLAGS = ("above_base", "certified", "nearest")
_MODE_COLUMNS = ("mode", "EUx", "EUy", "EUz", "X", "Y", "Z", "residual", "cond_S", "above_base",
                 "certified", "unique_within", "error_bound", "nearest", "path_failures",
                 "status")


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Assemblies(Result):
    """Every real assembly mode of lengths (tmbs.assemblies; the table of `tmbs assemblies`),
    one row per mode, the modes of a length set sorted by distance from neutral. Lengths
    without a real mode give one row with mode 0, a NaN pose and the reason in status.

    Attributes
    ----------
    row : ndarray of int64, (M,)
        The input row (0 for a (6,) input) whose mode this is.
    L : ndarray, (M, 6)
        The lengths L1..L6 [in] of that row.
    mode : ndarray of int64, (M,)
        1..n per length set (0: none).
    pose : ndarray, (M, 6)
        EUx, EUy, EUz [rad, deg with degrees=True] (canonical angles), X, Y, Z [in].
    residual : ndarray, (M,)
        max |L_i - L| [in].
    cond_S : ndarray, (M,)
        The 2-norm condition number of S at the mode.
    above_base : ndarray of bool, (M,)
        HGT + Z > 0.
    certified : ndarray of bool, (M,)
        Krawczyk's test passed.
    unique_within : ndarray, (M,)
        [in] No other mode within it (angles: / r_max [rad]); NaN when not certified.
    error_bound : ndarray, (M,)
        [in] The mode's error at most (angles: / r_max [rad]); NaN when not certified.
    nearest : ndarray of bool, (M,)
        The mode tmbs.forward reaches from its default initial guess.
    distance : ndarray, (M,)
        |(X, Y, Z)| + r_P * rotation angle [in], the sort key.
    path_failures : ndarray of int64, (M,)
        Homotopy path trackings of the length set that failed (a retry may have repaired
        them).
    status : ndarray of str, (M,)
        "ok" when every path was tracked, else the command's message.
    """

    row: IntArray
    L: FloatArray
    mode: IntArray
    pose: FloatArray
    residual: FloatArray
    cond_S: FloatArray  # noqa: N815 (the command's column name)
    above_base: BoolArray
    certified: BoolArray
    unique_within: FloatArray
    error_bound: FloatArray
    nearest: BoolArray
    distance: FloatArray
    path_failures: IntArray
    status: StrArray


def assemblies(lengths: ArrayLike, platform: Optional[Platform] = None, *,
               degrees: bool = False) -> Assemblies:
    """Every real assembly mode of six lengths, as `tmbs assemblies` (a total-degree homotopy,
    each mode polished and certified).

    Parameters
    ----------
    lengths : array_like, (6,) or (N, 6)
        L1..L6 [in].
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS). Its start system (about 0.1 s) is
        computed once per thread and geometry.
    degrees : bool
        The poses' angles in degrees.

    Returns
    -------
    Assemblies
        One row per mode of every length set.
    """
    given = check.rows6(lengths, "assemblies", "lengths")
    answer = _core.assemblies(given, check.platform(platform, "assemblies"),
                              degrees=check.boolean(degrees, "assemblies", "degrees"))
    per_row = [answer] if given.ndim == 1 else answer
    modes = [(k, mode) for k, listing in enumerate(per_row) for mode in listing]
    rows = np.array([k for k, _ in modes], dtype=np.int64)
    length_rows = np.atleast_2d(np.asarray(given, dtype=np.float64))[rows].reshape(-1, 6)
    poses = np.array([mode["pose"] for _, mode in modes], dtype=np.float64).reshape(-1, 6)
    fields: dict[str, Any] = {
        name: np.array([mode[name] for _, mode in modes], dtype=np.float64)
        for name in _MODE_NUMBERS}
    fields.update({name: np.array([mode[name] for _, mode in modes], dtype=np.bool_)
                   for name in _MODE_FLAGS})
    for name in ("mode", "path_failures"):
        fields[name] = np.array([mode[name] for _, mode in modes], dtype=np.int64)
    fields["status"] = strings([mode["status"] for _, mode in modes])
    table: dict[str, Any] = {name: length_rows[:, j] for j, name in enumerate(LENGTHS)}
    for name in _MODE_COLUMNS:
        if name in POSE:
            table[name] = poses[:, POSE.index(name)]
        else:
            table[name] = list(fields[name]) if name == "status" else fields[name]
    return Assemblies(table, rows, length_rows, pose=poses, **fields)
