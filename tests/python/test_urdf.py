"""`pedgait urdf`: accepted by check_urdf (Debian's liburdfdom-tools) for every robot of robots/,
its joints named and bounded as the robot file says, its masses adding up to the robot's, and its
kinematic chain putting each foot where the planner's log says for the logged joint angles."""

import math
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

SOURCE = Path(os.environ.get("PEDGAIT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BIN = os.environ.get("PEDGAIT_BIN", str(SOURCE / "build" / "app" / "pedgait"))
ROBOTS = sorted((SOURCE / "robots").glob("*.yaml"))


def urdf_of(tmp_path, robot):
    out = tmp_path / (robot.stem + ".urdf")
    res = subprocess.run([BIN, "urdf", "--robot", str(robot), "--out", str(out)],
                         capture_output=True, text=True)
    if res.returncode != 0 and "no physics model" in res.stderr:
        pytest.skip("this build has no physics model")
    assert res.returncode == 0, res.stderr
    return out


def leg_names(spec):
    if "legs" in spec:
        return [leg["name"] for leg in spec["legs"]]
    return ["FL", "FR", "HL", "HR"]


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda p: p.stem)
def test_check_urdf_accepts_it(tmp_path, robot):
    assert shutil.which("check_urdf"), "check_urdf missing (apt-get install liburdfdom-tools)"
    urdf = urdf_of(tmp_path, robot)
    res = subprocess.run(["check_urdf", str(urdf)], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "Successfully Parsed XML" in res.stdout
    assert "root Link: base_link" in res.stdout


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda p: p.stem)
def test_joints_limits_and_masses_are_the_robot_files(tmp_path, robot):
    spec = yaml.safe_load(robot.read_text())
    root = ET.parse(urdf_of(tmp_path, robot)).getroot()
    joints = {j.get("name"): j for j in root.iter("joint")}
    links = {l.get("name"): l for l in root.iter("link")}
    limits = spec.get("joint_limits_deg", {"hip_yaw": [-90, 90], "hip_pitch": [-90, 90],
                                           "knee": [-170, -5]})
    for leg in leg_names(spec):
        for j, key in (("hip_yaw", "hip_yaw"), ("hip_pitch", "hip_pitch"), ("knee", "knee")):
            joint = joints[f"{leg}_{j}"]
            assert joint.get("type") == "revolute"
            lim = joint.find("limit")
            lo, hi = limits[key]
            assert float(lim.get("lower")) == pytest.approx(math.radians(lo), abs=1e-12)
            assert float(lim.get("upper")) == pytest.approx(math.radians(hi), abs=1e-12)
            assert float(lim.get("effort")) > 0
        for link in ("hip", "thigh", "shank", "foot"):
            assert f"{leg}_{link}" in links
    wheels = spec.get("wheels", {})
    has_wheels = wheels != "none" and not (isinstance(wheels, dict) and wheels.get("present") is False)
    assert ("wheel_left_joint" in joints) == has_wheels
    assert ("wheel_right_joint" in joints) == has_wheels
    # the parts weigh what the robot weighs (the chassis takes what the wheels and legs leave)
    total = sum(float(l.find("inertial/mass").get("value")) for l in links.values()
                if l.find("inertial") is not None)
    assert total == pytest.approx(spec["mass"], rel=1e-12)


def rotation(axis, q):
    a = np.asarray(axis, float)
    a /= np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(q) * k + (1 - math.cos(q)) * (k @ k)


def chain_to_foot(root, leg, q):
    """The foot frame's origin in base_link for joint angles q, from the URDF alone."""
    joints = {j.get("name"): j for j in root.iter("joint")}
    R, p = np.eye(3), np.zeros(3)
    for name, angle in ((f"{leg}_hip_yaw", q[0]), (f"{leg}_hip_pitch", q[1]),
                        (f"{leg}_knee", q[2]), (f"{leg}_foot_fixed", None)):
        j = joints[name]
        o = j.find("origin")
        assert o.get("rpy") == "0 0 0"
        p = p + R @ np.array([float(x) for x in o.get("xyz").split()])
        if angle is not None:
            R = R @ rotation([float(x) for x in j.find("axis").get("xyz").split()], angle)
    return p


@pytest.mark.parametrize("robot,gait", [("chariot3.yaml", "trot"), ("hexapod-walker.yaml", "tripod"),
                                        ("hexapod-wheeled.yaml", "free")])
def test_the_chain_puts_the_feet_where_the_log_does(tmp_path, robot, gait):
    robot = SOURCE / "robots" / robot
    root = ET.parse(urdf_of(tmp_path, robot)).getroot()
    sc = tmp_path / "r.yaml"
    sc.write_text("name: r\nrandom:\n  seed: 3\n  duration: 20\n")
    out = tmp_path / "run"
    subprocess.run([BIN, "run", "--gait", gait, "--robot", str(robot), "--scenario", str(sc),
                    "--out", str(out), "--no-figures"], check=True, capture_output=True)
    import csv
    with open(out / "log.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    legs = leg_names(yaml.safe_load(robot.read_text()))
    worst = 0.0
    for row in rows[::7]:
        for leg in legs:
            q = [float(row[f"{leg}_{j}"]) for j in ("hip_yaw", "hip_pitch", "knee")]
            foot = np.array([float(row[f"{leg}_{c}"]) for c in "xyz"])
            worst = max(worst, float(np.max(np.abs(chain_to_foot(root, leg, q) - foot))))
    assert worst < 1e-9, worst
