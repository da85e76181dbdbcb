// Writes a sample run (log.csv + summary.json in the format of interfaces.md and the run
// command's extra columns) for the viewer's tests, without the C++ tool.
//
// The motion is a simplified gait of alternating groups (trot on four legs, tripod on six):
// support feet fixed in the world, a group lifts when a support foot nears its movable limit,
// returns along the rectangle of Fig. 6 to the entry point of the trajectory through the
// reference point, and the body speed is scaled down while a group returns so that no support
// foot reaches its limit (the idea of eqs. (19)-(21), not their exact form). It is a stand-in for
// the viewer only: geometry and columns are right, the gait is not the planner's. The script
// checks that every support foot stays inside its sector.
//
// usage: node make-fixture.mjs OUT_DIR [DURATION_S] [--robot chariot3|hexapod|octopod]
//                              [--no-wheels] [--gait-column]
//   chariot3  the four legs of Chariot III (algorithm.md §1), trot; the default
//   hexapod   six legs L1, R1, L2, R2, L3, R3 (hips at x = 0.6, 0, -0.6, y = ±0.25), two wheels
//             on an axle at x = -0.3; tripod, and creep (one leg at a time) from t = 20 s
//   octopod   eight legs L1 .. R4 (hips at x = 0.9, 0.3, -0.3, -0.9, y = ±0.25), tripod-like
//             alternation (L1, R2, L3, R4 / R1, L2, R3, L4), no wheels
//   --no-wheels    summary.json says "wheels": {"present": false}
//   --gait-column  log.csv ends with a gait column (the gait in force in each cycle)
import fs from "node:fs";
import path from "node:path";
import { parseArgs } from "node:util";

const DEG = Math.PI / 180;

// A leg of hip (bx, by), sector radii [rin, rout] and angles [amin, amax] (degrees), reference
// point at the middle of the sector.
function makeLeg(name, bx, by, lat, end, rin = 0.3, rout = 0.6, aminDeg = -20, amaxDeg = 60) {
  const amin = aminDeg * DEG, amax = amaxDeg * DEG;
  const rm = (rin + rout) / 2, am = (amin + amax) / 2;
  return {
    name, base: [bx, by], inner_radius: rin, outer_radius: rout, angle_min: amin,
    angle_max: amax, lateral_sign: lat, end_sign: end,
    reference_point: [bx + rm * end * Math.sin(am), by + rm * lat * Math.cos(am)],
  };
}

// Legs in rows from the front (x of each row), left then right, named L1, R1, L2, R2, ...:
// the front row's sectors lean forward, the hind row's backward, the middle rows' are symmetric.
function rowsOfLegs(xs, y) {
  return xs.flatMap((x, k) => {
    const last = k === xs.length - 1;
    const [end, amin, amax] = k === 0 ? [1, -20, 60] : last ? [-1, -20, 60] : [1, -30, 30];
    return [makeLeg(`L${k + 1}`, x, y, 1, end, 0.3, 0.6, amin, amax), makeLeg(`R${k + 1}`, x, -y, -1, end, 0.3, 0.6, amin, amax)];
  });
}

const links = { hip_offset: 0.08, thigh: 0.3, shank: 0.38 };
// per robot: the robot of summary.json, and the gaits in force from a time on (groupOf: the
// group of each leg, in the order of the legs)
const ROBOTS = {
  chariot3: {
    robot: {
      name: "Chariot III",
      hip_height: 0.3,
      links,
      wheels: { diameter: 0.6, tread: 0.58 },
      legs: [
        ["FL", 0.46, 0.2, 1, 1],
        ["FR", 0.46, -0.2, -1, 1],
        ["HL", -0.46, 0.2, 1, -1],
        ["HR", -0.46, -0.2, -1, -1],
      ].map(([name, bx, by, lat, end]) => makeLeg(name, bx, by, lat, end)),
    },
    gaits: [{ from: 0, name: "trot", groupOf: [0, 1, 1, 0] }], // A = {FL, HR}, B = {FR, HL}
  },
  hexapod: {
    robot: {
      name: "Hexapod (viewer fixture)",
      hip_height: 0.3,
      links,
      wheels: { diameter: 0.36, tread: 0.5, axle_x: -0.3 },
      legs: rowsOfLegs([0.6, 0, -0.6], 0.25),
    },
    gaits: [
      { from: 0, name: "tripod", groupOf: [0, 1, 1, 0, 0, 1] }, // A = {L1, R2, L3}, B = {R1, L2, R3}
      { from: 20, name: "creep", groupOf: [0, 1, 2, 3, 4, 5] }, // one leg at a time
    ],
  },
  octopod: {
    robot: {
      name: "Octopod (viewer fixture)",
      hip_height: 0.3,
      links,
      wheels: { present: false },
      legs: rowsOfLegs([0.9, 0.3, -0.3, -0.9], 0.25),
    },
    gaits: [{ from: 0, name: "alternating", groupOf: [0, 1, 1, 0, 0, 1, 1, 0] }],
  },
};
const ret = { h_lift: 0.15, v_up: 0.5, v_r: 0.5, v_down: 0.5, t_cr: 0.06 };
const dt = 0.03;

// the paper-fig12 command of algorithm.md §7 as breakpoints (t, v, w)
const table = [
  [0, 0, 0], [1, 0.5, 0], [10, 0.5, 0], [10, 0, -0.5], [15, 0, -0.5], [15, 0.5, 0],
  [20, 0.5, 0], [20, 0.5, 0.3], [25, 0.5, 0.3], [25, 0.5, 0], [30, 0.5, 0], [30, 0.5, -0.3],
  [35, 0.1, -0.3], [35, 0.1, 0], [40, 0.1, 0],
];
function commandAt(t) {
  if (t <= table[0][0]) return { v: table[0][1], w: table[0][2] };
  for (let i = table.length - 1; i > 0; --i) {
    const [t1, v1, w1] = table[i], [t0, v0, w0] = table[i - 1];
    if (t >= t1) return { v: v1, w: w1 };
    if (t >= t0 && t < t1) {
      const a = t1 > t0 ? (t - t0) / (t1 - t0) : 1;
      return { v: v0 + a * (v1 - v0), w: w0 + a * (w1 - w0) };
    }
  }
  return { v: 0, w: 0 };
}

function inSector(leg, p, tol = 1e-9) {
  const dx = p[0] - leg.base[0], dy = p[1] - leg.base[1];
  const r = Math.hypot(dx, dy);
  const phi = Math.atan2(leg.end_sign * dx, leg.lateral_sign * dy);
  return r >= leg.inner_radius - tol && r <= leg.outer_radius + tol &&
    phi >= leg.angle_min - tol && phi <= leg.angle_max + tol;
}
// where a world-fixed point at p (body frame) is after the body moves for tau under u
function fixedPointAfter(p, u, tau) {
  const th = u.w * tau, d = u.v * tau;
  const sinc = Math.abs(th) < 1e-9 ? 1 : Math.sin(th) / th;
  const versc = Math.abs(th) < 1e-9 ? th / 2 : (1 - Math.cos(th)) / th;
  const qx = p[0] - d * sinc, qy = p[1] - d * versc;
  const c = Math.cos(-th), s = Math.sin(-th);
  return [c * qx - s * qy, s * qx + c * qy];
}
function footSpeed(u, p) {
  if (Math.abs(u.w) < 1e-9) return Math.abs(u.v);
  const cy = u.v / u.w;
  return Math.hypot(p[0], p[1] - cy) * Math.abs(u.w);
}
// arc length along the foot path from p to the sector edge, forward (+1) or backward (-1)
function walk(leg, u, p, dir) {
  const sp = footSpeed(u, p);
  if (sp < 1e-9) return { len: Infinity, end: p };
  const ds = 0.002, tau = (dir * ds) / sp;
  let q = p, len = 0;
  while (len < 4) {
    const n = fixedPointAfter(q, u, tau);
    if (!inSector(leg, n)) return { len, end: q };
    q = n;
    len += ds;
  }
  return { len: Infinity, end: q };
}
function ik(robot, leg, f) {
  const { hip_offset: l0, thigh: l1, shank: l2 } = robot.links;
  const dx = f[0] - leg.base[0], dy = f[1] - leg.base[1];
  const q0 = Math.atan2(leg.end_sign * dx, leg.lateral_sign * dy);
  const h = Math.hypot(dx, dy) - l0, zz = f[2] - robot.hip_height;
  const c2 = (h * h + zz * zz - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  const q2 = -Math.acos(Math.max(-1, Math.min(1, c2)));
  const q1 = Math.atan2(zz, h) - Math.atan2(l2 * Math.sin(q2), l1 + l2 * Math.cos(q2));
  return [q0, q1, q2];
}
const num = (x) => (Number.isFinite(x) ? String(Number(x.toPrecision(9))) : x > 0 ? "inf" : "nan");

function simulate(robot, gaits, duration) {
  let gait = gaits[0];
  let groupOf = gait.groupOf;
  const legs = robot.legs.map((leg) => ({
    phase: "support", p: [...leg.reference_point], z: 0, crt: 1, target: [...leg.reference_point],
  }));
  let pose = { x: 0, y: 0, yaw: 0 }, returning = -1, lastDir = { v: 1, w: 0 };
  const rows = [];
  const tReturn = ret.h_lift / ret.v_up + 0.3 / ret.v_r + ret.h_lift / ret.v_down + ret.t_cr;
  for (let k = 1; k * dt <= duration + 1e-9; ++k) {
    const t = k * dt, cmd = commandAt(t - dt);
    const dir = Math.hypot(cmd.v, cmd.w) > 1e-9 ? cmd : lastDir;
    lastDir = dir;
    // target landing points: entry point of the path through the reference point
    robot.legs.forEach((leg, i) => {
      legs[i].target = walk(leg, dir, leg.reference_point, -1).end;
    });
    // speed scale while a group returns: support feet must not reach their limit first
    const limitScale = () => {
      if (returning < 0) return 1;
      let scale = 1;
      const left = Math.max(...legs.map((L, i) => groupOf[i] !== returning ? 0 :
        (L.phase === "placing" ? 0 : (ret.h_lift - L.z) / ret.v_up +
          Math.hypot(L.target[0] - L.p[0], L.target[1] - L.p[1]) / ret.v_r) +
        L.z / ret.v_down)) + ret.t_cr;
      robot.legs.forEach((leg, i) => {
        if (legs[i].phase !== "support") return;
        const sp = footSpeed(cmd, legs[i].p);
        if (sp > 1e-9) scale = Math.min(scale, walk(leg, cmd, legs[i].p, 1).len / (left * sp));
      });
      return scale;
    };
    // support feet: l/l_max and t_m under the twist u
    const supportStats = (u) => robot.legs.map((leg, i) => {
      if (legs[i].phase !== "support") return { lnorm: NaN, tm: NaN };
      const fw = walk(leg, dir, legs[i].p, 1).len, bw = walk(leg, dir, legs[i].p, -1).len;
      const sp = footSpeed(u, legs[i].p);
      return {
        lnorm: Number.isFinite(fw + bw) ? bw / (fw + bw) : 0,
        tm: sp > 1e-9 && Number.isFinite(fw) ? fw / sp : Infinity,
      };
    });
    let s = limitScale();
    let u = { v: s * cmd.v, w: s * cmd.w };
    let stats = supportStats(u);
    // a gait change waits until every foot is down
    const nextGait = gaits.find((g) => g.from > gait.from && g.from <= t - dt + 1e-9);
    if (returning < 0 && nextGait !== undefined) {
      gait = nextGait;
      groupOf = gait.groupOf;
    }
    // lift rule; after a lift the cycle is limited again for the feet left in support
    if (returning < 0) {
      let first = -1;
      stats.forEach((st, i) => { if (st.tm <= tReturn && (first < 0 || st.tm < stats[first].tm)) first = i; });
      if (first >= 0) {
        returning = groupOf[first];
        legs.forEach((L, i) => { if (groupOf[i] === returning) L.phase = "lifting"; });
        s = limitScale();
        u = { v: s * cmd.v, w: s * cmd.w };
        stats = supportStats(u);
      }
    }
    // advance one cycle
    legs.forEach((L) => {
      if (L.phase === "support") { L.p = fixedPointAfter(L.p, u, dt); return; }
      if (L.phase === "lifting") {
        L.z = Math.min(ret.h_lift, L.z + ret.v_up * dt);
        if (L.z >= ret.h_lift - 1e-12) L.phase = "swinging";
      } else if (L.phase === "swinging") {
        const dx = L.target[0] - L.p[0], dy = L.target[1] - L.p[1], d = Math.hypot(dx, dy);
        const step = ret.v_r * L.crt * dt;
        if (d <= step) { L.p = [...L.target]; L.phase = "placing"; }
        else L.p = [L.p[0] + (dx / d) * step, L.p[1] + (dy / d) * step];
      } else if (L.phase === "placing") {
        L.z = Math.max(0, L.z - ret.v_down * dt);
        if (L.z <= 0) L.phase = "support";
      }
    });
    // swing speed factor, eq. (14), fixed at the lifting -> swinging switch
    if (returning >= 0) {
      const members = legs.filter((_, i) => groupOf[i] === returning);
      if (members.every((L) => L.phase === "swinging") && members.some((L) => L.crt === 1 && !L.swingSet)) {
        const d = members.map((L) => Math.hypot(L.target[0] - L.p[0], L.target[1] - L.p[1]));
        const dmax = Math.max(...d);
        members.forEach((L, j) => { L.crt = dmax > 0 ? d[j] / dmax : 1; L.swingSet = true; });
      }
      if (members.every((L) => L.phase === "support")) {
        members.forEach((L) => { L.swingSet = false; });
        returning = -1;
      }
    }
    const th = u.w * dt, d = u.v * dt;
    const sinc = Math.abs(th) < 1e-9 ? 1 : Math.sin(th) / th;
    const versc = Math.abs(th) < 1e-9 ? th / 2 : (1 - Math.cos(th)) / th;
    const tx = d * sinc, ty = d * versc;
    pose = {
      x: pose.x + Math.cos(pose.yaw) * tx - Math.sin(pose.yaw) * ty,
      y: pose.y + Math.sin(pose.yaw) * tx + Math.cos(pose.yaw) * ty,
      yaw: pose.yaw + th,
    };
    robot.legs.forEach((leg, i) => {
      if (legs[i].phase === "support" && !inSector(leg, legs[i].p, 1e-6)) {
        throw new Error(`fixture: at t = ${t.toFixed(2)} s support foot ${leg.name} left its sector`);
      }
    });
    rows.push({ t, cmd, u, s, pose, gait: gait.name, legs: legs.map((L, i) => ({
      phase: L.phase, p: [...L.p], z: L.z, crt: L.crt, target: [...L.target],
      lnorm: L.phase === "support" ? stats[i].lnorm : NaN, tm: L.phase === "support" ? stats[i].tm : NaN,
    })) });
  }
  return rows;
}

function writeRun(dir, duration, { robot, gaits }, gaitColumn) {
  const rows = simulate(robot, gaits, duration);
  const names = robot.legs.map((l) => l.name);
  const header = ["t", "cmd_v", "cmd_w", "v", "w", "x", "y", "yaw"];
  for (const n of names) header.push(...["phase", "x", "y", "z", "lnorm", "tm"].map((c) => `${n}_${c}`));
  for (const n of names) header.push(`${n}_q1`, `${n}_q2`, `${n}_q3`);
  for (const n of names) header.push(`${n}_xdx`, `${n}_xdy`);
  for (const n of names) header.push(`${n}_crt`);
  header.push("scale");
  if (gaitColumn) header.push("gait");
  const lines = [header.join(",")];
  for (const r of rows) {
    const f = [r.t, r.cmd.v, r.cmd.w, r.u.v, r.u.w, r.pose.x, r.pose.y, r.pose.yaw].map(num);
    r.legs.forEach((L) => {
      f.push(L.phase, num(L.p[0]), num(L.p[1]), num(L.z),
        L.phase === "support" ? num(L.lnorm) : "", L.phase === "support" ? num(L.tm) : "");
    });
    r.legs.forEach((L, i) => f.push(...ik(robot, robot.legs[i], [L.p[0], L.p[1], L.z]).map(num)));
    r.legs.forEach((L) => f.push(num(L.target[0]), num(L.target[1])));
    r.legs.forEach((L) => f.push(num(L.crt)));
    f.push(num(r.s));
    if (gaitColumn) f.push(r.gait);
    lines.push(f.join(","));
  }
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, "log.csv"), lines.join("\n") + "\n");
  const lifts = names.map((_, i) => rows.filter((r, k) => k > 0 && r.legs[i].phase === "lifting" &&
    rows[k - 1].legs[i].phase === "support").length);
  const summary = {
    gait: gaits[0].name, scenario: "paper-fig12 (viewer fixture)", simulator: "fixture",
    duration, cycle_time: dt,
    metrics: {
      distance: rows.reduce((a, r) => a + Math.abs(r.u.v) * dt, 0),
      mean_speed: rows.reduce((a, r) => a + Math.abs(r.u.v), 0) / rows.length,
      mean_yaw_rate: rows.reduce((a, r) => a + Math.abs(r.u.w), 0) / rows.length,
      ...Object.fromEntries(names.map((n, i) => [`lifts_${n}`, lifts[i]])),
    },
    robot,
  };
  fs.writeFileSync(path.join(dir, "summary.json"), JSON.stringify(summary, null, 2) + "\n");
  return rows.length;
}

const USAGE =
  "usage: node make-fixture.mjs OUT_DIR [DURATION_S] [--robot chariot3|hexapod|octopod] [--no-wheels] [--gait-column]";
let args;
try {
  args = parseArgs({
    allowPositionals: true,
    options: {
      robot: { type: "string", default: "chariot3" },
      "no-wheels": { type: "boolean", default: false },
      "gait-column": { type: "boolean", default: false },
    },
  });
} catch (e) {
  console.error(`${e.message}\n${USAGE}`);
  process.exit(2);
}
const [outDir, durationText = "40"] = args.positionals;
const choice = ROBOTS[args.values.robot];
if (!outDir || choice === undefined || args.positionals.length > 2) {
  console.error(USAGE);
  process.exit(2);
}
const spec = args.values["no-wheels"] ? { ...choice, robot: { ...choice.robot, wheels: { present: false } } } : choice;
const n = writeRun(outDir, Number(durationText), spec, args.values["gait-column"]);
console.log(`wrote ${n} rows to ${path.join(outDir, "log.csv")}`);
