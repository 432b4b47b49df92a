"""tmbs.hydraulics, tmbs.sine_limits and tmbs.envelope: the oil columns of a hydraulic platform
(`tmbs hydraulics`: the modes with the valves blocked, --at and --envelope), with their
results."""

from __future__ import annotations

import dataclasses
from typing import Any, Optional, Union

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import ArrayLike
from ._servo import _ACTUATORS, _CONTROLS, _FEEDFORWARDS
from ._table import POSE, BoolArray, FloatArray, Result, StrArray, numbered, stack, strings

_DOFS = POSE  # the degrees of freedom, named as the pose's coordinates


def _per_row(value: Any, single: bool) -> Any:
    """A per-row field: the rows, or its one row's value for a (6,) input."""
    return value[0] if single else value


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class OilColumns(Result):
    """The oil-column modes with the valves blocked (tmbs.hydraulics; the table of `tmbs
    hydraulics`): each leg a spring of oil, beta A^2 (1/V1 + 1/V2), and the platform's six
    modes on them. Per-row fields have N rows (no row axis for one (6,) pose).

    Attributes
    ----------
    frequency : ndarray, (N, 6)
        f1..f6 [Hz], ascending.
    shares : ndarray, (N, 6, 6)
        shares[n, j, d]: mode j's share of its energy in coordinate d (EUx, EUy, EUz, X, Y, Z),
        signed as the coordinate's phase (Mj_EUx..Mj_Z).
    piston : ndarray, (N, 6)
        XP1..XP6 = L - L_mid [in].
    V1, V2 : ndarray, (N, 6)
        The chambers' volumes [in^3].
    stiffness : ndarray, (N, 6)
        KOIL1..KOIL6, each leg's oil stiffness [lb/in].
    within_stroke : ndarray of bool, (N,), or None
        The lengths within the platform's stroke limits (None: it has none, nothing checked).
    status : ndarray of str, (N,)
        "ok", or why the row has no modes (an end of stroke, a singular S).
    """

    frequency: FloatArray
    shares: FloatArray
    piston: FloatArray
    V1: FloatArray
    V2: FloatArray
    stiffness: FloatArray
    within_stroke: Optional[Union[BoolArray, bool]]
    status: Union[StrArray, str]


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class LowestOilMode(Result):
    """The lowest oil-column mode over a grid of reachable poses (tmbs.hydraulics with
    workspace=True; the row of `tmbs hydraulics --workspace`).

    Attributes
    ----------
    pose : ndarray, (6,)
        Where the lowest mode is (the first such node) [rad, in; deg with degrees=True].
    frequency : float
        Its frequency [Hz] (NaN without a reachable pose).
    shape : ndarray, (6,)
        Its shares of the energy in EUx, EUy, EUz, X, Y, Z (M_EUx..M_Z).
    checked, reachable : int
        The grid's poses, and those within the stroke (with modes).
    status : str
        "ok", or why there is no lowest mode.
    summary : str
        The answer in a sentence, as the command's.
    """

    pose: FloatArray
    frequency: float
    shape: FloatArray
    checked: int
    reachable: int
    status: str
    summary: str


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class SineLimits(Result):
    """The largest sine of each degree of freedom at one frequency (tmbs.sine_limits; the
    table of `tmbs hydraulics --at`), linearised about each pose at rest.

    Attributes
    ----------
    frequency : float
        [Hz].
    amplitude : ndarray, (N, 6)
        The largest amplitude of EUx, EUy, EUz [rad] and X, Y, Z [in] (AMP_), the smallest of:
    stroke, flow, force : ndarray, (N, 6)
        The stroke's, the valves' flow's and the force's (STROKE_, FLOW_, FORCE_).
    limit : ndarray of str, (N, 6)
        "stroke", "valve flow" or "force" ("-" on a failed row).
    gain, phase : ndarray, (N, 6)
        The closed loop's response to a small sine commanded in each degree of freedom,
        linearised about the pose: 20 log10 |H| [dB] and arg H [deg] (GAIN_, PHASE_; NaN where
        the loop is not stable).
    loop : str
        The closed loop in words.
    status : ndarray of str, (N,)
    """

    frequency: float
    amplitude: FloatArray
    stroke: FloatArray
    flow: FloatArray
    force: FloatArray
    limit: StrArray
    gain: FloatArray
    phase: FloatArray
    loop: str
    status: Union[StrArray, str]


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Envelope(Result):
    """The performance envelope of sinusoidal motion in one degree of freedom (tmbs.envelope;
    the table of `tmbs hydraulics --envelope`), a row per frequency.

    Attributes
    ----------
    dof : str
    frequency : ndarray, (K,)
        [Hz], log-spaced.
    amplitude, velocity, acceleration : ndarray, (K,)
        The largest amplitude [rad or in], a 2 pi f [/s] and a (2 pi f)^2 [/s^2].
    stroke, flow, force : ndarray, (K,)
        The three limits' amplitudes.
    limit : ndarray of str, (K,)
        The smallest's word.
    gain, phase : ndarray, (K,)
        The closed loop's gain [dB] and phase [deg], linearised about the pose.
    loop : ndarray of str, (K,)
        "limits" where the gain is below -3 dB, else "follows".
    status : ndarray of str, (K,)
    regimes : str
        The regimes and their crossovers in words.
    loop_band : str
        Where the loop's gain falls below -3 dB, in words.
    stroke_to_flow_hz, flow_to_force_hz : float
        Where the stroke gives way to the flow and the flow to the force [Hz] (equal when the
        flow never limits).
    """

    dof: str
    frequency: FloatArray
    amplitude: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    stroke: FloatArray
    flow: FloatArray
    force: FloatArray
    limit: StrArray
    gain: FloatArray
    phase: FloatArray
    loop: StrArray
    status: StrArray
    regimes: str
    loop_band: str
    stroke_to_flow_hz: float
    flow_to_force_hz: float


def _config(config: object, function: str) -> str:
    return check.text(config, function, "config")


_LOOP_PARAMETERS = """control : {"decoupled", "decentralized"}
        The closed loop's law, as tmbs.sweep's.
    feedforward : {"motion", "weight"}, optional
        Its feedforward (default: weight, the feedback loop alone, as a sweep measures it).
    integral : bool
        Integral action (Ki = 0.1 wn^3).
    loop_frequency, damping : float
        The loop's wn / 2 pi [Hz] (tmbs.sweep's frequency) and zeta.
    actuator : {"ideal", "lag", "hydraulic"}
        The actuator model (hydraulic: the [actuator] table of config).
    actuator_bandwidth : float
        The lag's corner [Hz].
    pressure_feedback, velocity_feedforward : float, optional
        The hydraulic spool's load-pressure feedback [1/psi] and velocity feedforward (the
        [actuator] table's keys of those names; default: the table's)."""


def _loop(name: str, control: object, feedforward: object, integral: object,
          loop_frequency: object, damping: object, actuator: object,
          actuator_bandwidth: object, pressure_feedback: object = None,
          velocity_feedforward: object = None) -> dict[str, Any]:
    """The closed loop's settings, checked, as the core's keywords."""
    return dict(
        pressure_feedback=check.optional_number(pressure_feedback, name, "pressure_feedback"),
        velocity_feedforward=check.optional_number(velocity_feedforward, name,
                                                   "velocity_feedforward"),
        control=check.choice(control, name, "control", _CONTROLS),
        feedforward=check.optional_choice(feedforward, name, "feedforward", _FEEDFORWARDS),
        integral=check.boolean(integral, name, "integral"),
        loop_frequency=check.number(loop_frequency, name, "loop_frequency"),
        damping=check.number(damping, name, "damping"),
        actuator=check.choice(actuator, name, "actuator", _ACTUATORS),
        actuator_bandwidth=check.number(actuator_bandwidth, name, "actuator_bandwidth"))


def hydraulics(poses: Optional[ArrayLike] = None, *, config: str, degrees: bool = False,
               workspace: bool = False, grid: int = 5,
               span: Optional[ArrayLike] = None) -> Union[OilColumns, LowestOilMode]:
    """The oil-column modes of a hydraulic platform with its valves blocked, as `tmbs
    hydraulics`: the modes of S^T diag(KOIL) S against diag(Ix, Iy, Iz, m, m, m).

    Parameters
    ----------
    poses : array_like, (N, 6) or (6,), optional
        EUx, EUy, EUz [rad], X, Y, Z [in] (default: neutral).
    config : str
        A TOML file with the platform and its [actuator] table (data/hydraulic-example.toml).
    degrees : bool
        The poses' angles in degrees.
    workspace : bool
        Instead of the modes at the poses: the lowest mode over a grid about one pose, as `tmbs
        hydraulics --workspace` (poses then one pose, default neutral).
    grid : int
        workspace: nodes per degree of freedom (1 to 11; grid^6 poses).
    span : array_like (6,), optional
        workspace: the grid's half-widths [rad, in] (default: each degree of freedom's
        excursions within the stroke).

    Returns
    -------
    OilColumns, or LowestOilMode with workspace=True
    """
    name = "hydraulics"
    if check.boolean(workspace, name, "workspace"):
        found = _core.workspace_modes(
            None if poses is None else check.one_row6(poses, name, "poses"),
            _config(config, name), degrees=check.boolean(degrees, name, "degrees"),
            grid=check.integer(grid, name, "grid"),
            span=None if span is None else check.one_row6(span, name, "span"))
        table = {key: value for key, value in found.items() if key != "summary"}
        return LowestOilMode(
            table, pose=stack(table, list(_DOFS)).reshape(6),
            frequency=float(table["frequency"][0]),
            shape=stack(table, [f"M_{d}" for d in _DOFS]).reshape(6),
            checked=int(table["checked"][0]), reachable=int(table["reachable"][0]),
            status=strings(table["status"])[0], summary=found["summary"])
    if grid != 5 or span is not None:
        raise ValueError("tmbs.hydraulics: grid and span are the grid of workspace=True")
    given = check.optional_rows6(poses, name, "poses")
    answer = _core.hydraulics(given, _config(config, name),
                              degrees=check.boolean(degrees, name, "degrees"))
    single = given is None or given.ndim == 1
    shares = np.stack([stack(answer, [f"M{j}_{d}" for d in _DOFS]) for j in range(1, 7)], axis=1)
    fields = {"frequency": stack(answer, numbered("f")), "shares": shares,
              "piston": stack(answer, numbered("XP")), "V1": stack(answer, numbered("V1_")),
              "V2": stack(answer, numbered("V2_")), "stiffness": stack(answer, numbered("KOIL"))}
    within = answer.get("within_stroke")
    return OilColumns(dict(answer), **{key: _per_row(value, single) for key, value in
                                      fields.items()},
                      within_stroke=None if within is None else _per_row(np.asarray(within),
                                                                         single),
                      status=_per_row(strings(answer["status"]), single))


def sine_limits(frequency: float, poses: Optional[ArrayLike] = None, *, config: str,
                degrees: bool = False, control: str = "decoupled",
                feedforward: Optional[str] = None, integral: bool = False,
                loop_frequency: float = 5.0, damping: float = 0.7, actuator: str = "ideal",
                actuator_bandwidth: float = 20.0, pressure_feedback: Optional[float] = None,
                velocity_feedforward: Optional[float] = None) -> SineLimits:
    """The largest sine of each degree of freedom at a frequency and what limits it, as `tmbs
    hydraulics --at`: the stroke (the cylinder's Vt/(2A) and the stroke limits' room over
    |dL/dq|), the valves' flow (Kv sqrt(Ps) over A |dL/dq| 2 pi f) and the force (min(A Ps,
    force_limit) less the hold force, over the inverse dynamics' |dQ/dq''| (2 pi f)^2); and the
    closed loop's gain and phase there.

    Parameters
    ----------
    frequency : float
        [Hz].
    poses : array_like, (N, 6) or (6,), optional
        EUx, EUy, EUz [rad], X, Y, Z [in] (default: neutral).
    config : str
        A TOML file with the platform and its [actuator] table.
    degrees : bool
        The poses' angles, and the rotations' amplitudes, in degrees.
    {loop}

    Returns
    -------
    SineLimits
    """
    name = "sine_limits"
    given = check.optional_rows6(poses, name, "poses")
    answer = _core.sine_limits(check.number(frequency, name, "frequency"), given,
                               _config(config, name),
                               degrees=check.boolean(degrees, name, "degrees"),
                               **_loop(name, control, feedforward, integral, loop_frequency,
                                       damping, actuator, actuator_bandwidth, pressure_feedback,
                                       velocity_feedforward))
    single = given is None or given.ndim == 1
    fields = {key: stack(answer, [f"{prefix}_{d}" for d in _DOFS]) for key, prefix in
              (("amplitude", "AMP"), ("stroke", "STROKE"), ("flow", "FLOW"),
               ("force", "FORCE"), ("gain", "GAIN"), ("phase", "PHASE"))}
    limit = np.column_stack([strings(answer[f"LIMIT_{d}"]) for d in _DOFS]).reshape(-1, 6)
    table = {key: value for key, value in answer.items() if key != "loop"}
    return SineLimits(table, float(frequency),
                      **{key: _per_row(value, single) for key, value in fields.items()},
                      limit=_per_row(limit, single), loop=answer["loop"],
                      status=_per_row(strings(answer["status"]), single))


_ENVELOPE_RUN = ("regimes", "loop_band", "stroke_to_flow_hz", "flow_to_force_hz")


def envelope(dof: str, *, config: str, from_hz: float = 0.1, to_hz: float = 100.0,
             points: int = 31, pose: Optional[ArrayLike] = None,
             degrees: bool = False, control: str = "decoupled",
             feedforward: Optional[str] = None, integral: bool = False,
             loop_frequency: float = 5.0, damping: float = 0.7, actuator: str = "ideal",
             actuator_bandwidth: float = 20.0, pressure_feedback: Optional[float] = None,
             velocity_feedforward: Optional[float] = None) -> Envelope:
    """The performance envelope of sinusoidal motion in one degree of freedom over a band, as
    `tmbs hydraulics --envelope`: per frequency the largest amplitude and what limits it, and
    the regimes' crossovers in closed form (the stroke's amplitude is constant, the flow's
    falls as 1/f, the force's as 1/f^2); the closed loop's gain and phase, the fourth limit
    where its gain is below -3 dB.

    Parameters
    ----------
    dof : {"EUx", "EUy", "EUz", "X", "Y", "Z"}
    config : str
        A TOML file with the platform and its [actuator] table.
    from_hz, to_hz : float
        The band [Hz].
    points : int
        The frequencies, log-spaced, both ends included.
    pose : array_like (6,), optional
        The pose at rest (default: neutral) [rad, in].
    degrees : bool
        The pose's angles, and a rotation's amplitudes, in degrees.
    {loop}

    Returns
    -------
    Envelope
    """
    name = "envelope"
    swept = check.choice(dof, name, "dof", _DOFS)
    answer = _core.envelope(
        swept, check.number(from_hz, name, "from_hz"), check.number(to_hz, name, "to_hz"),
        check.integer(points, name, "points"),
        None if pose is None else check.one_row6(pose, name, "pose"), _config(config, name),
        degrees=check.boolean(degrees, name, "degrees"),
        **_loop(name, control, feedforward, integral, loop_frequency, damping, actuator,
                actuator_bandwidth, pressure_feedback, velocity_feedforward))
    table = {key: value for key, value in answer.items() if key not in _ENVELOPE_RUN}
    numbers = {key: np.asarray(table[key], dtype=np.float64) for key in
               ("frequency", "amplitude", "velocity", "acceleration", "stroke", "flow", "force",
                "gain", "phase")}
    return Envelope(table, swept, limit=strings(table["limit"]), loop=strings(table["loop"]),
                    status=strings(table["status"]), regimes=answer["regimes"],
                    loop_band=answer["loop_band"],
                    stroke_to_flow_hz=answer["stroke_to_flow_hz"],
                    flow_to_force_hz=answer["flow_to_force_hz"], **numbers)


sine_limits.__doc__ = (sine_limits.__doc__ or "").replace("{loop}", _LOOP_PARAMETERS)
envelope.__doc__ = (envelope.__doc__ or "").replace("{loop}", _LOOP_PARAMETERS)
