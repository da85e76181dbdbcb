// The robot of a run (summary.json "robot", or api/info "robot" in live mode), checked once so
// that the scene, the plots and the panel can rely on it: any number of legs, named by the file,
// wheels optional. A wrong field is a message naming it, not a blank page.

// One leg's workspace and mounting, body frame [m], angles [rad] (algorithm.md §1.2).
export interface LegGeometry {
  name: string; // prefix of the leg's log.csv columns (FL_phase, L1_x, ...)
  base: [number, number]; // hip (centre of the sector) [m]
  inner_radius: number; // [m]
  outer_radius: number; // [m]
  angle_min: number; // [rad], from the hip's lateral outward direction toward the leg's end
  angle_max: number; // [rad]
  lateral_sign: number; // +1 left leg, -1 right leg
  end_sign: number; // +1 fore leg, -1 hind leg
  reference_point: [number, number]; // [m]
}

// Drive wheels on one axle across the body (axis along y).
export interface WheelsInfo {
  diameter: number; // [m]
  tread: number; // distance between the wheels' mid-planes [m]
  axle_x: number; // x of the axle in the body frame [m] (0: the body origin)
}

export interface RobotInfo {
  name: string;
  hip_height: number; // [m]
  links: { hip_offset: number; thigh: number; shank: number }; // [m]
  wheels: WheelsInfo | null; // null: a robot without wheels
  legs: LegGeometry[]; // in the order of the file; every per-leg list follows it
}

export class RobotError extends Error {}

type Json = Record<string, unknown>;

const isObject = (v: unknown): v is Json => typeof v === "object" && v !== null && !Array.isArray(v);

// The fields of one leg that are numbers, and those that are points (x, y).
const LEG_NUMBERS = ["inner_radius", "outer_radius", "angle_min", "angle_max", "lateral_sign", "end_sign"] as const;
const LEG_POINTS = ["base", "reference_point"] as const;
const LINKS = ["hip_offset", "thigh", "shank"] as const;

// source: where the robot came from, for the messages ("summary.json", "api/info").
export function parseRobot(raw: unknown, source: string): RobotInfo {
  const fail = (field: string, what: string): never => {
    throw new RobotError(`${source}: robot${field}: ${what}`);
  };
  const object = (v: unknown, field: string): Json => (isObject(v) ? v : fail(field, "missing or not an object"));
  const number = (v: unknown, field: string): number =>
    typeof v === "number" && Number.isFinite(v) ? v : fail(field, "missing or not a finite number");
  const point = (v: unknown, field: string): [number, number] =>
    Array.isArray(v) && v.length === 2 ? [number(v[0], `${field}[0]`), number(v[1], `${field}[1]`)] : fail(field, "not a point [x, y]");

  const robot = object(raw, "");
  const links = object(robot["links"], ".links");
  const rawLegs = robot["legs"];
  if (!Array.isArray(rawLegs) || rawLegs.length === 0) return fail(".legs", "missing or empty");
  const names = new Set<string>();
  const legs = rawLegs.map((rawLeg, i): LegGeometry => {
    const at = `.legs[${i}]`;
    const leg = object(rawLeg, at);
    const name = leg["name"];
    // a name is the prefix of CSV columns: no separator, no surrounding space
    if (typeof name !== "string" || !/^[^\s,"]+$/.test(name)) {
      return fail(`${at}.name`, "missing, empty or not a column prefix");
    }
    if (names.has(name)) return fail(`${at}.name`, `"${name}" names two legs`);
    names.add(name);
    const numbers = Object.fromEntries(LEG_NUMBERS.map((k) => [k, number(leg[k], `${at}.${k}`)]));
    const points = Object.fromEntries(LEG_POINTS.map((k) => [k, point(leg[k], `${at}.${k}`)]));
    return { name, ...numbers, ...points } as LegGeometry;
  });
  return {
    name: typeof robot["name"] === "string" ? robot["name"] : "",
    hip_height: number(robot["hip_height"], ".hip_height"),
    links: Object.fromEntries(LINKS.map((k) => [k, number(links[k], `.links.${k}`)])) as RobotInfo["links"],
    wheels: parseWheels(robot["wheels"], fail, number),
    legs,
  };
}

// Wheels absent (no key, null, or {"present": false}), or diameter and tread with an optional axle_x.
function parseWheels(
  raw: unknown,
  fail: (field: string, what: string) => never,
  number: (v: unknown, field: string) => number,
): WheelsInfo | null {
  if (raw === undefined || raw === null) return null;
  if (!isObject(raw)) return fail(".wheels", "not an object");
  const present = raw["present"];
  if (present !== undefined && typeof present !== "boolean") return fail(".wheels.present", "not true or false");
  if (present === false) return null;
  return {
    diameter: number(raw["diameter"], ".wheels.diameter"),
    tread: number(raw["tread"], ".wheels.tread"),
    axle_x: raw["axle_x"] === undefined ? 0 : number(raw["axle_x"], ".wheels.axle_x"),
  };
}
