"""Type stubs of the tmbs module: kinematics and dynamics of the Turret Motion Base Simulator.

Inches, seconds, pounds force, radians. A pose is (EUx, EUy, EUz, X, Y, Z)."""

from typing import Any, List, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

ArrayLike6 = Union[npt.NDArray[np.float64], Sequence[float], Sequence[Sequence[float]]]

class ConfigError(ValueError):
    """A configuration file that could not be read; the message names file, line and key."""

class Platform:
    """A six-actuator platform: joint geometry and mass properties."""
    @staticmethod
    def default() -> "Platform": ...
    @staticmethod
    def from_toml(path: str) -> "Platform": ...
    @property
    def base_joints(self) -> npt.NDArray[np.float64]: ...  # (6, 3) [in], base frame
    @property
    def platform_joints(self) -> npt.NDArray[np.float64]: ...  # (6, 3) [in], platform frame
    @property
    def hgt(self) -> float: ...  # [in]
    @property
    def dneutral(self) -> float: ...  # [in]
    @property
    def stroke(self) -> Optional[Tuple[float, float]]: ...  # (min, max) [in]
    @property
    def inertia(self) -> npt.NDArray[np.float64]: ...  # (3,) [in lb s^2]
    @property
    def mass_menu(self) -> float: ...  # [lb s^2/in]
    @property
    def mass_dynamics(self) -> float: ...  # [lb s^2/in]
    @property
    def gravity(self) -> float: ...  # [in/s^2]

def lengths(poses: ArrayLike6, platform: Optional[Platform] = None, *,
            degrees: bool = False,
            stroke: Optional[Union[Tuple[float, float], Sequence[float], str]] = None
            ) -> Union[npt.NDArray[np.float64], dict[str, Any]]:
    """(N, 6) or (6,) poses EUx, EUy, EUz [rad, or deg with degrees=True], X, Y, Z [in] to
    actuator lengths L1..L6 [in] (report Eq 6-9), the numbers of `tmbs lengths` to the bit.
    Where a length limit applies (stroke (MIN, MAX) [in], or the platform's [limits] or
    [geometry.stroke]), a dict instead: lengths, within_stroke (bool per row) and status
    ("ok", or the command's status of a row outside the stroke)."""

class ForwardResult(TypedDict, total=False):
    """tmbs.forward's result; each entry is a scalar (a str for start and status) for a (6,)
    input; certified, unique_within and error_bound only with certify=True."""
    pose: npt.NDArray[np.float64]  # (N, 6) or (6,): EUx, EUy, EUz [rad], X, Y, Z [in]; NaN: no pose
    iterations: Union[npt.NDArray[np.int64], int]  # updates of every solve of the row
    residual: Union[npt.NDArray[np.float64], float]  # max |F_i| [in^2]
    converged: Union[npt.NDArray[np.bool_], bool]  # lengths reproduced, updates below tolerance
    # (or the residual at its round-off floor)
    certified: Union[npt.NDArray[np.bool_], bool]  # Krawczyk: the only solution in a box
    # uniqueness, not error: the half-width [in] (angles: / r_P [rad]) of a box around the
    # pose holding exactly one solution: for warm rows, the largest such box inside the box
    # shared with the rows before (about 1-2 in along a trajectory); for cold and restarted
    # rows, a box a few Newton steps wide (about 1e-10 in); NaN when not certified
    unique_within: Union[npt.NDArray[np.float64], float]
    # the pose's error: the exact solution is within this [in] of the returned pose in X, Y,
    # Z (angles: / r_P [rad]), rounding included (Krawczyk's enclosure K(X)); NaN when not
    # certified
    error_bound: Union[npt.NDArray[np.float64], float]
    start: Union[List[str], str]  # "cold", "warm" or "restarted"
    # against the previous row's assembly mode: "kept" (proven continuous), "changed" (det S
    # of the other sign), "unproven", or "" (a cold row, or no pose)
    branch: Union[List[str], str]
    status: Union[List[str], str]  # "ok" or why the row has no pose

def forward(lengths: ArrayLike6, platform: Optional[Platform] = None, warm: bool = True,
            tolerance: Union[float, ArrayLike6] = 1e-12, max_iterations: int = 100,
            iterations: Optional[int] = None, solver: str = "fast",
            initial_guess: Optional[ArrayLike6] = None, certify: bool = True, *,
            degrees: bool = False) -> ForwardResult:
    """Lengths L1..L6 [in] to poses [rad, in] by Newton-Raphson, as `tmbs pose`: the core's row
    policy (a warm start only where proven continuous with the previous row's pose), each pose
    certified by Krawczyk's interval test (warm rows by a box shared with the rows before)."""

class AssemblyMode(TypedDict):
    """One real assembly mode (tmbs.assemblies); mode 0 with a NaN pose: lengths without one."""
    mode: int  # 1..n, sorted by distance
    pose: npt.NDArray[np.float64]  # (6,) EUx, EUy, EUz [rad] (canonical), X, Y, Z [in]
    residual: float  # max |L_i - L| [in]
    cond_S: float
    above_base: bool  # HGT + Z > 0
    certified: bool  # Krawczyk's test passed
    unique_within: float  # [in] no other mode this near (angles: / r_max [rad]); NaN if not
    error_bound: float  # [in] the mode's error at most (angles: / r_max [rad]); NaN if not
    nearest: bool  # the mode tmbs.forward reaches from its default initial guess
    distance: float  # |(X, Y, Z)| + r_P * rotation angle [in]
    status: str  # "ok", or the message of `tmbs assemblies`

def assemblies(lengths: ArrayLike6, platform: Optional[Platform] = None, *,
               degrees: bool = False) -> Union[List[AssemblyMode], List[List[AssemblyMode]]]:
    """Every real assembly mode of six lengths L1..L6 [in], as `tmbs assemblies`: a list of
    dicts for a (6,) input, a list of such lists for (N, 6)."""

# Every function that takes or returns angles has degrees=False: True reads and writes them in
# deg (angular rates deg/s, accelerations deg/s^2), as the commands' --degrees.

def wrench(poses: ArrayLike6, forces: ArrayLike6, platform: Optional[Platform] = None,
           weight: bool = False, *, degrees: bool = False) -> dict[str, Any]:
    """Net force [lb] (base frame), torque [in lb] (platform frame), angular acceleration."""

def rates(poses: ArrayLike6, rates: ArrayLike6, platform: Optional[Platform] = None, *,
          degrees: bool = False) -> dict[str, Any]:
    """Swivel point velocities and actuator rates LD1..LD6 [in/s] from platform rates."""

def jacobian(pose: ArrayLike6, platform: Optional[Platform] = None, *,
             degrees: bool = False) -> dict[str, Any]:
    """S, S_inv, D, cond_S, D_eigenvalues and status at one pose or at N poses."""

def hold(pose: Optional[ArrayLike6] = None, platform: Optional[Platform] = None, *,
         degrees: bool = False) -> dict[str, Any]:
    """The six forces Q [lb] that hold the platform at rest at a pose, with L and DL [in]."""

def simulate(*, forces: Optional[ArrayLike6] = None, end_time: float = 5.0,
             interval: float = 0.05, pose: Optional[ArrayLike6] = None,
             rates: Optional[ArrayLike6] = None, gyroscopic: bool = True,
             integrator: str = "dopri5", step: float = 1e-3, rtol: float = 1e-10,
             atol: float = 1e-10, max_euy: float = 89.9,
             stroke: Optional[Tuple[float, float]] = None, d_matrix: bool = False,
             platform: Optional[Platform] = None, degrees: bool = False) -> dict[str, Any]:
    """The report's dynamics run: arrays keyed by the CSV column names, status, stop_time."""

Limits = Union[Tuple[float, float], Sequence[float], str]  # (MIN, MAX), or the option's text

def trajectory(T: Union[npt.NDArray[np.float64], Sequence[float]], poses: ArrayLike6,
               rates: Optional[ArrayLike6] = None, accelerations: Optional[ArrayLike6] = None,
               platform: Optional[Platform] = None, *, stroke: Optional[Limits] = None,
               max_speed: Optional[float] = None, max_acceleration: Optional[float] = None,
               force: Optional[Limits] = None, smooth: int = 0, from_poses: bool = False,
               gyroscopic: bool = True, degrees: bool = False) -> dict[str, Any]:
    """`tmbs trajectory` on arrays: T (N,) [s], poses (N, 6) [rad, in], optional exact rates
    WX..VZ [rad/s, in/s] and accelerations WDX..AZ [rad/s^2, in/s^2] (N, 6). Arrays keyed by the
    CSV column names (L, CMD [in], LD [in/s], LDD [in/s^2], Q [lb], P [in lb/s]; status a list:
    "unchecked" when no limit was given) and summary, the dict of --summary; degrees=True: the
    angles and angular rates in degrees, in and out."""

def workspace(*, pose: Optional[ArrayLike6] = None, stroke: Optional[Limits] = None,
              max_speed: Optional[float] = None, force: Optional[Limits] = None,
              slices: bool = False, levels: Optional[Union[Sequence[float], str]] = None,
              rays: Optional[int] = None, grid: Optional[int] = None,
              cells: Optional[int] = None, platform: Optional[Platform] = None,
              degrees: bool = False) -> dict[str, Any]:
    """`tmbs workspace`'s data sheet keyed by its CSV column names (dof, min, max [rad or in],
    speed [rad/s or in/s], force_min, force_max [in lb or lb], ...); with slices=True also
    slices: the --slices table with boundary, u, v and condition arrays per slice."""

DofCommand = Union[str, Tuple[Any, ...]]  # ("Z", 1.0), ("Y", 2.0, 1.5) or "Z,1"

def servo(*, step: Optional[DofCommand] = None, sine: Optional[DofCommand] = None,
          command: Optional[Union[str, Tuple[Any, Any], dict[str, Any]]] = None,
          sweep: Optional[str] = None, control: str = "decoupled",
          feedforward: Optional[str] = None, integral: bool = False, frequency: float = 5.0,
          damping: float = 0.7, actuator: str = "ideal", actuator_bandwidth: float = 20.0,
          force: Optional[Limits] = None, end_time: float = 2.0, interval: float = 0.005,
          rtol: float = 1e-10, atol: float = 1e-10, from_hz: float = 0.5, to_hz: float = 50.0,
          points: int = 25, amplitude: float = 0.01, config: Optional[str] = None,
          platform: Optional[Platform] = None, degrees: bool = False) -> dict[str, Any]:
    """`tmbs servo`: arrays keyed by the CSV column names (simulate's, CMD_L, ERR [in], Q [lb]),
    status and stop_time [s]; for a sweep frequency [Hz], gain [dB], phase [deg], to_<dof> [dB],
    status, bandwidth [Hz] (refined between the two points that bracket it; NaN when none do)
    and summary (where the bandwidth is: between points, below or above the sweep)."""
