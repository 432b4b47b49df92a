"""Type stubs of tmbs._core, the compiled core of the tmbs package (python/src): the functions of
the tmbs commands on NumPy arrays, their results as dicts keyed by the commands' CSV columns.
The package's functions (tmbs.lengths, ...) check the arguments before they call these."""

from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
LENGTHS_NOT_FINITE: str
MAX_ROW_THREADS: int

Array = npt.NDArray[Any]
Pair = Union[Tuple[float, float], str, None]

class ConfigError(ValueError): ...

class Platform:
    @staticmethod
    def default() -> Platform: ...
    @staticmethod
    def from_toml(path: str) -> Platform: ...
    @property
    def base_joints(self) -> npt.NDArray[np.float64]: ...
    @property
    def platform_joints(self) -> npt.NDArray[np.float64]: ...
    @property
    def hgt(self) -> float: ...
    @property
    def dneutral(self) -> float: ...
    @property
    def stroke(self) -> Optional[Tuple[float, float]]: ...
    @property
    def inertia(self) -> npt.NDArray[np.float64]: ...
    @property
    def mass_menu(self) -> float: ...
    @property
    def mass_dynamics(self) -> float: ...
    @property
    def gravity(self) -> float: ...

def lengths(poses: Array, platform: Optional[Platform] = None, *, degrees: bool = False,
            stroke: Pair = None) -> Union[npt.NDArray[np.float64], dict[str, Any]]: ...
def forward(lengths: Array, platform: Optional[Platform] = None, warm: bool = True,
            tolerance: Union[float, Array] = 1e-12, max_iterations: int = 100,
            iterations: Optional[int] = None, solver: str = "fast",
            initial_guess: Optional[Array] = None, certify: bool = True, *,
            degrees: bool = False, threads: int = 1) -> dict[str, Any]: ...
def assemblies(lengths: Array, platform: Optional[Platform] = None, *,
               degrees: bool = False) -> Any: ...
def wrench(poses: Array, forces: Array, platform: Optional[Platform] = None,
           weight: bool = False, *, degrees: bool = False) -> dict[str, Any]: ...
def rates(poses: Array, rates: Array, platform: Optional[Platform] = None, *,
          degrees: bool = False) -> dict[str, Any]: ...
def jacobian(pose: Array, platform: Optional[Platform] = None, *,
             degrees: bool = False) -> dict[str, Any]: ...
def hold(pose: Optional[Array] = None, platform: Optional[Platform] = None, *,
         degrees: bool = False) -> dict[str, Any]: ...
def simulate(*, forces: Optional[Array] = None, end_time: float = 5.0, interval: float = 0.05,
             pose: Optional[Array] = None, rates: Optional[Array] = None,
             gyroscopic: bool = True, integrator: str = "dopri5", step: float = 1e-3,
             rtol: float = 1e-10, atol: float = 1e-10, max_euy: float = 89.9,
             stroke: Pair = None, d_matrix: bool = False, platform: Optional[Platform] = None,
             degrees: bool = False) -> dict[str, Any]: ...
def trajectory(T: Array, poses: Array, rates: Optional[Array] = None,
               accelerations: Optional[Array] = None, platform: Optional[Platform] = None, *,
               stroke: Pair = None, max_speed: Optional[float] = None,
               max_acceleration: Optional[float] = None, force: Pair = None, smooth: int = 0,
               from_poses: bool = False, gyroscopic: bool = True,
               degrees: bool = False) -> dict[str, Any]: ...
def workspace(*, pose: Optional[Array] = None, stroke: Pair = None,
              max_speed: Optional[float] = None, force: Pair = None, slices: bool = False,
              levels: Union[Sequence[float], str, None] = None, rays: Optional[int] = None,
              grid: Optional[int] = None, cells: Optional[int] = None,
              platform: Optional[Platform] = None, degrees: bool = False) -> dict[str, Any]: ...
def servo(*, step: Any = None, sine: Any = None, command: Any = None,
          sweep: Optional[str] = None, control: str = "decoupled",
          feedforward: Optional[str] = None, integral: bool = False, frequency: float = 5.0,
          damping: float = 0.7, actuator: str = "ideal", actuator_bandwidth: float = 20.0,
          force: Pair = None, end_time: float = 2.0, interval: float = 0.005,
          rtol: float = 1e-10, atol: float = 1e-10, from_hz: float = 0.5, to_hz: float = 50.0,
          points: int = 25, amplitude: float = 0.01, config: Optional[str] = None,
          platform: Optional[Platform] = None, degrees: bool = False,
          pressure_feedback: Optional[float] = None,
          velocity_feedforward: Optional[float] = None) -> dict[str, Any]: ...
def replay(T: Array, target: Array, *, tolerance: float = 0.02, gain: float = 0.6,
           gain_cap: float = 10.0, iterations: int = 8, band: float = 0.0, period: float = 12.0,
           stroke: Pair = None, max_speed: Optional[float] = None,
           max_acceleration: Optional[float] = None, control: str = "decoupled",
           feedforward: Optional[str] = None, integral: bool = False, frequency: float = 5.0,
           damping: float = 0.7, actuator: str = "ideal", actuator_bandwidth: float = 20.0,
           force: Pair = None, rtol: float = 1e-07, atol: float = 1e-07,
           config: Optional[str] = None, platform: Optional[Platform] = None,
           degrees: bool = False, pressure_feedback: Optional[float] = None,
           velocity_feedforward: Optional[float] = None) -> dict[str, Any]: ...
def hydraulics(poses: Optional[Array], config: str, *,
               degrees: bool = False) -> dict[str, Any]: ...
def sine_limits(frequency: float, poses: Optional[Array], config: str, *,
                degrees: bool = False, control: str = "decoupled",
                feedforward: Optional[str] = None, integral: bool = False,
                loop_frequency: float = 5.0, damping: float = 0.7, actuator: str = "ideal",
                actuator_bandwidth: float = 20.0, pressure_feedback: Optional[float] = None,
                velocity_feedforward: Optional[float] = None) -> dict[str, Any]: ...
def workspace_modes(pose: Optional[Array], config: str, *, degrees: bool = False,
                    grid: int = 5, span: Optional[Array] = None) -> dict[str, Any]: ...
def envelope(dof: str, from_hz: float, to_hz: float, points: int, pose: Optional[Array],
             config: str, *, degrees: bool = False, control: str = "decoupled",
             feedforward: Optional[str] = None, integral: bool = False,
             loop_frequency: float = 5.0, damping: float = 0.7, actuator: str = "ideal",
             actuator_bandwidth: float = 20.0, pressure_feedback: Optional[float] = None,
             velocity_feedforward: Optional[float] = None) -> dict[str, Any]: ...
def size(dof: str, amplitude: float, frequency: float, pose: Optional[Array],
         mode_ratio: float, config: str, *, degrees: bool = False,
         dead_volume: float = 0.2) -> dict[str, Any]: ...
