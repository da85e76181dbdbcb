"""The binding's own safety (docs/python.md): wrong argument types.

Run by ctest with the rest of tests/python (PYTHONPATH=build/python).
"""

import os
from pathlib import Path

import pytest

import pedgait

SOURCE = Path(os.environ.get("PEDGAIT_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def walker():
    return pedgait.load_robot(str(SOURCE / "robots" / "hexapod-walker.yaml"))



# ---- wrong types are TypeErrors


def test_wrong_argument_types_raise_type_error():
    robot = pedgait.chariot3()
    p = pedgait.Planner(robot, "trot")
    for bad in (None, 3, 0.5, ["trot"]):
        with pytest.raises(TypeError):
            p.request_gait(bad)  # was RuntimeError: Unable to cast Python instance ...
        with pytest.raises(TypeError):
            pedgait.Planner(robot, bad)
    with pytest.raises(TypeError):
        p.set_state(None)
    with pytest.raises(TypeError):
        p.update(None, 0.0)
    with pytest.raises(TypeError):
        p.run_commands(None)
    with pytest.raises(TypeError):
        pedgait.gait(None, robot)
    # a gait file as a path works as its name does
    hexapod = walker()
    q = pedgait.Planner(hexapod, SOURCE / "gaits" / "hexapod-ripple.yaml")
    q.request_gait(SOURCE / "gaits" / "tripod-by-names.yaml")
    assert q.gait_change_pending
    p.request_gait("pace")
    assert p.gait_change_pending
