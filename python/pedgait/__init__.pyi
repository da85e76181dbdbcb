"""Type stubs of pedgait (docs/python.md)."""

from enum import Enum
from os import PathLike
from typing import Any, Iterable, Iterator, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str
JOINTS: tuple[str, str, str]
"""The joints of a leg (hip_yaw, hip_pitch, knee): NAME_hip_yaw ... in log.csv, the URDF, the MCAP."""
PHASES: tuple[str, str, str, str]
"""The phases of a leg, in the order of run_commands()'s phase codes."""

class ConfigError(ValueError):
    """Bad input; the message names the file, line and field as the command line does."""

    file: Optional[str]
    line: Optional[int]
    field: Optional[str]

class Result(Enum):
    """The result code of a planner cycle."""

    OK = 0
    NON_FINITE_COMMAND = 1

class Robot:
    """A leg-wheel robot (robots/*.yaml)."""

    @property
    def name(self) -> str: ...
    @property
    def leg_count(self) -> int: ...
    @property
    def leg_names(self) -> list[str]: ...
    @property
    def wheel_count(self) -> int: ...
    @property
    def cycle_time(self) -> float:
        """Planner cycle [s]."""
    @property
    def max_speed(self) -> float: ...
    @property
    def max_yaw_rate(self) -> float: ...

def chariot3() -> Robot:
    """The built-in Chariot III (four legs, two wheels)."""

def load_robot(path: str | PathLike[str]) -> Robot:
    """A robot from a YAML file; ConfigError names the file, line and field."""

class Gait:
    """A gait of a robot."""

    @property
    def name(self) -> str: ...
    @property
    def free(self) -> bool: ...
    @property
    def leg_count(self) -> int: ...
    @property
    def group_count(self) -> int: ...
    @property
    def max_returning(self) -> int: ...
    @property
    def min_stability_margin(self) -> float: ...
    @property
    def groups(self) -> list[list[int]]:
        """The legs of each group, by index."""

def gait(name: str | PathLike[str], robot: Robot) -> Gait:
    """A built-in gait (creep, trot, pace, free; tripod, wave for six legs) or a gait file."""

def builtin_gaits(robot: Robot) -> list[str]:
    """The built-in gait names of a robot."""

class LegOutput:
    """One leg in one cycle."""

    @property
    def name(self) -> str: ...
    @property
    def phase(self) -> str:
        """support, lifting, swinging or placing."""
    @property
    def foot(self) -> tuple[float, float, float]:
        """Foot target (x, y, z), body frame, z above the ground [m]."""
    @property
    def joints(self) -> tuple[float, float, float]:
        """Joint angles of the foot target [rad]."""
    @property
    def joint_names(self) -> tuple[str, str, str]:
        """NAME_hip_yaw, NAME_hip_pitch, NAME_knee, as in log.csv, the URDF and the MCAP."""
    @property
    def joints_reachable(self) -> bool: ...
    @property
    def time_to_limit(self) -> float:
        """t_m [s] (support; inf without a limit)."""
    @property
    def lnorm(self) -> float:
        """l / l_max (support)."""
    @property
    def l(self) -> float: ...
    @property
    def l_max(self) -> float: ...
    @property
    def crt(self) -> float:
        """C_rt of the current or last return."""
    @property
    def target(self) -> tuple[float, float]:
        """Target landing point x_d, body frame [m]."""
    @property
    def events(self) -> list[str]:
        """This cycle's events: lift, swing, place, touchdown, ..."""

class Output:
    """The planner's output of one cycle."""

    @property
    def result(self) -> Result: ...
    @property
    def limited(self) -> tuple[float, float]:
        """The limited twist (v [m/s], w [rad/s]) executed in the cycle."""
    @property
    def scale(self) -> float: ...
    @property
    def limit_reason(self) -> str:
        """none, absolute_bound, workspace, acceleration or stability."""
    @property
    def limiting_leg(self) -> Optional[str]: ...
    @property
    def lift_by(self) -> Optional[str]:
        """The leg whose prediction set this cycle's lift off."""
    @property
    def lift_why(self) -> Optional[str]:
        """chain, first_in_line, at_limit, may_not_wait, idle or make_room."""
    @property
    def gait_changed(self) -> bool: ...
    @property
    def legs(self) -> list[LegOutput]: ...

class LegState:
    """One leg of a planner state (a State's own when read from State.legs)."""

    phase: str
    foot: tuple[float, float]
    height: float
    swing_speed_factor: float
    swing_elapsed: float
    lifted_again: bool
    put_down_short: bool
    def __init__(self) -> None: ...

class LegStates:
    """State.legs: the State's own legs, in the robot's order. An edit changes the State:
    ``s.legs[0].height = 0.1``, ``s.legs[1] = leg``; a leg read keeps its State alive."""

    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> LegState: ...
    def __setitem__(self, i: int, leg: LegState) -> None: ...
    def __iter__(self) -> Iterator[LegState]: ...

class ReturningLegs:
    """State.returning: the legs of the return in progress by index, ascending. Edits change the
    State; it compares equal to the list of the same indices."""

    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> int: ...
    def __iter__(self) -> Iterator[int]: ...
    def __contains__(self, leg: object) -> bool: ...
    def __eq__(self, other: object) -> bool: ...
    def append(self, leg: int) -> None:
        """Adds a leg (ValueError for no such leg)."""
    def remove(self, leg: int) -> None:
        """Removes a leg (ValueError when it is not returning)."""
    def extend(self, legs: Iterable[int]) -> None: ...
    def clear(self) -> None: ...

class State:
    """Everything update() changes, as plain data; its legs and returning legs are edited in
    place (views of the State, assigned whole as well)."""

    @property
    def leg_count(self) -> int: ...
    @property
    def legs(self) -> LegStates: ...
    @legs.setter
    def legs(self, legs: Sequence[LegState]) -> None: ...
    @property
    def returning(self) -> ReturningLegs: ...
    @returning.setter
    def returning(self, legs: Iterable[int]) -> None: ...
    lift_pending: bool
    swing_elapsed: float
    hedge_left: float
    since_turn: float
    @property
    def executed(self) -> tuple[float, float]: ...

class Planner:
    """The PEDM planner of a robot and gait; update() once per cycle. Threads may share one:
    its calls take turns (a call waits for a running one with the GIL released)."""

    def __init__(
        self,
        robot: Robot,
        gait: Union[Gait, str, PathLike[str]],
        *,
        rules: str = "improved",
        touchdown_from_contact: bool = False,
        touchdown_depth: float = 0.03,
        lift_tolerance: float = 1e-7,
        max_acceleration: float = 0.0,
        max_yaw_acceleration: float = 0.0,
        max_swing_time: float = 0.0,
        hedge_fraction: float = 0.25,
        hedge_fraction_by_turns: float = 0.15,
        hedge_window: float = 6.0,
        slow_hedge_speed: float = 0.15,
    ) -> None: ...
    def update(self, v: float, w: float, contact: Optional[Sequence[bool]] = None) -> Output:
        """One cycle; a non-finite command returns Result.NON_FINITE_COMMAND."""
    def run_commands(
        self, commands: npt.ArrayLike, contact: Optional[npt.ArrayLike] = None
    ) -> dict[str, np.ndarray]:
        """One cycle per row of an N x 2 array of commands, the GIL released."""
    def state(self) -> State: ...
    def set_state(self, state: State) -> None: ...
    def request_gait(self, gait: Union[Gait, str, PathLike[str]]) -> None:
        """Another gait, taking effect once no leg is in the air; TypeError for another type."""
    def reset(self) -> None: ...
    @property
    def gait_name(self) -> str: ...
    @property
    def gait_change_pending(self) -> bool: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def leg_names(self) -> list[str]: ...
    @property
    def cycle_time(self) -> float: ...
    @property
    def return_time_bound(self) -> float: ...

class Run:
    """A simulated run."""

    @property
    def log(self) -> dict[str, np.ndarray]:
        """log.csv as a dict of NumPy arrays by column."""
    @property
    def summary(self) -> dict[str, Any]:
        """summary.json as a dict."""
    @property
    def gait(self) -> str: ...
    @property
    def scenario(self) -> str: ...
    @property
    def simulator(self) -> str: ...
    @property
    def dir(self) -> Optional[str]: ...

def run(
    *,
    gait: Optional[str | PathLike[str]] = None,
    scenario: str | PathLike[str],
    sim: str = "kinematic",
    robot: Optional[str | PathLike[str]] = None,
    rules: str = "improved",
    out: Optional[str | PathLike[str]] = None,
    figures: bool = True,
    terrain: str = "flat",
    seed: int = 1,
    bump_height: float = 0.03,
    max_acceleration: Optional[float] = None,
    max_yaw_acceleration: Optional[float] = None,
) -> Run:
    """A run as `pedgait run` makes it, the GIL released."""

def read_log(path: str | PathLike[str]) -> dict[str, np.ndarray]:
    """A run folder's log.csv (or the file) as a dict of NumPy arrays by column."""

class JobResult:
    """The numbers of one run that the benchmark's table pools (picklable)."""

    @property
    def distance(self) -> float: ...
    @property
    def stops(self) -> int: ...
    @property
    def spikes(self) -> int: ...
    def as_dict(self) -> dict[str, float]: ...

class Bench:
    """`pedgait bench-gaits` in pieces (picklable): the same options make the same jobs."""

    def __init__(
        self,
        *,
        gaits: Optional[Sequence[str]] = None,
        count: int = 100,
        seed: int = 1,
        duration: float = 60.0,
        rules: str = "both",
        robot: Optional[str] = None,
        scenarios: Optional[str] = None,
        paper_scenarios: bool = True,
        sim: str = "kinematic",
        terrain: str = "flat",
        terrain_seed: int = 1,
        terrain_seeds: int = 1,
        bump_height: float = 0.03,
        solver_iterations: int = 10,
    ) -> None:
        """The options of `pedgait bench-gaits`; sim="ode" runs the physics simulation on
        terrain seeds terrain_seed .. terrain_seed + terrain_seeds - 1 (rough terrain)."""
    @property
    def job_count(self) -> int: ...
    @property
    def gaits(self) -> list[str]:
        """The table's rows, in order."""
    def job(self, j: int) -> tuple[str, str, str]:
        """(gait row, set, scenario) of job j."""
    def job_terrain_seed(self, j: int) -> int:
        """The terrain seed of job j."""
    def run_job(self, j: int) -> JobResult:
        """Runs job j, the GIL released."""
    def markdown(self, results: Sequence[JobResult]) -> str:
        """The table of bench-gaits from every job's result, in job order."""
    def csv(self, results: Sequence[JobResult]) -> str: ...
