"""pedgait: real-time gait planning of leg-wheel robots with the predictive event-driven method.

The planner, the simulations and the logs from Python and NumPy (docs/python.md)::

    import pedgait
    robot = pedgait.chariot3()
    planner = pedgait.Planner(robot, pedgait.gait("trot", robot))
    out = planner.update(0.3, 0.1)
    out.limited, out.legs[0].phase
"""

from . import _pedgait
from ._pedgait import (
    JOINTS,
    PHASES,
    ConfigError,
    Gait,
    LegOutput,
    LegState,
    LegStates,
    Output,
    Planner,
    Result,
    ReturningLegs,
    Robot,
    Run,
    State,
    __version__,
    builtin_gaits,
    chariot3,
    gait,
    load_robot,
    read_log,
    run,
)

# the benchmark in pieces (built with the baselines)
if hasattr(_pedgait, "Bench"):
    from ._pedgait import Bench, JobResult  # noqa: F401

__all__ = [
    "JOINTS",
    "PHASES",
    "ConfigError",
    "Gait",
    "LegOutput",
    "LegState",
    "LegStates",
    "Output",
    "Planner",
    "Result",
    "ReturningLegs",
    "Robot",
    "Run",
    "State",
    "__version__",
    "builtin_gaits",
    "chariot3",
    "gait",
    "load_robot",
    "read_log",
    "run",
]
if hasattr(_pedgait, "Bench"):
    __all__ += ["Bench", "JobResult"]
