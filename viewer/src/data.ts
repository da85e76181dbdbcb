// The run's data: robot geometry (summary.json "robot"), summary, and one frame per planner
// cycle parsed from log.csv rows (interfaces.md "Run log" plus the run command's extra columns).

import type { RobotInfo } from "./robot";

export const PHASE_NAMES = ["support", "lifting", "swinging", "placing"] as const;
export type PhaseName = (typeof PHASE_NAMES)[number];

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
  gait: string | null; // the gait in force in the cycle (null when not logged)
  // why the legs are where they are (null / NaN / [] when the log has no why columns):
  margin: number; // stability margin of the support at the end of the cycle [m]
  lifted: string[]; // the legs that lifted in the cycle
  liftBy: string | null; // the leg whose prediction set the lift off
  liftWhy: string | null; // the rule: chain, first_in_line, at_limit, may_not_wait, idle, make_room
  lastLift: LiftInfo | null; // the last lift up to this cycle (this one's, when it had one)
  legs: LegFrame[]; // in the order of robot.legs
}

export interface LiftInfo {
  t: number; // [s] end of the cycle of the lift
  lifted: string[];
  liftBy: string | null;
  liftWhy: string | null;
}

// The rules that set a lift off, in words (log.csv's lift_why).
export const LIFT_REASONS: Record<string, string> = {
  chain: "its turn in the chain of returns came",
  first_in_line: "first in line after a put-down",
  at_limit: "a foot at its movable limit",
  may_not_wait: "waiting a cycle would break the schedule",
  idle: "all legs down, first in line",
  make_room: "returns to its target so that a leg due can lift with the margin held",
};

// Number as written by the C++ side ("inf", "-inf", "nan", "" for an empty cell).
export function parseNumber(cell: string | undefined): number {
  if (cell === undefined || cell === "") return Number.NaN;
  if (cell === "inf") return Number.POSITIVE_INFINITY;
  if (cell === "-inf") return Number.NEGATIVE_INFINITY;
  return Number(cell);
}

export class LogParseError extends Error {}

// The columns every log has, before the legs' (interfaces.md "Run log").
const BODY_COLUMNS = ["t", "cmd_v", "cmd_w", "v", "w", "x", "y", "yaw"] as const;
// Each leg's columns, `<name>_<column>`: required, then optional (joint angles, target landing
// point x_d, swing speed factor C_rt).
const LEG_COLUMNS = ["phase", "x", "y", "z", "lnorm", "tm"] as const;
const LEG_EXTRA_COLUMNS = ["hip_yaw", "hip_pitch", "knee", "xdx", "xdy", "crt"] as const;
// the joint columns' names in logs of earlier versions
const OLD_JOINT_COLUMNS: Record<string, string> = { hip_yaw: "q1", hip_pitch: "q2", knee: "q3" };
type LegColumn = (typeof LEG_COLUMNS)[number] | (typeof LEG_EXTRA_COLUMNS)[number];

// Where the legs and the columns come from, for the messages.
export interface Sources {
  robot: string; // "summary.json"
  log: string; // "log.csv"
}

// Column positions of a log.csv header, found by name for the legs of the robot (in its order),
// so that rows can be parsed one at a time (live mode streams rows with the same header).
export class RowParser {
  private readonly body: Record<
    (typeof BODY_COLUMNS)[number] | "scale" | "gait" | "margin" | "lifted" | "lift_by" | "lift_why",
    number
  >;
  private readonly legs: Record<LegColumn, number>[]; // -1: not in the header
  private lastLift: LiftInfo | null = null; // rows are parsed in order

  constructor(
    header: string,
    private readonly legNames: readonly string[],
    private readonly sources: Sources = { robot: "summary.json", log: "log.csv" },
  ) {
    const names = header.trim().split(",").map((name) => name.trim());
    const col = new Map(names.map((name, i) => [name, i]));
    const require = (name: string): number => {
      const i = col.get(name);
      if (i === undefined) throw new LogParseError(`${sources.log}: header has no column "${name}"`);
      return i;
    };
    // the legs of the header are the prefixes of its *_phase columns
    const logLegs = names.filter((n) => n.endsWith("_phase")).map((n) => n.slice(0, -"_phase".length));
    const missing = legNames.filter((n) => !logLegs.includes(n));
    const extra = logLegs.filter((n) => !legNames.includes(n));
    if (missing.length > 0 || extra.length > 0) {
      const list = (xs: readonly string[]): string => (xs.length === 0 ? "none" : xs.join(", "));
      const details = [
        missing.length > 0 ? `${sources.log} has no columns for ${list(missing)}` : "",
        extra.length > 0 ? `${sources.robot} names no leg ${list(extra)}` : "",
      ].filter((d) => d !== "");
      throw new LogParseError(
        `The legs of ${sources.robot} (${list(legNames)}) and of ${sources.log} (${list(logLegs)}) disagree: ` +
          `${details.join("; ")}. Were they written by the same run?`,
      );
    }
    const body = Object.fromEntries(BODY_COLUMNS.map((c) => [c, require(c)]));
    const optional = (name: string): number => col.get(name) ?? -1;
    this.body = {
      ...body,
      scale: optional("scale"),
      gait: optional("gait"),
      margin: optional("margin"),
      lifted: optional("lifted"),
      lift_by: optional("lift_by"),
      lift_why: optional("lift_why"),
    } as RowParser["body"];
    this.legs = legNames.map((leg) => {
      const required = LEG_COLUMNS.map((c) => [c, require(`${leg}_${c}`)]);
      const extra = LEG_EXTRA_COLUMNS.map((c) => {
        const old = OLD_JOINT_COLUMNS[c];
        return [c, col.get(`${leg}_${c}`) ?? (old === undefined ? undefined : col.get(`${leg}_${old}`)) ?? -1];
      });
      return Object.fromEntries([...required, ...extra]) as Record<LegColumn, number>;
    });
  }

  parse(line: string, lineNumber: number): Frame {
    const frame = this.parseAlone(line, lineNumber);
    if (frame.lifted.length > 0) {
      this.lastLift = { t: frame.t, lifted: frame.lifted, liftBy: frame.liftBy, liftWhy: frame.liftWhy };
    }
    frame.lastLift = this.lastLift;
    return frame;
  }

  // One row on its own: lastLift is this row's lift or null (parse() carries it from row to row).
  parseAlone(line: string, lineNumber: number): Frame {
    const cells = line.split(",");
    const num = (i: number): number => (i < 0 ? Number.NaN : parseNumber(cells[i]));
    const legs = this.legs.map((c, k): LegFrame => {
      const phaseText = cells[c.phase] ?? "";
      const phase = PHASE_NAMES.indexOf(phaseText as PhaseName);
      if (phase < 0) {
        const leg = this.legNames[k] ?? "";
        throw new LogParseError(`${this.sources.log}:${lineNumber}: ${leg}_phase: unknown phase "${phaseText}"`);
      }
      const q: [number, number, number] = [num(c.hip_yaw), num(c.hip_pitch), num(c.knee)];
      const xd: [number, number] = [num(c.xdx), num(c.xdy)];
      return {
        phase,
        foot: [num(c.x), num(c.y), num(c.z)],
        lnorm: num(c.lnorm),
        tm: num(c.tm),
        q: q.every(Number.isFinite) ? q : null,
        xd: xd.every(Number.isFinite) ? xd : null,
        crt: num(c.crt),
      };
    });
    const text = (i: number): string => (i < 0 ? "" : (cells[i] ?? "").trim());
    const gaitText = text(this.body.gait);
    const b = this.body;
    const lifted = text(b.lifted);
    const frame: Frame = {
      t: num(b.t),
      cmdV: num(b.cmd_v),
      cmdW: num(b.cmd_w),
      v: num(b.v),
      w: num(b.w),
      x: num(b.x),
      y: num(b.y),
      yaw: num(b.yaw),
      scale: num(b.scale),
      gait: gaitText === "" ? null : gaitText,
      margin: num(b.margin),
      lifted: lifted === "" ? [] : lifted.split("+"),
      liftBy: text(b.lift_by) === "" ? null : text(b.lift_by),
      liftWhy: text(b.lift_why) === "" ? null : text(b.lift_why),
      lastLift: null,
      legs,
    };
    if (frame.lifted.length > 0) {
      frame.lastLift = { t: frame.t, lifted: frame.lifted, liftBy: frame.liftBy, liftWhy: frame.liftWhy };
    }
    if (![frame.t, frame.v, frame.w, frame.x, frame.y, frame.yaw].every(Number.isFinite)) {
      throw new LogParseError(`${this.sources.log}:${lineNumber}: non-numeric time, twist or pose`);
    }
    return frame;
  }
}

export function parseLog(text: string, legNames: readonly string[]): Frame[] {
  const lines = text.split(/\r?\n/);
  const header = lines[0];
  if (header === undefined || header.trim() === "") throw new LogParseError("log.csv is empty");
  const parser = new RowParser(header, legNames);
  const frames: Frame[] = [];
  for (let i = 1; i < lines.length; ++i) {
    const line = lines[i];
    if (line === undefined || line.trim() === "") continue;
    frames.push(parser.parse(line, i + 1));
  }
  return frames;
}

// A run's frames by index: all parsed up front (a short run), or each parsed when it is first
// shown (LazyFrames, a long one).
export interface Frames {
  readonly length: number;
  at(i: number): Frame;
  t(i: number): number; // the time of row i, without parsing the row
  // the limited twist and the command of row i, without parsing the row: [v, w, cmdV, cmdW]
  motion(i: number): [number, number, number, number];
}

export class ArrayFrames implements Frames {
  constructor(private readonly frames: readonly Frame[]) {}
  get length(): number {
    return this.frames.length;
  }
  at(i: number): Frame {
    return this.frames[i] as Frame;
  }
  t(i: number): number {
    return (this.frames[i] as Frame).t;
  }
  motion(i: number): [number, number, number, number] {
    const f = this.frames[i] as Frame;
    return [f.v, f.w, f.cmdV, f.cmdW];
  }
}

// Runs with more rows than this are parsed row by row as they are shown.
export const LAZY_ROWS = 20000;
const CACHE_ROWS = 4096; // parsed rows kept (the playback's neighbourhood)

// The cell `column` of a CSV line (no quoting: the logs pedgait writes have none).
function cellOf(line: string, column: number): string {
  let from = 0;
  for (let c = 0; c < column; ++c) {
    const comma = line.indexOf(",", from);
    if (comma < 0) return "";
    from = comma + 1;
  }
  const end = line.indexOf(",", from);
  return line.slice(from, end < 0 ? line.length : end);
}

// The rows of a long log: the lines split, and in one pass over them the times, the twists and
// commands, and the last row with a lift up to each row (the few cells these need); a row is
// parsed (and checked) when it is first asked for, and kept among the last CACHE_ROWS parsed.
export class LazyFrames implements Frames {
  private readonly lines: string[] = [];
  private readonly lineNumbers: number[] = [];
  private readonly times: Float64Array;
  private readonly twists: Float64Array; // v, w, cmd_v, cmd_w per row
  private readonly liftRows: Int32Array; // the last row <= i with a lift, or -1
  private readonly parser: RowParser;
  private readonly cache = new Map<number, Frame>();

  constructor(text: string, legNames: readonly string[]) {
    const all = text.split(/\r?\n/);
    const header = all[0];
    if (header === undefined || header.trim() === "") throw new LogParseError("log.csv is empty");
    this.parser = new RowParser(header, legNames);
    const names = header.split(",").map((name) => name.trim());
    const column = (name: string): number => names.indexOf(name);
    const [tCol, vCol, wCol, cvCol, cwCol] = ["t", "v", "w", "cmd_v", "cmd_w"].map(column) as [
      number,
      number,
      number,
      number,
      number,
    ];
    const liftedCol = column("lifted");
    for (let i = 1; i < all.length; ++i) {
      const line = all[i] as string;
      if (line.trim() === "") continue;
      this.lines.push(line);
      this.lineNumbers.push(i + 1);
    }
    const n = this.lines.length;
    this.times = new Float64Array(n);
    this.twists = new Float64Array(4 * n);
    this.liftRows = new Int32Array(n);
    let last = Number.NEGATIVE_INFINITY;
    let lastLift = -1;
    this.lines.forEach((line, k) => {
      const t = parseNumber(cellOf(line, tCol));
      if (!Number.isFinite(t) || t < last) {
        throw new LogParseError(`log.csv:${this.lineNumbers[k]}: t: not a time after the row before`);
      }
      this.times[k] = t;
      last = t;
      this.twists[4 * k] = parseNumber(cellOf(line, vCol));
      this.twists[4 * k + 1] = parseNumber(cellOf(line, wCol));
      this.twists[4 * k + 2] = parseNumber(cellOf(line, cvCol));
      this.twists[4 * k + 3] = parseNumber(cellOf(line, cwCol));
      if (liftedCol >= 0 && cellOf(line, liftedCol).trim() !== "") lastLift = k;
      this.liftRows[k] = lastLift;
    });
    // the first and the last row parsed now: a log that does not parse says so at once
    if (n > 0) {
      this.at(0);
      this.at(n - 1);
    }
  }

  get length(): number {
    return this.lines.length;
  }

  t(i: number): number {
    return this.times[i] as number;
  }

  motion(i: number): [number, number, number, number] {
    const m = this.twists;
    return [m[4 * i] as number, m[4 * i + 1] as number, m[4 * i + 2] as number, m[4 * i + 3] as number];
  }

  at(i: number): Frame {
    const cached = this.cache.get(i);
    if (cached !== undefined) return cached;
    const frame = this.parseRow(i);
    // the last lift up to this row (as parse() carries it from row to row)
    const liftRow = this.liftRows[i] as number;
    if (frame.lastLift === null && liftRow >= 0 && liftRow !== i) {
      frame.lastLift = (this.cache.get(liftRow) ?? this.parseRow(liftRow)).lastLift;
    }
    if (this.cache.size >= CACHE_ROWS) {
      const oldest = this.cache.keys().next().value as number;
      this.cache.delete(oldest);
    }
    this.cache.set(i, frame);
    return frame;
  }

  private parseRow(i: number): Frame {
    return this.parser.parseAlone(this.lines[i] as string, this.lineNumbers[i] as number);
  }
}

// The frames of a log: parsed at once up to LAZY_ROWS rows, else row by row when shown.
export function parseFrames(text: string, legNames: readonly string[]): Frames {
  let rows = 0;
  for (let at = text.indexOf("\n"); at >= 0 && rows <= LAZY_ROWS + 1; at = text.indexOf("\n", at + 1)) ++rows;
  return rows <= LAZY_ROWS + 1 ? new ArrayFrames(parseLog(text, legNames)) : new LazyFrames(text, legNames);
}

// Every k-th row index (and the last) so that at most `max` are taken: the rows the plots and the
// path of a long run are drawn from.
export function sampleRows(length: number, max: number): number[] {
  const step = Math.max(1, Math.ceil(length / max));
  const rows: number[] = [];
  for (let i = 0; i < length; i += step) rows.push(i);
  if (length > 0 && rows[rows.length - 1] !== length - 1) rows.push(length - 1);
  return rows;
}

// Index of the last frame with t <= time (0 before the first frame).
export function frameIndexAt(frames: Frames, time: number): number {
  let lo = 0;
  let hi = frames.length - 1;
  if (hi < 0) return -1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames.t(mid) <= time + 1e-9) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// Index of the next frame after `from` where any leg changes phase, or -1.
export function nextEventIndex(frames: Frames, from: number, direction: 1 | -1): number {
  if (from < 0 || from >= frames.length) return -1;
  for (let i = from + direction; i >= 0 && i < frames.length; i += direction) {
    const prev = frames.at(i - direction);
    const cur = frames.at(i);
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
