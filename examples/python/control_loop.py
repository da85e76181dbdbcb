#!/usr/bin/python3
"""A control loop around the planner: every 30 ms a command in, the limited twist and the foot
targets out (docs/python.md). Here the command is a joystick-like script: straight, a turn, a
spin, a NaN from a broken sensor (refused with a result code, the robot holds still for that
cycle), and a gait change on the fly."""

import math

import pedgait


def command_at(t):
    if t < 3:
        return 0.25, 0.0
    if t < 6:
        return 0.2, 0.3
    if t < 6.03:
        return math.nan, 0.0  # a broken reading: rejected, never raises
    if t < 9:
        return 0.0, 0.5
    return 0.3, 0.0


def main():
    robot = pedgait.chariot3()
    planner = pedgait.Planner(robot, pedgait.gait("trot", robot), max_acceleration=1.0)
    dt = planner.cycle_time
    lifts = 0
    for k in range(int(12 / dt)):
        t = k * dt
        if k == int(9 / dt):
            planner.request_gait(pedgait.gait("pace", robot))  # takes over once the legs are down
        v, w = command_at(t)
        out = planner.update(v, w)
        if out.result != pedgait.Result.OK:
            print(f"t = {t:5.2f} s: command refused ({out.result.name}), the robot holds")
            continue
        if out.lift_by is not None:
            lifts += 1
            lifted = [leg.name for leg in out.legs if "lift" in leg.events]
            print(f"t = {t:5.2f} s: {'+'.join(lifted)} lift ({out.lift_why}, set off by "
                  f"{out.lift_by}); limited ({out.limited[0]:.3f} m/s, {out.limited[1]:.3f} rad/s)")
        if out.gait_changed:
            print(f"t = {t:5.2f} s: now {planner.gait_name}")
        # here a robot would send out.legs[i].joints to its drives
    print(f"{lifts} lifts in 12 s; the last foot targets:")
    for leg in out.legs:
        print(f"  {leg.name}: {leg.phase:8s} foot ({leg.foot[0]:+.3f}, {leg.foot[1]:+.3f}, "
              f"{leg.foot[2]:.3f}) m, joints " + ", ".join(f"{q:+.3f}" for q in leg.joints))


if __name__ == "__main__":
    main()
