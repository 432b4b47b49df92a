"""Type stubs of the tmbs module: kinematics and dynamics of the Turret Motion Base Simulator.

Inches, seconds, pounds force, radians. A pose is (EUx, EUy, EUz, X, Y, Z)."""

from typing import Any, Optional, Sequence, Tuple, Union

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

def lengths(poses: ArrayLike6, platform: Optional[Platform] = None) -> npt.NDArray[np.float64]:
    """(N, 6) or (6,) poses [rad, in] to actuator lengths L1..L6 [in] (report Eq 6-9)."""

def forward(lengths: ArrayLike6, platform: Optional[Platform] = None, warm: bool = True,
            tolerance: float = 1e-12, max_iterations: int = 100,
            iterations: Optional[int] = None, solver: str = "fast") -> dict[str, Any]:
    """Lengths [in] to poses by Newton-Raphson: pose, iterations, converged, residual, status."""

def assemblies(lengths: ArrayLike6, platform: Optional[Platform] = None) -> list[Any]:
    """Every real assembly mode of six lengths [in]: a list of dicts (a list of lists for N)."""

def wrench(poses: ArrayLike6, forces: ArrayLike6, platform: Optional[Platform] = None,
           weight: bool = False) -> dict[str, Any]:
    """Net force [lb] (base frame), torque [in lb] (platform frame), angular acceleration."""

def rates(poses: ArrayLike6, rates: ArrayLike6,
          platform: Optional[Platform] = None) -> dict[str, Any]:
    """Swivel point velocities and actuator rates LD1..LD6 [in/s] from platform rates."""

def jacobian(pose: ArrayLike6, platform: Optional[Platform] = None) -> dict[str, Any]:
    """S, S_inv, D, cond_S, D_eigenvalues and status at one pose or at N poses."""

def hold(pose: Optional[ArrayLike6] = None, platform: Optional[Platform] = None) -> dict[str, Any]:
    """The six forces Q [lb] that hold the platform at rest at a pose, with L and DL [in]."""

def simulate(*, forces: Optional[ArrayLike6] = None, end_time: float = 5.0,
             interval: float = 0.05, pose: Optional[ArrayLike6] = None,
             rates: Optional[ArrayLike6] = None, gyroscopic: bool = True,
             integrator: str = "dopri5", step: float = 1e-3, rtol: float = 1e-10,
             atol: float = 1e-10, max_euy: float = 89.9,
             stroke: Optional[Tuple[float, float]] = None, d_matrix: bool = False,
             platform: Optional[Platform] = None) -> dict[str, Any]:
    """The report's dynamics run: arrays keyed by the CSV column names, status, stop_time."""
