"""The binding's own safety (docs/python.md, "Threads" and "States"): one planner shared by
threads, a State edited in place, and wrong argument types.

Run by ctest with the rest of tests/python (PYTHONPATH=build/python).
"""

import gc
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import pedgait

SOURCE = Path(os.environ.get("PEDGAIT_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def walker():
    return pedgait.load_robot(str(SOURCE / "robots" / "hexapod-walker.yaml"))


def commands(n, seed=1):
    rng = np.random.default_rng(seed)
    return rng.uniform([-0.6, -1.0], [0.6, 1.0], size=(n, 2))


# ---- one planner, many threads: the calls take turns


def test_two_threads_running_one_planner_take_turns():
    # Each thread runs the same commands on the same planner a few times: taking turns, every
    # call gives one of the outputs of the same calls made one after the other, and the planner
    # ends where 2 * rounds runs in a row end. Without the guard the two loops ran on one
    # planner at once (undefined behaviour: mixed outputs, feet outside their sectors).
    robot = walker()
    cmds = commands(4000)
    rounds = 6
    alone = pedgait.Planner(robot, "tripod")
    want = [alone.run_commands(cmds) for _ in range(2 * rounds)]
    p = pedgait.Planner(robot, "tripod")
    got = []
    barrier = threading.Barrier(2)

    def work():
        barrier.wait()
        for _ in range(rounds):
            got.append(p.run_commands(cmds))

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(got) == 2 * rounds
    # the k-th call to finish is the k-th call made in a row (append runs with the GIL, after the
    # call has let go of the planner, so the order of `got` may swap neighbours: match each)
    left = list(range(2 * rounds))
    for d in got:
        k = next((k for k in left if all(np.array_equal(d[c], want[k][c], equal_nan=True)
                                          for c in d)), None)
        assert k is not None, "a call's output is none of the sequential ones"
        left.remove(k)
    sa, sp = alone.state(), p.state()
    for a, b in zip(sa.legs, sp.legs):
        assert (a.phase, a.foot, a.height) == (b.phase, b.foot, b.height)
    pedgait.Planner(robot, "tripod").set_state(sp)  # a state the planner can be in


def test_other_calls_during_run_commands_leave_a_valid_state():
    # update, state, request_gait and the properties from two other threads while run_commands
    # runs: the state stays one the planner can be in (before: ConfigError "state.legs.L2.foot:
    # lies outside the leg's sector" after 2 of 4 trials); then set_state and reset the same way
    robot = walker()
    cmds = commands(20000, seed=2)
    tripod = pedgait.gait("tripod", robot)
    for trial in range(4):
        p = pedgait.Planner(robot, "tripod")
        p.run_commands(cmds[:300])
        s0 = p.state()
        stop = threading.Event()
        errors = []

        def hammer(k):
            try:
                while not stop.is_set():
                    if k == 0:
                        p.update(0.3, 0.5)
                        p.gait_name, p.gait_change_pending, p.robot, p.cycle_time
                        p.request_gait(tripod)  # the gait in force: s0 stays a valid state
                    elif k == 1:
                        p.update(-0.2, 0.1)
                        p.state()
                    elif k == 2:
                        p.set_state(s0)
                        p.reset()
            except Exception as e:  # pragma: no cover - reported below
                errors.append(e)

        threads = [threading.Thread(target=hammer, args=(k,)) for k in (0, 1)]
        for t in threads:
            t.start()
        for _ in range(3):
            p.run_commands(cmds)
        stop.set()
        for t in threads:
            t.join()
        assert not errors, errors
        pedgait.Planner(robot, "tripod").set_state(p.state())
        stop.clear()
        t = threading.Thread(target=hammer, args=(2,))
        t.start()
        p.run_commands(cmds)
        stop.set()
        t.join()
        assert not errors, errors
        pedgait.Planner(robot, "tripod").set_state(p.state())


def test_a_call_waiting_for_the_planner_lets_python_run():
    # While run_commands holds the planner in one thread, update() from a second thread waits
    # for it, and waits without the GIL: the main thread keeps running Python meanwhile. The
    # waiting update runs after the whole run, as it would in a row.
    robot = pedgait.chariot3()
    cmds = commands(150_000, seed=3)
    p = pedgait.Planner(robot, "trot")
    got = {}
    started = threading.Event()

    def run():
        started.set()
        got["run"] = p.run_commands(cmds)

    def step():
        got["update"] = p.update(0.2, 0.0).limited

    a = threading.Thread(target=run)
    a.start()
    started.wait()
    time.sleep(0.1)  # run_commands has the planner by now
    b = threading.Thread(target=step)
    b.start()
    count = 0
    while b.is_alive():
        count += 1
    a.join()
    b.join()
    assert count > 10_000, count
    # the update came after the whole run (before: in the middle of it, another output)
    q = pedgait.Planner(robot, "trot")
    assert np.array_equal(got["run"]["foot"], q.run_commands(cmds)["foot"])
    assert got["update"] == q.update(0.2, 0.0).limited
    assert [l.foot for l in p.state().legs] == [l.foot for l in q.state().legs]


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
    # the message names the index as given (legs[-5] said "no leg -1", the index after counting
    # from the end)
    with pytest.raises(IndexError, match=r"no leg -5$"):
        s.legs[-5]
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


def test_paths_may_be_path_objects(tmp_path):
    # the functions that read or write files take a str or an os.PathLike alike (they took only
    # str: a pathlib.Path was a TypeError); each result is the one the str gives
    robot_file = SOURCE / "robots" / "hexapod-walker.yaml"
    assert pedgait.load_robot(robot_file).name == pedgait.load_robot(str(robot_file)).name
    hexapod = pedgait.load_robot(robot_file)
    ripple = SOURCE / "gaits" / "hexapod-ripple.yaml"
    assert pedgait.gait(ripple, hexapod).name == pedgait.gait(str(ripple), hexapod).name
    assert pedgait.gait("tripod", hexapod).name == "tripod"
    scenario = tmp_path / "s.yaml"
    scenario.write_text("name: s\nduration: 1\ncommands:\n  - [0, 0.2, 0]\n  - [1, 0.2, 0]\n")
    out = tmp_path / "out"
    r = pedgait.run(gait="trot", scenario=scenario, out=out, figures=False)
    assert r.dir == str(out)
    assert (out / "log.csv").is_file()
    again = pedgait.run(gait="trot", scenario=str(scenario))
    assert np.array_equal(r.log["v"], again.log["v"])
    assert np.array_equal(pedgait.read_log(out)["v"], pedgait.read_log(str(out))["v"])
    w = pedgait.run(gait=ripple, robot=robot_file, scenario=scenario)
    assert w.gait == pedgait.gait(ripple, hexapod).name


# ---- pickling: protocols 0 and 1 aborted the interpreter


def test_every_pickle_protocol_gives_a_copy_or_a_type_error():
    # protocols 0 and 1, and a bare __reduce__(), went through pybind11's base class, whose
    # making aborted the interpreter (std::terminate): run in a process of its own, so that an
    # abort fails this test instead of ending the test run
    script = """
import copy, pickle, pedgait as pg
robot = pg.chariot3()
planner = pg.Planner(robot, "trot")
out = planner.update(0.2, 0.1)
bench = pg.Bench(count=1, duration=1.0, gaits=["trot"])
result = bench.run_job(0)
copies = {"Bench": lambda b: b.job_count, "JobResult": lambda r: r.as_dict(), "Result": int}
for obj in (robot, planner, out, planner.state(), pg.gait("trot", robot), bench, result,
            pg.Result.OK):
    name = type(obj).__name__
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        try:
            again = pickle.loads(pickle.dumps(obj, protocol=protocol))
        except TypeError:
            assert name not in copies, (name, protocol)
        else:
            assert copies[name](again) == copies[name](obj), (name, protocol)
    for make in (lambda o: o.__reduce__(), copy.copy):
        try:
            make(obj)
        except TypeError:
            assert name not in copies, name
print("done")
"""
    env = dict(os.environ)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env,
                          timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == "done"
