"""tmbs.servo and tmbs.sweep: the platform under six closed actuator loops, and the loop's
frequency response, as `tmbs servo`, with their results."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any, Optional, Tuple, Union

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import Pair
from ._core import Platform
from ._dynamics import _SERVO_FIELDS, Simulation, _run_fields, _simulation_fields
from ._table import POSE, FloatArray, Result, StrArray, strings


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class ServoRun(Simulation):
    """A closed-loop run (tmbs.servo; the table of `tmbs servo`):
    the fields of tmbs.Simulation and the loop's.

    Attributes
    ----------
    T, L, DL, LD, pose, euler_rates, rates, accelerations, omega_base, omega_dot_base
        As tmbs.Simulation's.
    euler_parameters, quaternion, D, D_status, outcome, stop_time
        As tmbs.Simulation's.
    CMD_L : ndarray, (N, 6)
        The commanded lengths [in].
    ERR : ndarray, (N, 6)
        The length errors, commanded less achieved [in].
    Q : ndarray, (N, 6)
        The applied actuator forces [lb].
    """

    CMD_L: FloatArray  # noqa: N815
    ERR: FloatArray
    Q: FloatArray


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Sweep(Result):
    """The closed loop's frequency response in one degree of freedom (tmbs.sweep; the table of
    `tmbs servo --sweep`).

    Attributes
    ----------
    dof : str
        The degree of freedom swept, "EUx" .. "Z".
    frequency : ndarray, (N,)
        [Hz].
    gain : ndarray, (N,)
        Achieved over commanded amplitude in dof [dB].
    phase : ndarray, (N,)
        [deg].
    response : ndarray, (N, 6)
        The achieved amplitude in each of EUx, EUy, EUz, X, Y, Z over the commanded one [dB]
        (the column of dof is gain; the others are the cross-coupling).
    status : ndarray of str, (N,)
        "ok", or why the frequency has no response.
    bandwidth : float
        The -3 dB frequency [Hz], refined between the two points that bracket it to 0.2 % by
        more simulated frequencies; NaN when no two points bracket it.
    summary : str
        Where the bandwidth is: between points, below or above the sweep.
    """

    dof: str
    frequency: FloatArray
    gain: FloatArray
    phase: FloatArray
    response: FloatArray
    status: StrArray
    bandwidth: float
    summary: str


_CONTROLS = ("decoupled", "decentralized")
_FEEDFORWARDS = ("motion", "weight")
_ACTUATORS = ("ideal", "lag", "hydraulic")
Command = Union[str, Tuple[Any, Any], Mapping[str, Any], Simulation, Result]


def _command(value: object) -> object:
    """A command motion: a path, (T, poses), a dict with T and EUx..Z, or a result with T and
    pose (tmbs.simulate's, tmbs.servo's, tmbs.trajectory's)."""
    if value is None or isinstance(value, (str, tuple, dict)):
        return value
    if hasattr(value, "T") and hasattr(value, "pose"):
        return (getattr(value, "T"), getattr(value, "pose"))
    raise TypeError("tmbs.servo: command must be a CSV file's path, (T, poses), a dict with T "
                    "and EUx..Z or a result with T and pose, got " + check.kind_name(value))


def _sweep(answer: Mapping[str, Any], dof: str) -> Sweep:
    table = {name: answer[name] for name in answer if name not in ("bandwidth", "summary")}
    gain = np.asarray(table["gain"], dtype=np.float64)
    response = np.column_stack([gain if name == dof else np.asarray(table[f"to_{name}"])
                                for name in POSE]).reshape(-1, 6)
    return Sweep(table, dof, np.asarray(table["frequency"], dtype=np.float64), gain,
                 np.asarray(table["phase"], dtype=np.float64), response,
                 strings(table["status"]), float(answer["bandwidth"]), answer["summary"])


_LOOP_DOC = """control : {"decoupled", "decentralized"}
        Decoupled: the D matrix of the current pose; decentralized: six independent loops.
    feedforward : {"motion", "weight"}, optional
        The feedforward (default: motion for a run, weight for a sweep).
    integral : bool
        Integral action (Ki = 0.1 wn^3).
    frequency, damping : float
        The loop's wn / 2 pi [Hz] and zeta.
    actuator : {"ideal", "lag", "hydraulic"}
        The actuator model (hydraulic needs config with an [actuator] table).
    actuator_bandwidth : float
        The lag's corner [Hz].
    pressure_feedback, velocity_feedforward : float, optional
        The hydraulic spool's load-pressure feedback [1/psi] and velocity feedforward (the
        [actuator] table's keys of those names; default: the table's).
    force : (float, float) or str, optional
        Saturation (MIN, MAX) [lb].
    rtol, atol : float
        The integrator's tolerances.
    config : str, optional
        A TOML file with the platform and its [actuator] table (not with platform).
    platform : tmbs.Platform, optional
        The motion base (default: the report's TMBS)."""


def _loop(name: str, control: object, feedforward: object, integral: object, frequency: object,
          damping: object, actuator: object, actuator_bandwidth: object, force: object,
          rtol: object, atol: object, config: object, platform: object,
          degrees: object, pressure_feedback: object = None,
          velocity_feedforward: object = None) -> dict[str, Any]:
    """The loop's settings, checked, as the core's keywords."""
    return dict(
        pressure_feedback=check.optional_number(pressure_feedback, name, "pressure_feedback"),
        velocity_feedforward=check.optional_number(velocity_feedforward, name,
                                                   "velocity_feedforward"),
        control=check.choice(control, name, "control", _CONTROLS),
        feedforward=check.optional_choice(feedforward, name, "feedforward", _FEEDFORWARDS),
        integral=check.boolean(integral, name, "integral"),
        frequency=check.number(frequency, name, "frequency"),
        damping=check.number(damping, name, "damping"),
        actuator=check.choice(actuator, name, "actuator", _ACTUATORS),
        actuator_bandwidth=check.number(actuator_bandwidth, name, "actuator_bandwidth"),
        force=check.pair(force, name, "force"), rtol=check.number(rtol, name, "rtol"),
        atol=check.number(atol, name, "atol"),
        config=None if config is None else check.text(config, name, "config"),
        platform=check.platform(platform, name), degrees=check.boolean(degrees, name, "degrees"))


def servo(*, step: Optional[Union[Tuple[str, float], str]] = None,
          sine: Optional[Union[Tuple[str, float, float], str]] = None,
          command: Optional[Command] = None, end_time: float = 2.0, interval: float = 0.005,
          control: str = "decoupled", feedforward: Optional[str] = None, integral: bool = False,
          frequency: float = 5.0, damping: float = 0.7, actuator: str = "ideal",
          actuator_bandwidth: float = 20.0, force: Optional[Pair] = None,
          rtol: float = 1e-10, atol: float = 1e-10, config: Optional[str] = None,
          platform: Optional[Platform] = None, degrees: bool = False,
          pressure_feedback: Optional[float] = None,
          velocity_feedforward: Optional[float] = None) -> ServoRun:
    """The platform dynamics under six closed actuator loops (the report's comprehensive model,
    section 5.10.1), as `tmbs servo` with --step, --sine or --command.

    Parameters
    ----------
    step : (str, float) or str, optional
        (DOF, AMPLITUDE): a step at t = 0, DOF one of "EUx", "EUy", "EUz" [rad], "X", "Y",
        "Z" [in] (or the text "Z,1").
    sine : (str, float, float) or str, optional
        (DOF, AMPLITUDE, FREQUENCY [Hz]).
    command : str, (T, poses), dict or result, optional
        A motion: a CSV file's path, (T (N,) [s], poses (N, 6) [rad, in]), a dict with T,
        EUx..Z, or a result with T and pose (tmbs.simulate's, tmbs.trajectory's, tmbs.servo's);
        cubic interpolation between the samples.
    end_time, interval : float
        The run's end [s] and the communication interval [s].
    {loop}
    degrees : bool
        The angles given (step's, sine's, the command's poses) and returned in deg, deg/s and
        deg/s^2.

    Returns
    -------
    ServoRun
    """
    name = "servo"
    answer = _core.servo(
        step=check.dof_command(step, name, "step", 1),
        sine=check.dof_command(sine, name, "sine", 2), command=_command(command),
        end_time=check.number(end_time, name, "end_time"),
        interval=check.number(interval, name, "interval"),
        **_loop(name, control, feedforward, integral, frequency, damping, actuator,
                actuator_bandwidth, force, rtol, atol, config, platform, degrees,
                pressure_feedback, velocity_feedforward))
    fields = _simulation_fields(answer)
    fields.update(_run_fields(fields["_columns"], _SERVO_FIELDS))
    return ServoRun(**fields)


def sweep(dof: str, *, from_hz: float = 0.5, to_hz: float = 50.0, points: int = 25,
          amplitude: float = 0.01, control: str = "decoupled", feedforward: Optional[str] = None,
          integral: bool = False, frequency: float = 5.0, damping: float = 0.7,
          actuator: str = "ideal", actuator_bandwidth: float = 20.0,
          force: Optional[Pair] = None, rtol: float = 1e-10, atol: float = 1e-10,
          config: Optional[str] = None, platform: Optional[Platform] = None,
          degrees: bool = False, pressure_feedback: Optional[float] = None,
          velocity_feedforward: Optional[float] = None) -> Sweep:
    """The closed loop's frequency response in one degree of freedom, as `tmbs servo --sweep`:
    a sine at each frequency, simulated to its steady state and fitted.

    Parameters
    ----------
    dof : {"EUx", "EUy", "EUz", "X", "Y", "Z"}
        The degree of freedom commanded.
    from_hz, to_hz : float
        The band [Hz].
    points : int
        The frequencies, log-spaced.
    amplitude : float
        The commanded amplitude [rad or in; deg with degrees=True].
    {loop}
    degrees : bool
        amplitude in deg for EUx..EUz.

    Returns
    -------
    Sweep
    """
    name = "sweep"
    swept = check.choice(dof, name, "dof", POSE)
    try:
        answer = _core.servo(
            sweep=swept, from_hz=check.number(from_hz, name, "from_hz"),
            to_hz=check.number(to_hz, name, "to_hz"),
            points=check.integer(points, name, "points"),
            amplitude=check.number(amplitude, name, "amplitude"),
            **_loop(name, control, feedforward, integral, frequency, damping, actuator,
                    actuator_bandwidth, force, rtol, atol, config, platform, degrees,
                    pressure_feedback, velocity_feedforward))
    except ValueError as error:  # the core names the command it shares, tmbs servo
        raise ValueError(str(error).replace("tmbs.servo:", "tmbs.sweep:", 1)) from None
    return _sweep(answer, swept)


servo.__doc__ = (servo.__doc__ or "").replace("{loop}", _LOOP_DOC)
sweep.__doc__ = (sweep.__doc__ or "").replace("{loop}", _LOOP_DOC)
