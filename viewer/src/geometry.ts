// Geometry of the robot in the body frame: workspace sectors (algorithm.md §1.2), instantaneous foot
// trajectories (algorithm.md §2) and the leg's forward/inverse kinematics (include/pedgait/kinematics.hpp).

import type { LegGeometry, RobotInfo } from "./robot";

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];

// Point at radius r [m] and angle phi [rad] of leg i's sector: base + r (end sin phi, lat cos phi).
export function sectorPoint(leg: LegGeometry, r: number, phi: number): Vec2 {
  return [
    leg.base[0] + r * leg.end_sign * Math.sin(phi),
    leg.base[1] + r * leg.lateral_sign * Math.cos(phi),
  ];
}

export function sectorAngle(leg: LegGeometry, p: Vec2): number {
  const dx = p[0] - leg.base[0];
  const dy = p[1] - leg.base[1];
  return Math.atan2(leg.end_sign * dx, leg.lateral_sign * dy);
}

export function inSector(leg: LegGeometry, p: Vec2, tol = 1e-6): boolean {
  const r = Math.hypot(p[0] - leg.base[0], p[1] - leg.base[1]);
  if (r < leg.inner_radius - tol || r > leg.outer_radius + tol) return false;
  const phi = sectorAngle(leg, p);
  return phi >= leg.angle_min - tol / r && phi <= leg.angle_max + tol / r;
}

// The sector's outline as a closed polygon (outer arc, then inner arc back).
export function sectorOutline(leg: LegGeometry, segments = 48): Vec2[] {
  const pts: Vec2[] = [];
  for (let k = 0; k <= segments; ++k) {
    const phi = leg.angle_min + ((leg.angle_max - leg.angle_min) * k) / segments;
    pts.push(sectorPoint(leg, leg.outer_radius, phi));
  }
  for (let k = segments; k >= 0; --k) {
    const phi = leg.angle_min + ((leg.angle_max - leg.angle_min) * k) / segments;
    pts.push(sectorPoint(leg, leg.inner_radius, phi));
  }
  return pts;
}

// Path of a support foot at p under twist (v, w), algorithm.md §2: the circle about O = (0, v/w) or the
// line parallel to x. Returns the connected part inside the sector through p, in the direction of
// motion (entry point first), sampled every `step` metres; empty for a zero twist or p outside.
export function footTrajectory(
  leg: LegGeometry,
  v: number,
  w: number,
  p: Vec2,
  step = 0.005,
  maxLength = 3,
): Vec2[] {
  if (Math.hypot(v, w) < 1e-9 || !inSector(leg, p, 1e-4)) return [];
  const turning = Math.abs(w) > 1e-9 && Math.abs(v / w) < 1e6;
  let at: (s: number) => Vec2;
  if (turning) {
    // the foot turns about O with angular velocity -w
    const oy = v / w;
    const rho = Math.hypot(p[0], p[1] - oy);
    if (rho < 1e-9) return [];
    const a0 = Math.atan2(p[1] - oy, p[0]);
    const dir = -Math.sign(w);
    at = (s) => {
      const a = a0 + (dir * s) / rho;
      return [rho * Math.cos(a), oy + rho * Math.sin(a)];
    };
  } else {
    const dir = -Math.sign(v);
    at = (s) => [p[0] + dir * s, p[1]];
  }
  const back: Vec2[] = [];
  for (let s = step; s <= maxLength; s += step) {
    const q = at(-s);
    if (!inSector(leg, q, 1e-4)) break;
    back.push(q);
  }
  const path: Vec2[] = back.reverse();
  path.push(p);
  for (let s = step; s <= maxLength; s += step) {
    const q = at(s);
    if (!inSector(leg, q, 1e-4)) break;
    path.push(q);
  }
  return path;
}

// Joint positions of leg i for joint angles q, body frame with z above ground:
// hip (yaw axis), pitch axis, knee, foot. Conventions of kinematics.hpp: q[0] hip yaw measured
// like phi, q[1] thigh elevation above horizontal, q[2] shank relative to thigh.
export function legForwardKinematics(robot: RobotInfo, leg: LegGeometry, q: Vec3): Vec3[] {
  const { hip_offset, thigh, shank } = robot.links;
  const dx = leg.end_sign * Math.sin(q[0]);
  const dy = leg.lateral_sign * Math.cos(q[0]);
  const hip: Vec3 = [leg.base[0], leg.base[1], robot.hip_height];
  const pitch: Vec3 = [hip[0] + hip_offset * dx, hip[1] + hip_offset * dy, hip[2]];
  const c1 = Math.cos(q[1]);
  const knee: Vec3 = [
    pitch[0] + thigh * c1 * dx,
    pitch[1] + thigh * c1 * dy,
    pitch[2] + thigh * Math.sin(q[1]),
  ];
  const c12 = Math.cos(q[1] + q[2]);
  const foot: Vec3 = [
    knee[0] + shank * c12 * dx,
    knee[1] + shank * c12 * dy,
    knee[2] + shank * Math.sin(q[1] + q[2]),
  ];
  return [hip, pitch, knee, foot];
}

// Knee-up inverse kinematics, the inverse of legForwardKinematics; used when a log has no joint
// columns. Out-of-reach targets are clamped to the stretched leg.
export function legInverseKinematics(robot: RobotInfo, leg: LegGeometry, foot: Vec3): Vec3 {
  const { hip_offset, thigh, shank } = robot.links;
  const q0 = sectorAngle(leg, [foot[0], foot[1]]);
  const h = Math.hypot(foot[0] - leg.base[0], foot[1] - leg.base[1]) - hip_offset;
  const z = foot[2] - robot.hip_height;
  const c2 = (h * h + z * z - thigh * thigh - shank * shank) / (2 * thigh * shank);
  const q2 = -Math.acos(Math.min(1, Math.max(-1, c2)));
  const q1 = Math.atan2(z, h) - Math.atan2(shank * Math.sin(q2), thigh + shank * Math.cos(q2));
  return [q0, q1, q2];
}
