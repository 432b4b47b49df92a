"""tmbs.size: what hydraulics it takes to run a sine (`tmbs hydraulics --size`), and the
sizing's simulated check, with its result."""

from __future__ import annotations

import dataclasses
from typing import Optional

from . import _arguments as check
from . import _core
from ._arguments import ArrayLike
from ._hydraulics import _DOFS, _config
from ._table import Result


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Sizing(Result):
    """What hydraulics it takes to run a sine (tmbs.size; the table of `tmbs hydraulics
    --size`): the configuration's cylinders, valves and supply sized so that the degree of
    freedom reaches the amplitude at the frequency about the pose, with the lowest oil-column
    mode at mode_ratio times the frequency or above.

    Attributes
    ----------
    piston_area : float
        A [in^2].
    supply_pressure : float
        Ps [psi] (at most the configuration's).
    valve_gain : float
        Kv [in^3/(s sqrt(psi))]; rated_flow = Kv sqrt(Ps) [in^3/s].
    rated_flow : float
    total_volume : float
        Vt [in^3]: the swept volume of the stroke and dead_volume of it again.
    force_limit : float
        [lb], at least leg_force.
    leg_stroke, leg_speed, leg_force : float
        What each leg needs: room either way [in], speed [in/s], force [lb].
    lowest_mode : float
        The sized oil columns' lowest mode [Hz].
    area_set_by : str
        "oil column" or "force" ("-" without a sizing).
    sim_amplitude, sim_peak_pressure, sim_peak_flow : float
        The simulated check: the amplitude reached [rad or in], the largest load pressure
        [psi] and the largest valve flow [in^3/s] (NaN without a check).
    sim_check : str
        "confirmed", "not confirmed", or "-" (no check: no sizing, or a pose not neutral).
    confirmed : bool
        The simulation confirms the sizing.
    status : str
        "ok" only when confirmed; else why not (no sizing, or what the simulation missed).
    summary : str
        The sizing in a sentence.
    check : str
        The simulated check in a sentence.
    """

    piston_area: float
    supply_pressure: float
    valve_gain: float
    rated_flow: float
    total_volume: float
    force_limit: float
    leg_stroke: float
    leg_speed: float
    leg_force: float
    lowest_mode: float
    sim_amplitude: float
    sim_peak_pressure: float
    sim_peak_flow: float
    sim_check: str
    confirmed: bool
    area_set_by: str
    status: str
    summary: str
    check: str


_SIZING_NUMBERS = ("piston_area", "supply_pressure", "valve_gain", "rated_flow",
                   "total_volume", "force_limit", "leg_stroke", "leg_speed", "leg_force",
                   "lowest_mode", "sim_amplitude", "sim_peak_pressure", "sim_peak_flow")


def size(dof: str, amplitude: float, frequency: float, *, config: str,
         pose: Optional[ArrayLike] = None, mode_ratio: float = 3.0,
         dead_volume: float = 0.2, degrees: bool = False) -> Sizing:
    """The hydraulics that run q_dof(t) = amplitude sin(2 pi frequency t) about a pose, as
    `tmbs hydraulics --size`: the configuration's oil, leakage, valve bandwidth and force gain
    kept, its supply pressure the highest allowed; chambers that just hold the stroke; the
    piston area that puts the lowest oil-column mode at mode_ratio times the frequency, or
    that carries the force at the supply pressure, whichever is larger; then the supply
    pressure and the valve gain that reach the force and the speed; the chambers hold the
    swept volume and dead_volume of it again. At neutral the sized cylinders are simulated
    under tmbs servo's default loop (the motion fed forward): sim_amplitude,
    sim_peak_pressure, sim_peak_flow, sim_check; status is "ok" only when the simulation
    confirms the sizing (the amplitude within 5 %, the relief never opening, no valve beyond
    its rated flow).

    Parameters
    ----------
    dof : {"EUx", "EUy", "EUz", "X", "Y", "Z"}
    amplitude : float
        [rad or in; deg with degrees=True].
    frequency : float
        [Hz].
    config : str
        A TOML file with the platform and its [actuator] table.
    pose : array_like (6,), optional
        The pose at rest [rad, in] (default: neutral).
    mode_ratio : float
        The lowest oil-column mode over the frequency.
    dead_volume : float
        The oil beyond the swept volume (lines, manifold, the chambers' ends) as a share of it.
    degrees : bool
        A rotation's amplitude and the pose's angles in degrees.

    Returns
    -------
    Sizing
    """
    name = "size"
    answer = _core.size(
        check.choice(dof, name, "dof", _DOFS), check.number(amplitude, name, "amplitude"),
        check.number(frequency, name, "frequency"),
        None if pose is None else check.one_row6(pose, name, "pose"),
        check.number(mode_ratio, name, "mode_ratio"), _config(config, name),
        degrees=check.boolean(degrees, name, "degrees"),
        dead_volume=check.number(dead_volume, name, "dead_volume"))
    table = {key: value for key, value in answer.items()
             if key not in ("summary", "check", "confirmed")}
    numbers = {key: float(table[key][0]) for key in _SIZING_NUMBERS}
    return Sizing(table, area_set_by=table["area_set_by"][0], status=table["status"][0],
                  summary=answer["summary"], check=answer["check"],
                  confirmed=bool(answer["confirmed"]), sim_check=table["sim_check"][0],
                  **numbers)
