"""Tests of the Python module pedgait (docs/python.md), run by ctest with PYTHONPATH=build/python.

The reference is the C++ command-line tool (PEDGAIT_BIN): its log.csv of the same run, cell for
cell; nothing of the planner is re-derived here.
"""

import csv
import math
import os
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

import pedgait

SOURCE = Path(os.environ.get("PEDGAIT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BIN = os.environ.get("PEDGAIT_BIN", str(SOURCE / "build" / "app" / "pedgait"))
PHASES = list(pedgait.PHASES)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def cell(text):
    """A log.csv cell as the C++ side wrote it: empty in the air, inf without a limit."""
    return math.nan if text == "" else float(text)


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def random_scenario(tmp_path, seed, duration=60):
    p = tmp_path / f"r{seed}.yaml"
    p.write_text(f"name: r{seed}\nrandom:\n  seed: {seed}\n  duration: {duration}\n")
    return p


def cli_run(tmp_path, gait, scenario, robot=None, rules="improved"):
    out = tmp_path / f"cli-{gait}-{Path(scenario).stem}-{rules}"
    cmd = [BIN, "run", "--gait", gait, "--scenario", str(scenario), "--out", str(out),
           "--no-figures", "--rules", rules]
    if robot:
        cmd += ["--robot", str(robot)]
    subprocess.run(cmd, check=True, capture_output=True)
    return out


# ---- the API of the issue, names fixed


def test_robots_and_gaits():
    robot = pedgait.chariot3()
    assert robot.name == "Chariot III"
    assert robot.leg_names == ["FL", "FR", "HL", "HR"]
    assert robot.cycle_time == pytest.approx(0.03)
    hexapod = pedgait.load_robot(str(SOURCE / "robots" / "hexapod-walker.yaml"))
    assert hexapod.leg_names == ["L1", "R1", "L2", "R2", "L3", "R3"]
    assert hexapod.wheel_count == 0
    trot = pedgait.gait("trot", robot)
    # trot's diagonal pairs: {FL, HR} and {FR, HL}
    assert sorted(map(sorted, trot.groups)) == [[0, 3], [1, 2]]
    assert pedgait.gait("free", robot).free
    assert pedgait.gait("free", robot).max_returning == 2
    assert "tripod" in pedgait.builtin_gaits(hexapod)
    assert issubclass(pedgait.ConfigError, ValueError)


def test_update_gives_the_output_of_a_cycle():
    robot = pedgait.chariot3()
    planner = pedgait.Planner(robot, pedgait.gait("trot", robot))
    out = planner.update(0.3, 0.1)
    assert out.result == pedgait.Result.OK
    v, w = out.limited
    # the limited twist keeps the command's turning centre and does not exceed it
    assert 0 < v <= 0.3 and 0 < w <= 0.1
    assert v * 0.1 == pytest.approx(w * 0.3)
    assert out.scale == pytest.approx(v / 0.3)
    assert len(out.legs) == 4
    leg = out.legs[0]
    assert leg.name == "FL" and leg.phase in PHASES
    assert len(leg.foot) == 3 and len(leg.joints) == 3
    # a gait by name works as well as a Gait
    assert pedgait.Planner(robot, "pace").gait_name == "pace"


def test_a_nan_command_returns_the_result_code_and_never_raises():
    robot = pedgait.chariot3()
    planner = pedgait.Planner(robot, "trot")
    planner.update(0.2, 0.0)
    for bad in [(math.nan, 0.0), (0.1, math.inf), (-math.inf, math.nan)]:
        out = planner.update(*bad)
        assert out.result == pedgait.Result.NON_FINITE_COMMAND
        assert out.limited == (0.0, 0.0)
        assert all(math.isfinite(x) for leg in out.legs for x in leg.foot)
    cmds = np.array([[0.2, 0.0], [math.nan, 0.0], [0.2, 0.1]])
    d = planner.run_commands(cmds)
    assert list(d["result"]) == [0, 1, 0]
    assert np.isfinite(d["foot"]).all()


def test_state_round_trip_and_set_state_errors():
    robot = pedgait.chariot3()
    a = pedgait.Planner(robot, "trot")
    cmds = np.column_stack([0.25 * np.sin(np.arange(400) / 30.0), 0.3 * np.cos(np.arange(400) / 50.0)])
    a.run_commands(cmds[:200])
    s = a.state()
    b = pedgait.Planner(robot, "trot")
    b.set_state(s)
    ra, rb = a.run_commands(cmds[200:]), b.run_commands(cmds[200:])
    for k in ra:
        assert np.array_equal(ra[k], rb[k], equal_nan=True), k
    # a foot far outside its sector: the field is named
    legs = s.legs
    legs[0].foot = (5.0, 5.0)
    s.legs = legs
    with pytest.raises(pedgait.ConfigError) as e:
        b.set_state(s)
    assert e.value.field == "state.legs.FL.foot"
    assert "state.legs.FL.foot" in str(e.value)


def test_a_free_gait_planner_restored_from_a_state_goes_on_bit_for_bit():
    # commands held for 40 cycles: the support feet's trajectories are carried across cycles, and
    # a state without them made the free gait's restored planner part from the original
    robot = pedgait.chariot3()
    rng = np.random.default_rng(5)
    cmds = np.repeat(np.column_stack([rng.uniform(-0.4, 0.4, 40), rng.uniform(-0.6, 0.6, 40)]),
                     40, axis=0)
    for cut in (517, 893, 1201):
        a = pedgait.Planner(robot, "free")
        a.run_commands(cmds[:cut])
        s = a.state()
        assert any(leg.has_trajectory for leg in s.legs)
        assert all(leg.has_trajectory == (leg.phase == "support") for leg in s.legs)
        b = pedgait.Planner(robot, "free")
        b.set_state(s)
        ra, rb = a.run_commands(cmds[cut:]), b.run_commands(cmds[cut:])
        for k in ra:
            assert np.array_equal(ra[k], rb[k], equal_nan=True), (cut, k)


def test_hedged_landings_options_and_state():
    robot = pedgait.chariot3()
    p = pedgait.Planner(robot, "trot", hedge_fraction=0.3, hedge_window=2.0)
    p.update(0.2, 0.0)
    assert p.state().hedge_left == 0.0  # straight ahead from the start: no change of direction
    p.update(0.0, 0.5)  # a spin: the landings are hedged for the window
    assert p.state().hedge_left == 2.0
    for _ in range(10):
        p.update(0.0, 0.5)
    assert abs(p.state().hedge_left - (2.0 - 10 * 0.03)) < 1e-12
    # the clock of the free gait's put-down: restarted by the spin's turn, then counting up
    assert abs(p.state().since_turn - 10 * 0.03) < 1e-12
    s = p.state()
    s.hedge_left = 5.0  # beyond the window
    with pytest.raises(pedgait.ConfigError) as e:
        p.set_state(s)
    assert e.value.field == "state.hedge_left"
    for bad in ({"hedge_fraction": 1.0}, {"hedge_fraction_by_turns": -0.1}, {"hedge_window": -1.0},
                {"slow_hedge_speed": -0.1}, {"slow_hedge_speed": math.nan}):
        with pytest.raises(pedgait.ConfigError) as e:
            pedgait.Planner(robot, "trot", **bad)
        assert e.value.field == next(iter(bad))


def test_the_free_gait_at_a_slow_command_lands_nearer_the_centre():
    # straight ahead at 0.03 m/s, a fifth of slow_hedge_speed: every foot moves at 0.03 m/s, so the
    # targets lie a fifth of x_d's distance from c_i (algorithm.md §16, "Slow commands"); with
    # slow_hedge_speed=0 they are x_d, and with no command c_i
    robot = pedgait.chariot3()
    def targets(v, **options):
        p = pedgait.Planner(robot, "free", **options)
        for _ in range(5):
            out = p.update(v, 0.0)
        return [leg.target for leg in out.legs]
    hedged, plain, centre = targets(0.03), targets(0.03, slow_hedge_speed=0.0), targets(0.0)
    for h, x, c in zip(hedged, plain, centre):
        d = math.dist(x, c)
        assert d > 0.01
        assert abs(math.dist(h, c) - 0.2 * d) < 1e-12
        assert abs(math.dist(h, x) - 0.8 * d) < 1e-12


def test_request_gait_takes_over_once_the_legs_are_down():
    robot = pedgait.chariot3()
    p = pedgait.Planner(robot, "trot")
    for _ in range(30):
        p.update(0.3, 0.0)
    p.request_gait(pedgait.gait("pace", robot))
    changed = None
    for k in range(int(p.return_time_bound / p.cycle_time) + 2):
        if p.update(0.3, 0.0).gait_changed:
            changed = k
            break
    assert changed is not None and p.gait_name == "pace"
    with pytest.raises(pedgait.ConfigError):
        p.request_gait("tripod")  # a six-legged gait


def test_a_free_gait_foot_lifted_again_shows_in_events_and_state():
    # a backward curve, then a spin while the right pair is being put down (algorithm.md 16)
    robot = pedgait.chariot3()
    p = pedgait.Planner(robot, "free")
    for _ in range(235):
        p.update(-0.5, -0.3)
    out = p.update(0.0, 0.8)
    again = [leg.name for leg in out.legs if "lift_again" in leg.events]
    assert again == ["FR", "HR"]
    state = p.state()
    assert [leg.lifted_again for leg in state.legs] == [False, True, False, True]
    assert not any(leg.put_down_short for leg in state.legs)
    assert [leg.phase for leg in state.legs][1] == "lifting"
    q = pedgait.Planner(robot, "free")
    q.set_state(state)
    assert q.state().legs[1].lifted_again


def test_contact_flags():
    robot = pedgait.chariot3()
    p = pedgait.Planner(robot, "trot", touchdown_from_contact=True)
    out = p.update(0.2, 0.0, contact=[False, False, False, False])
    assert out.result == pedgait.Result.OK
    with pytest.raises(ValueError):
        p.update(0.2, 0.0, contact=[True, False])
    with pytest.raises(ValueError):
        p.run_commands(np.zeros((3, 3)))
    with pytest.raises(ValueError):
        p.run_commands(np.zeros((3, 2)), contact=np.zeros((2, 4), dtype=bool))


# ---- identical to the C++ planner, cycle by cycle


@pytest.mark.parametrize(
    "gait,robot,seed",
    [("creep", None, 1), ("trot", None, 2), ("pace", None, 3), ("free", None, 4),
     ("tripod", "hexapod-walker.yaml", 5), ("free", "hexapod-wheeled.yaml", 6)],
)
def test_cycle_by_cycle_as_the_cpp_planner(tmp_path, gait, robot, seed):
    robot_path = SOURCE / "robots" / robot if robot else None
    log_dir = cli_run(tmp_path, gait, random_scenario(tmp_path, seed, 30), robot_path)
    header, rows = read_csv(log_dir / "log.csv")
    col = {c: k for k, c in enumerate(header)}
    r = pedgait.load_robot(str(robot_path)) if robot_path else pedgait.chariot3()
    legs = r.leg_names
    p = pedgait.Planner(r, pedgait.gait(gait, r))
    commands = np.array([[cell(row[col["cmd_v"]]), cell(row[col["cmd_w"]])] for row in rows])
    for k, row in enumerate(rows):
        out = p.update(*commands[k])
        assert out.limited == (cell(row[col["v"]]), cell(row[col["w"]])), f"row {k}"
        assert out.scale == cell(row[col["scale"]])
        assert (out.lift_by or "") == row[col["lift_by"]]
        assert (out.lift_why or "") == row[col["lift_why"]]
        for leg in out.legs:
            n = leg.name
            assert leg.phase == row[col[n + "_phase"]], f"row {k} {n}"
            assert leg.foot == tuple(cell(row[col[n + c]]) for c in ("_x", "_y", "_z"))
            assert leg.joint_names == tuple(f"{n}_{j}" for j in pedgait.JOINTS)
            assert leg.joints == tuple(cell(row[col[j]]) for j in leg.joint_names)
            assert leg.crt == cell(row[col[n + "_crt"]])
            if leg.phase == "support":
                assert leg.lnorm == cell(row[col[n + "_lnorm"]])
                assert same(leg.time_to_limit, cell(row[col[n + "_tm"]]))
    # and the vectorised call from a fresh planner gives the same
    d = pedgait.Planner(r, gait).run_commands(commands)
    assert np.array_equal(d["v"], [cell(row[col["v"]]) for row in rows])
    assert np.array_equal(d["w"], [cell(row[col["w"]]) for row in rows])
    for i, n in enumerate(legs):
        assert [PHASES[c] for c in d["phase"][:, i]] == [row[col[n + "_phase"]] for row in rows]
        for j, c in enumerate(("_x", "_y", "_z")):
            assert np.array_equal(d["foot"][:, i, j], [cell(row[col[n + c]]) for row in rows])
        assert np.array_equal(d["lnorm"][:, i], [cell(row[col[n + "_lnorm"]]) for row in rows],
                              equal_nan=True)


# ---- runs and logs


def test_run_log_is_log_csv_cell_for_cell(tmp_path):
    run = pedgait.run(gait="pace", scenario=str(SOURCE / "scenarios" / "paper-fig12.yaml"),
                      out=str(tmp_path / "pace"), figures=False)
    header, rows = read_csv(tmp_path / "pace" / "log.csv")
    assert list(run.log) == header
    for k, c in enumerate(header):
        values = run.log[c]
        assert len(values) == len(rows), c
        if values.dtype.kind == "U":
            assert list(values) == [row[k] for row in rows], c
        else:
            assert all(same(a, cell(row[k])) for a, row in zip(values, rows)), c
    # read_log gives the same dict; the summary is summary.json's
    back = pedgait.read_log(str(tmp_path / "pace"))
    assert list(back) == header
    for c in header:
        if back[c].dtype.kind == "U":
            assert np.array_equal(back[c], run.log[c])
        else:
            assert np.array_equal(back[c], run.log[c], equal_nan=True)
    import json
    assert run.summary == json.loads((tmp_path / "pace" / "summary.json").read_text())
    assert run.summary["gait"] == "pace"
    # in memory (no folder): the same log
    mem = pedgait.run(gait="pace", scenario=str(SOURCE / "scenarios" / "paper-fig12.yaml"))
    assert mem.dir is None
    assert np.array_equal(mem.log["x"], run.log["x"])


def test_run_refuses_options_out_of_the_command_lines_ranges():
    # they were accepted (a negative bound taken as none, an unknown terrain, a NaN bump)
    fig12 = str(SOURCE / "scenarios" / "paper-fig12.yaml")
    for kw, field in [({"max_acceleration": -1.0}, "max_acceleration"),
                      ({"max_acceleration": 1e9}, "max_acceleration"),
                      ({"max_yaw_acceleration": float("nan")}, "max_yaw_acceleration"),
                      ({"terrain": "nope"}, "terrain"),
                      ({"bump_height": float("nan")}, "bump_height"),
                      ({"bump_height": -1.0}, "bump_height")]:
        with pytest.raises(pedgait.ConfigError) as e:
            pedgait.run(gait="trot", scenario=fig12, **kw)
        assert e.value.field == field, kw
        assert isinstance(e.value, ValueError)
    # the ends of the ranges are taken
    run = pedgait.run(gait="trot", scenario=fig12, max_acceleration=100.0, bump_height=1.0)
    assert run.summary["gait"] == "trot"


def test_run_paper_rules_and_the_physics_simulation(tmp_path):
    fig12 = str(SOURCE / "scenarios" / "paper-fig12.yaml")
    paper = pedgait.run(gait="trot", scenario=fig12, rules="paper")
    cli = cli_run(tmp_path, "trot", fig12, rules="paper")
    header, rows = read_csv(cli / "log.csv")
    assert np.array_equal(paper.log["v"], [float(r[header.index("v")]) for r in rows])
    assert paper.summary["rules"] == "paper"
    # the physics simulation, as `pedgait run --sim ode` makes it (when the build has ODE)
    short = tmp_path / "short.yaml"
    short.write_text("name: short\nduration: 4\ncommands:\n  - [0, 0.2, 0.1]\n  - [4, 0.2, 0.1]\n")
    try:
        ode = pedgait.run(gait="trot", scenario=str(short), sim="ode")
    except pedgait.ConfigError as e:
        assert e.field == "sim" and "ode" in str(e)
        pytest.skip(f"no physics simulation in this build: {e}")
    assert ode.simulator == "ode"
    out = tmp_path / "cli-ode"
    subprocess.run([BIN, "run", "--gait", "trot", "--scenario", str(short), "--sim", "ode",
                    "--out", str(out), "--no-figures"], check=True, capture_output=True)
    header, rows = read_csv(out / "log.csv")
    assert list(ode.log) == header
    for c in ("x", "y", "yaw", "FL_phase"):
        k = header.index(c)
        got = ode.log[c]
        want = [r[k] for r in rows] if got.dtype.kind == "U" else [cell(r[k]) for r in rows]
        assert list(got) == want, c


def test_errors_name_file_line_and_field_as_the_cli(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = (SOURCE / "robots" / "hexapod-walker.yaml").read_text()
    bad.write_text(text.replace("cycle_time: 0.030", "cycle_time: fast"))
    line = next(i + 1 for i, l in enumerate(bad.read_text().splitlines()) if "cycle_time" in l)
    with pytest.raises(pedgait.ConfigError) as e:
        pedgait.load_robot(str(bad))
    assert e.value.file == str(bad)
    assert e.value.line == line
    assert e.value.field == "cycle_time"
    # the command line says the same
    cli = subprocess.run([BIN, "run", "--gait", "tripod", "--robot", str(bad), "--scenario",
                          str(SOURCE / "scenarios" / "paper-fig12.yaml"), "--out",
                          str(tmp_path / "x")], capture_output=True, text=True)
    assert cli.returncode != 0
    assert cli.stderr.strip() == f"pedgait: {e.value}"
    with pytest.raises(pedgait.ConfigError):
        pedgait.run(gait="trot", scenario=str(tmp_path / "missing.yaml"))
    with pytest.raises(pedgait.ConfigError):
        pedgait.Planner(pedgait.chariot3(), "trot", rules="fast")
    with pytest.raises(pedgait.ConfigError):
        pedgait.Planner(pedgait.chariot3(), "trot", max_acceleration=-1.0)
    bad_log = tmp_path / "log.csv"
    bad_log.write_text("t,cmd_v\n0.03,0\n")
    with pytest.raises(pedgait.ConfigError) as e:
        pedgait.read_log(str(bad_log))
    assert e.value.line == 1 and e.value.field == "header"


# ---- the GIL


def test_long_calls_release_the_gil():
    robot = pedgait.chariot3()
    p = pedgait.Planner(robot, "free")
    rng = np.random.default_rng(7)
    cmds = rng.uniform([-0.6, -1.0], [0.6, 1.0], size=(200_000, 2))
    done = threading.Event()

    def work():
        p.run_commands(cmds)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    # while the planner runs in the other thread, this one keeps running Python
    count = 0
    while not done.is_set():
        count += 1
    t.join()
    # with the GIL held for the whole call, this loop would have run only in the switch
    # intervals before the call began; it ran throughout it instead
    assert count > 10_000, count
    # two planners in two threads give what each gives alone
    q1, q2 = pedgait.Planner(robot, "trot"), pedgait.Planner(robot, "pace")
    results = {}
    threads = [threading.Thread(target=lambda k=k, q=q: results.__setitem__(k, q.run_commands(cmds[:20000])))
               for k, q in (("trot", q1), ("pace", q2))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    alone = pedgait.Planner(robot, "trot").run_commands(cmds[:20000])
    assert np.array_equal(results["trot"]["foot"], alone["foot"])


# ---- the examples run


@pytest.mark.parametrize("script,args", [
    ("control_loop.py", []),
    ("plot_run.py", ["--out", "{tmp}/run.png"]),
    ("sweep.py", ["--seeds", "2", "--gaits", "trot,pace", "--workers", "2", "--out", "{tmp}/sweep.md"]),
])
def test_examples_run(tmp_path, script, args):
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    cmd = [sys.executable, str(SOURCE / "examples" / "python" / script)]
    cmd += [a.replace("{tmp}", str(tmp_path)) for a in args]
    res = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=str(SOURCE), timeout=600)
    assert res.returncode == 0, res.stdout + res.stderr
    if script == "plot_run.py":
        png = (tmp_path / "run.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000
    if script == "sweep.py":
        table = (tmp_path / "sweep.md").read_text()
        assert "| trot |" in table and "| pace |" in table
        # the same table as bench-gaits on the same options
        subprocess.run([BIN, "bench-gaits", "--count", "2", "--gaits", "trot,pace", "--out",
                        str(tmp_path / "bench")], check=True, capture_output=True)
        assert table == (tmp_path / "bench" / "bench.md").read_text()


def test_physics_bench_jobs_run_side_by_side_with_the_same_results():
    # bench-gaits --sim ode --terrain rough --terrain-seeds 2, in pieces: one job per run and
    # terrain seed; two jobs in two threads give what they give one after the other
    import pickle

    # (15 s: the robot leaves the flat pad around the start, where every seed is the same)
    bench = pedgait.Bench(gaits=["trot"], count=1, duration=15.0, rules="improved",
                          paper_scenarios=False, sim="ode", terrain="rough", terrain_seed=3,
                          terrain_seeds=2)
    assert bench.job_count == 2
    assert [bench.job_terrain_seed(j) for j in range(2)] == [3, 4]
    alone = [bench.run_job(j).as_dict() for j in range(2)]
    together = [None, None]

    def work(j):
        together[j] = bench.run_job(j).as_dict()

    threads = [threading.Thread(target=work, args=(j,)) for j in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert together == alone
    # the two seeds are two worlds: the ground's measures differ
    assert (alone[0]["max_slip"], alone[0]["max_tilt"]) != (alone[1]["max_slip"], alone[1]["max_tilt"])
    # a pickled bench is the same bench (Dask sends it to its workers)
    again = pickle.loads(pickle.dumps(bench))
    assert again.job_count == 2 and again.job_terrain_seed(1) == 4
    assert "simulator ode, rough terrain" in bench.markdown([bench.run_job(j) for j in range(2)])


def test_physics_bench_options_are_checked():
    with pytest.raises(pedgait.ConfigError):
        pedgait.Bench(count=1, sim="ode", terrain="hilly")
    with pytest.raises(ValueError):
        pedgait.Bench(count=1, sim="ode", terrain_seeds=0)
    # the kinematic simulator has one world: its terrain options are refused, not run 4 times
    with pytest.raises(pedgait.ConfigError):
        pedgait.Bench(count=1, terrain_seeds=4)
    # bench-gaits' ranges: a bench is planned whole when it is made
    with pytest.raises(ValueError, match="count"):
        pedgait.Bench(count=2**31 - 1)
    with pytest.raises(ValueError, match="terrain_seeds"):
        pedgait.Bench(count=1, sim="ode", terrain_seeds=10001)
    for duration in (0.0, -1.0, float("nan"), float("inf"), 86401.0):
        with pytest.raises(ValueError, match="duration"):
            pedgait.Bench(count=0, duration=duration)
    # in range, but more cycles than a run may have: the message began with ": duration: "
    with pytest.raises(pedgait.ConfigError, match=r"^duration: a run of 86400 s at a cycle time") as e:
        pedgait.Bench(count=1, duration=86400.0)
    assert e.value.field == "duration"


def test_bumps_higher_than_the_touchdown_depth_are_refused_before_any_run(tmp_path):
    # a RuntimeError in the command line's words ("--bump: ..."), and from Bench only in its
    # first job: a ConfigError naming bump_height, when the run or the bench is made; nothing
    # is written
    fig12 = str(SOURCE / "scenarios" / "paper-fig12.yaml")
    with pytest.raises(pedgait.ConfigError) as e:
        pedgait.run(gait="trot", scenario=fig12, sim="ode", terrain="rough", bump_height=0.05)
    if e.value.field == "sim":
        pytest.skip(f"no physics simulation in this build: {e.value}")
    with pytest.raises(pedgait.ConfigError, match=r"^bump_height: a bump height of 0.05 m is more than "
                       r"the touchdown depth d = 0.03 m \(touchdown_depth\)") as e:
        pedgait.run(gait="trot", scenario=fig12, sim="ode", terrain="rough", bump_height=0.05,
                    out=tmp_path / "out")
    assert e.value.field == "bump_height"
    assert not (tmp_path / "out").exists()
    with pytest.raises(pedgait.ConfigError, match="^bump_height: a bump height of 0.5 m") as e:
        pedgait.Bench(count=1, sim="ode", terrain="rough", bump_height=0.5)
    assert e.value.field == "bump_height"
    # rough ground with the kinematic simulator was run on flat ground without a word
    with pytest.raises(pedgait.ConfigError, match="^terrain: applies to a simulator with terrain") as e:
        pedgait.run(gait="trot", scenario=fig12, terrain="rough")
    assert e.value.field == "terrain"
    # an unknown simulator is named as such first
    with pytest.raises(pedgait.ConfigError) as e:
        pedgait.run(gait="trot", scenario=fig12, sim="odee", terrain="rough")
    assert e.value.field == "sim"


def test_a_job_outside_the_bench_is_an_index_error_naming_the_range():
    bench = pedgait.Bench(count=1, duration=1.0, gaits=["trot"])
    n = bench.job_count
    for call in (bench.job, bench.job_terrain_seed, bench.run_job):
        with pytest.raises(IndexError, match=f"job {10**6}: the bench has {n} jobs"):
            call(10**6)
        # past a C++ size_t, or negative: the same IndexError (they were pybind11's TypeErrors)
        for j in (-1, 10**30):
            with pytest.raises(IndexError, match=f"job {j}: the bench has {n} jobs"):
                call(j)
    assert bench.job(n - 1)[0].startswith("trot")


def test_whole_numbers_a_cpp_integer_cannot_hold_are_config_errors_naming_the_keyword():
    # they were pybind11's TypeErrors ("incompatible function arguments"): a count past an int
    # gets the command line's range, a seed outside 0 .. 2^64 - 1 the seed's
    for count, shown in [(10**12, "not 1000000000000"), (-(2**40), "not -1099511627776"),
                         (10**5000, "not inf")]:
        with pytest.raises(pedgait.ConfigError, match="from 0 to 1000000 random sequences, " + shown) as e:
            pedgait.Bench(count=count)
        assert e.value.field == "count"
    for kw in ("seed", "terrain_seed"):
        for seed in (-1, 2**64):
            with pytest.raises(pedgait.ConfigError,
                               match=f"must be a whole number from 0 to {2**64 - 1}, not {seed}$") as e:
                pedgait.Bench(count=1, **{kw: seed})
            assert e.value.field == kw
    assert pedgait.Bench(count=1, seed=2**64 - 1).job_count > 0
    with pytest.raises(pedgait.ConfigError, match="solver_iterations: must be a finite number from 1 to 1000"):
        pedgait.Bench(count=1, sim="ode", solver_iterations=2**40)
    fig12 = str(SOURCE / "scenarios" / "paper-fig12.yaml")
    with pytest.raises(pedgait.ConfigError, match="seed: must be a whole number") as e:
        pedgait.run(gait="trot", scenario=fig12, seed=-5)
    assert e.value.field == "seed"
    with pytest.raises(TypeError):  # not an int at all: still pybind11's TypeError
        pedgait.Bench(count=3.0)


def test_an_empty_gait_list_is_refused():
    # it meant every gait, as None does
    with pytest.raises(pedgait.ConfigError, match=r"^gaits: must name at least one gait") as e:
        pedgait.Bench(count=1, gaits=[])
    assert e.value.field == "gaits"
    assert len(pedgait.Bench(count=1, duration=1.0).gaits) > 1


def test_numpy_integers_are_whole_numbers_too():
    # any int with __index__ (NumPy's, as Dask hands out job numbers) is taken as an int; a
    # float is a TypeError naming the keyword
    bench = pedgait.Bench(count=np.int64(2), seed=np.uint64(5), duration=1.0, gaits=["trot"])
    same = pedgait.Bench(count=2, seed=5, duration=1.0, gaits=["trot"])
    assert bench.job_count == same.job_count
    assert bench.job(np.int64(1)) == same.job(1)
    assert bench.job_terrain_seed(np.int32(1)) == same.job_terrain_seed(1)
    assert bench.run_job(np.int64(1)).as_dict() == same.run_job(1).as_dict()
    with pytest.raises(IndexError, match="job -1: the bench has"):
        bench.job(np.int64(-1))
    with pytest.raises(TypeError, match="j: must be an int, not float"):
        bench.job(1.0)
    with pytest.raises(TypeError, match="count: must be an int, not float"):
        pedgait.Bench(count=2.5)


def test_a_run_error_about_a_path_that_is_not_utf8_keeps_its_text(tmp_path):
    # a full disk (a tmpfs of 100 kB; mounting needs root) under a folder whose name is not
    # UTF-8: the RuntimeError had no text at all
    small = tmp_path / "small"
    small.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=100k", "tmpfs", str(small)],
                      capture_output=True).returncode != 0:
        pytest.skip("cannot mount a tmpfs here (not root?)")
    try:
        scenario = tmp_path / "a.yaml"
        scenario.write_text("gait: trot\nduration: 40\ncommands: [[0, 0.3, 0]]\n")
        with pytest.raises(RuntimeError) as e:
            pedgait.run(scenario=scenario, out=str(small) + "/\udc80", figures=False)
        assert str(e.value).endswith("\\x80/log.csv: cannot be written (No space left on device)")
    finally:
        subprocess.run(["umount", str(small)], check=False)


def test_a_path_that_is_not_utf8_gives_a_config_error_with_the_path_as_given(tmp_path):
    # a name with a lone surrogate (os.fsdecode of bytes that are not UTF-8) raised
    # UnicodeDecodeError while the error was made: the file keeps the name as given, the message
    # shows the byte escaped
    missing = str(tmp_path) + "/\udc80.yaml"
    with pytest.raises(pedgait.ConfigError, match=r"\\x80\.yaml: file: cannot be opened") as e:
        pedgait.run(gait="trot", scenario=missing)
    assert e.value.file == missing
    with pytest.raises(pedgait.ConfigError, match=r"unknown gait '\\x80'") as e:
        pedgait.run(gait="\udc80", scenario=str(SOURCE / "scenarios" / "paper-fig12.yaml"))
    assert e.value.field == "gait"


def test_run_and_bench_option_errors_name_the_keyword():
    # they were RuntimeErrors in the command line's words ("--gait: ...")
    fig12 = str(SOURCE / "scenarios" / "paper-fig12.yaml")
    for call, field in [(lambda: pedgait.run(gait="gallop", scenario=fig12), "gait"),
                        (lambda: pedgait.run(gait="trot", scenario=fig12, sim="nope"), "sim"),
                        (lambda: pedgait.run(gait="simple-trot", scenario=fig12,
                                             max_acceleration=1.0), "max_acceleration"),
                        (lambda: pedgait.Bench(count=1, gaits=["gallop"]), "gaits"),
                        (lambda: pedgait.Bench(count=1, gaits=["trot", "trot"]), "gaits"),
                        (lambda: pedgait.run(gait="trot", scenario=fig12, out=fig12), "out"),
                        (lambda: pedgait.run(scenario=fig12, robot=""), "robot"),
                        (lambda: pedgait.run(scenario=fig12, gait=""), "gait"),
                        (lambda: pedgait.Bench(count=1, sim="ode", terrain="rough",
                                               terrain_seed=2**64 - 2, terrain_seeds=3),
                         "terrain_seed")]:
        with pytest.raises(pedgait.ConfigError) as e:
            call()
        assert e.value.field == field
        assert str(e.value).startswith(field), str(e.value)
        assert "--" not in str(e.value).split(":")[0]
    # a flag named inside the message is the keyword too (it said "give --gait")
    with pytest.raises(pedgait.ConfigError) as e:
        pedgait.run(scenario=fig12)
    assert e.value.field == "gait"
    assert "names no gait: give gait, 'gait:' in the scenario" in str(e.value)
    assert "--" not in str(e.value)
