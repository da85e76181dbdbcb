"""pedgait: real-time gait planning of leg-wheel robots with the predictive event-driven method.

The planner, the simulations and the logs from Python and NumPy (docs/python.md)::

    import pedgait
    robot = pedgait.chariot3()
    planner = pedgait.Planner(robot, pedgait.gait("trot", robot))
    out = planner.update(0.3, 0.1)
    out.limited, out.legs[0].phase
"""

import copyreg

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


# Pickle protocols 0 and 1 (and a bare __reduce__()) copy an object through its first built-in
# base, which for these classes is pybind11's own: making one aborts the interpreter. Every class
# of the module is pickled with protocol 2 at least, which takes the class's own pickle support
# where it has one (Bench, JobResult) and raises TypeError where it has none.
def _reduce_ex(self, protocol):
    return object.__reduce_ex__(self, max(protocol, 2))


def _reduce(self):
    # protocol 2's reduction (object.__reduce_ex__ would call this __reduce__ again)
    cls = type(self)
    # object.__getstate__ is there from Python 3.11 on
    if getattr(cls, "__getstate__", None) is getattr(object, "__getstate__", None):
        raise TypeError(f"cannot pickle '{cls.__module__}.{cls.__qualname__}' object")
    return copyreg.__newobj__, (cls,), self.__getstate__()


for _name in dir(_pedgait):
    _cls = getattr(_pedgait, _name)
    if isinstance(_cls, type) and _cls.__module__.startswith("pedgait") and not issubclass(
        _cls, BaseException
    ):
        _cls.__reduce_ex__ = _reduce_ex
        _cls.__reduce__ = _reduce
del _name, _cls
