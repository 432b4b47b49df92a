"""tmbs: kinematics and dynamics of the Turret Motion Base Simulator (a Stewart platform), on
NumPy arrays.

Inches, seconds, pounds force and radians (degrees=True where a function takes or returns
angles: deg, deg/s, deg/s^2). A pose is EUx, EUy, EUz, X, Y, Z: Euler angles with R = Rz(EUz)
Ry(EUy) Rx(EUx) and the offsets of the platform origin from neutral in the base frame. Each
function gives the numbers of the tmbs command of the same name, bit for bit, as a result
object whose fields are NumPy arrays shaped for the data: (N, 6) for six numbers a row, (N,)
for one, per-row status as an array of str of length N (for a single (6,) input the row axis is
left out). result.columns() is the command's CSV table, so pandas.DataFrame(result.columns())
is the table the command prints.

Errors: TypeError for an argument of the wrong kind, ValueError for one that cannot be used,
each naming the argument; tmbs.ConfigError (a ValueError) for a configuration file.
"""

from ._core import ConfigError, Platform, __version__
from ._dynamics import Simulation, simulate
from ._hydraulics import (Envelope, LowestOilMode, OilColumns, SineLimits, envelope,
                          hydraulics, sine_limits)
from ._kinematics import Assemblies, Lengths, Poses, assemblies, forward, lengths
from ._motion import Trajectory, TrajectorySummary, trajectory
from ._replay import Replay, replay
from ._servo import ServoRun, Sweep, servo, sweep
from ._sizing import Sizing, size
from ._statics import Hold, Jacobian, Rates, Wrench, hold, jacobian, rates, wrench
from ._table import Result
from ._workspace import DataSheet, Slices, workspace

__all__ = [
    "Assemblies", "ConfigError", "DataSheet", "Envelope", "Hold", "Jacobian", "Lengths",
    "LowestOilMode", "OilColumns", "Platform", "Poses", "Rates", "Replay", "Result", "ServoRun", "Simulation",
    "SineLimits", "Sizing", "Slices", "Sweep", "Trajectory", "TrajectorySummary", "Wrench",
    "__version__", "assemblies", "envelope", "forward", "hold", "hydraulics", "jacobian",
    "lengths", "rates", "replay", "servo", "simulate", "sine_limits", "size", "sweep",
    "trajectory", "workspace", "wrench"]
