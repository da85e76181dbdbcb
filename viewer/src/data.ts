// The run's data: robot geometry (summary.json "robot"), summary, and one frame per planner
// cycle parsed from log.csv rows (interfaces.md "Run log" plus the run command's extra columns).

export const LEG_NAMES = ["FL", "FR", "HL", "HR"] as const;
export const PHASE_NAMES = ["support", "lifting", "swinging", "placing"] as const;
export type PhaseName = (typeof PHASE_NAMES)[number];

// One leg's workspace and mounting, body frame [m], angles [rad] (algorithm.md §1.2).
export interface LegGeometry {
  name: string;
  base: [number, number];
  inner_radius: number;
  outer_radius: number;
  angle_min: number;
  angle_max: number;
  lateral_sign: number; // +1 left leg, -1 right leg
  end_sign: number; // +1 fore leg, -1 hind leg
  reference_point: [number, number];
}

export interface RobotInfo {
  name: string;
  hip_height: number;
  links: { hip_offset: number; thigh: number; shank: number };
  wheels: { diameter: number; tread: number };
  legs: LegGeometry[];
}

export interface Summary {
  gait: string;
  scenario: string;
  simulator: string;
  duration: number;
  cycle_time: number;
  metrics: Record<string, unknown>;
  robot: RobotInfo;
}

export interface LegFrame {
  phase: number; // index into PHASE_NAMES
  foot: [number, number, number]; // foot target, body frame, z above ground [m]
  lnorm: number; // l / l_max (NaN in the air)
  tm: number; // t_m [s] (Infinity without limit, NaN in the air)
  q: [number, number, number] | null; // joint angles [rad], null when the log has none
  xd: [number, number] | null; // target landing point x_d, body frame [m]
  crt: number; // swing speed factor C_rt (NaN when not logged)
}

export interface Frame {
  t: number; // [s]
  cmdV: number; // command [m/s]
  cmdW: number; // [rad/s]
  v: number; // limited twist executed in the cycle [m/s]
  w: number; // [rad/s]
  x: number; // body pose in the world [m]
  y: number;
  yaw: number; // [rad]
  scale: number; // s in u' = s u (NaN when not logged)
  legs: LegFrame[];
}

// Number as written by the C++ side ("inf", "-inf", "nan", "" for an empty cell).
export function parseNumber(cell: string | undefined): number {
  if (cell === undefined || cell === "") return Number.NaN;
  if (cell === "inf") return Number.POSITIVE_INFINITY;
  if (cell === "-inf") return Number.NEGATIVE_INFINITY;
  return Number(cell);
}

export class LogParseError extends Error {}

// Column positions of a log.csv header, so that rows can be parsed one at a time (live mode
// streams rows with the same header).
export class RowParser {
  private readonly col: Map<string, number>;

  constructor(header: string) {
    this.col = new Map(header.trim().split(",").map((name, i) => [name.trim(), i]));
    for (const name of ["t", "cmd_v", "cmd_w", "v", "w", "x", "y", "yaw"]) this.require(name);
    for (const leg of LEG_NAMES) {
      for (const c of ["phase", "x", "y", "z", "lnorm", "tm"]) this.require(`${leg}_${c}`);
    }
  }

  private require(name: string): void {
    if (!this.col.has(name)) throw new LogParseError(`log.csv: header has no column "${name}"`);
  }

  private index(name: string): number {
    return this.col.get(name) ?? -1;
  }

  parse(line: string, lineNumber: number): Frame {
    const cells = line.split(",");
    const num = (name: string): number => {
      const i = this.index(name);
      return i < 0 ? Number.NaN : parseNumber(cells[i]);
    };
    const legs = LEG_NAMES.map((leg): LegFrame => {
      const phaseText = cells[this.index(`${leg}_phase`)] ?? "";
      const phase = PHASE_NAMES.indexOf(phaseText as PhaseName);
      if (phase < 0) {
        throw new LogParseError(`log.csv:${lineNumber}: ${leg}_phase: unknown phase "${phaseText}"`);
      }
      const q: [number, number, number] = [num(`${leg}_q1`), num(`${leg}_q2`), num(`${leg}_q3`)];
      const xd: [number, number] = [num(`${leg}_xdx`), num(`${leg}_xdy`)];
      return {
        phase,
        foot: [num(`${leg}_x`), num(`${leg}_y`), num(`${leg}_z`)],
        lnorm: num(`${leg}_lnorm`),
        tm: num(`${leg}_tm`),
        q: q.every(Number.isFinite) ? q : null,
        xd: xd.every(Number.isFinite) ? xd : null,
        crt: num(`${leg}_crt`),
      };
    });
    const frame: Frame = {
      t: num("t"),
      cmdV: num("cmd_v"),
      cmdW: num("cmd_w"),
      v: num("v"),
      w: num("w"),
      x: num("x"),
      y: num("y"),
      yaw: num("yaw"),
      scale: num("scale"),
      legs,
    };
    if (![frame.t, frame.v, frame.w, frame.x, frame.y, frame.yaw].every(Number.isFinite)) {
      throw new LogParseError(`log.csv:${lineNumber}: non-numeric time, twist or pose`);
    }
    return frame;
  }
}

export function parseLog(text: string): Frame[] {
  const lines = text.split(/\r?\n/);
  const header = lines[0];
  if (header === undefined || header.trim() === "") throw new LogParseError("log.csv is empty");
  const parser = new RowParser(header);
  const frames: Frame[] = [];
  for (let i = 1; i < lines.length; ++i) {
    const line = lines[i];
    if (line === undefined || line.trim() === "") continue;
    frames.push(parser.parse(line, i + 1));
  }
  return frames;
}

// Index of the last frame with t <= time (0 before the first frame).
export function frameIndexAt(frames: readonly Frame[], time: number): number {
  let lo = 0;
  let hi = frames.length - 1;
  if (hi < 0) return -1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if ((frames[mid] as Frame).t <= time + 1e-9) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// Index of the next frame after `from` where any leg changes phase, or -1.
export function nextEventIndex(frames: readonly Frame[], from: number, direction: 1 | -1): number {
  const start = frames[from];
  if (start === undefined) return -1;
  for (let i = from + direction; i >= 0 && i < frames.length; i += direction) {
    const prev = frames[i - direction] as Frame;
    const cur = frames[i] as Frame;
    if (cur.legs.some((leg, k) => leg.phase !== (prev.legs[k] as LegFrame).phase)) return i;
  }
  return -1;
}

// The state between two cycles for smooth playback: pose, feet and joint angles linear in time,
// phases and per-cycle values of the earlier cycle.
export function interpolateFrames(a: Frame, b: Frame, alpha: number): Frame {
  const mix = (x: number, y: number): number => x + (y - x) * alpha;
  return {
    ...a,
    x: mix(a.x, b.x),
    y: mix(a.y, b.y),
    yaw: mix(a.yaw, b.yaw),
    legs: a.legs.map((leg, i) => {
      const next = b.legs[i] as LegFrame;
      return {
        ...leg,
        foot: [mix(leg.foot[0], next.foot[0]), mix(leg.foot[1], next.foot[1]), mix(leg.foot[2], next.foot[2])],
        q:
          leg.q !== null && next.q !== null
            ? [mix(leg.q[0], next.q[0]), mix(leg.q[1], next.q[1]), mix(leg.q[2], next.q[2])]
            : leg.q,
      };
    }),
  };
}
