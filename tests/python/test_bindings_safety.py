"""The binding's own safety (docs/python.md, "States"): a State edited in place, and wrong
argument types.

Run by ctest with the rest of tests/python (PYTHONPATH=build/python).
"""

import gc
import os
from pathlib import Path

import pytest

import pedgait

SOURCE = Path(os.environ.get("PEDGAIT_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def walker():
    return pedgait.load_robot(str(SOURCE / "robots" / "hexapod-walker.yaml"))



# ---- a State edited in place


def test_a_state_edited_in_place_keeps_the_edit():
    robot = pedgait.chariot3()
    p = pedgait.Planner(robot, "trot")
    for _ in range(40):
        p.update(0.3, 0.0)
    s = p.state()
    h = s.legs[0].height
    s.legs[0].height = h + 0.01  # was lost: each read of s.legs was a new list of copies
    assert s.legs[0].height == h + 0.01
    s.legs[-1].swing_speed_factor = 0.5
    assert s.legs[3].swing_speed_factor == 0.5
    assert len(s.legs) == 4 and [l.phase for l in s.legs] == [l.phase for l in p.state().legs]
    with pytest.raises(IndexError):
        s.legs[4]
    # the edit reaches the planner: a foot far outside its sector is refused by name
    s.legs[0].foot = (5.0, 5.0)
    with pytest.raises(pedgait.ConfigError) as e:
        pedgait.Planner(robot, "trot").set_state(s)
    assert e.value.field == "state.legs.FL.foot"
    # a leg replaced in place, and the whole list assigned, as before
    good = p.state()
    s.legs[0] = good.legs[0]
    assert s.legs[0].foot == good.legs[0].foot
    s.legs[0].height = good.legs[0].height
    pedgait.Planner(robot, "trot").set_state(s)
    s.legs = [good.legs[k] for k in range(4)]
    assert [l.foot for l in s.legs] == [l.foot for l in good.legs]
    with pytest.raises(ValueError):
        s.legs = [good.legs[0]]
    # a leg read from a state keeps the state alive
    leg = p.state().legs[1]
    gc.collect()
    assert leg.foot == good.legs[1].foot
    # the legs and the state stay distinct from the planner's own
    s.legs[1].height = 0.3
    assert p.state().legs[1].height != 0.3


def test_returning_edited_in_place():
    robot = pedgait.chariot3()
    s = pedgait.Planner(robot, "trot").state()
    assert s.returning == [] and len(s.returning) == 0
    s.returning.append(3)  # was lost as well
    s.returning.append(0)
    assert s.returning == [0, 3] and list(s.returning) == [0, 3]
    assert 3 in s.returning and 1 not in s.returning and s.returning[1] == 3
    s.returning.remove(3)
    assert s.returning == [0]
    with pytest.raises(ValueError):
        s.returning.remove(2)
    with pytest.raises(ValueError):
        s.returning.append(4)  # no leg 4
    s.returning.extend([1, 2])
    assert s.returning == [0, 1, 2]
    s.returning.clear()
    assert s.returning == []
    s.returning = [1, 2]
    assert s.returning == [1, 2] and repr(s.returning) == "[1, 2]"
    with pytest.raises(ValueError):
        s.returning = [7]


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
