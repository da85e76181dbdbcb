// Live mode, served by `pedgait serve`: state rows stream in over Server-Sent Events (the same
// columns as log.csv), commands go back by POST every 50 ms from the keyboard (arrows/WASD) or a
// gamepad. The server stops the robot when the commands stop coming (command timeout).

import { RowParser } from "./data";
import type { Frame } from "./data";
import { escapeHtml } from "./panel";
import { parseRobot } from "./robot";
import { Shell, TrajectoryDirection } from "./shell";

interface LiveInfo {
  gait: string;
  gaits: string[];
  simulator: string;
  cycle_time: number;
  command_timeout: number;
  header: string;
  robot: unknown; // checked by parseRobot
}

const KEEP_FRAMES = 4000; // frames kept for the plots (2 min at 30 ms)
const PLOT_WINDOW = 20; // [s] shown in the plots
const SEND_PERIOD = 50; // [ms]
const DEADZONE = 0.12;

const KEYS: Record<string, [number, number]> = {
  ArrowUp: [1, 0], w: [1, 0], W: [1, 0],
  ArrowDown: [-1, 0], s: [-1, 0], S: [-1, 0],
  ArrowLeft: [0, 1], a: [0, 1], A: [0, 1],
  ArrowRight: [0, -1], d: [0, -1], D: [0, -1],
};

export async function startLive(): Promise<void> {
  const response = await fetch("api/info");
  if (!response.ok) throw new Error(`pedgait serve: GET api/info answered ${response.status}`);
  const info = (await response.json()) as LiveInfo;
  const robot = parseRobot(info.robot, "api/info");
  const parser = new RowParser(
    info.header,
    robot.legs.map((leg) => leg.name),
    { robot: "api/info", log: "api/stream" },
  );
  const frames: Frame[] = [];
  const dir = new TrajectoryDirection();
  const shell = new Shell(robot, "live", () => undefined);
  document.title = `pedgait serve · ${info.gait}`;

  shell.bar.insertAdjacentHTML(
    "afterbegin",
    `<span class="title">live · ${escapeHtml(info.simulator)}</span>
     <label>gait <select id="gait">${info.gaits
       .map((g) => `<option${g === info.gait ? " selected" : ""}>${escapeHtml(g)}</option>`)
       .join("")}</select></label>
     <label>v<sub>max</sub> <input id="vmax" type="range" min="0.05" max="1" step="0.05" value="0.4"></label>
     <label>ω<sub>max</sub> <input id="wmax" type="range" min="0.05" max="1.5" step="0.05" value="0.5"></label>
     <span id="sent"></span><span id="link">connecting…</span>`,
  );
  const side = shell.side;
  side.insertAdjacentHTML(
    "beforeend",
    `<section id="help"><h2>Drive</h2>arrows or WASD: forward/back, turn; space: stop;
     a gamepad's left stick. A new gait takes over once no leg is in the air, the robot walking on
     (to or from a baseline gait the robot stops and its planner restarts).
     The robot stops by itself ${info.command_timeout} s after the last command.</section>`,
  );
  shell.addLegend();
  const gaitSelect = document.getElementById("gait") as HTMLSelectElement;
  const vmax = document.getElementById("vmax") as HTMLInputElement;
  const wmax = document.getElementById("wmax") as HTMLInputElement;
  const sent = document.getElementById("sent") as HTMLElement;
  const link = document.getElementById("link") as HTMLElement;

  // command from the held keys, or from the first gamepad's left stick
  const held = new Set<string>();
  window.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLSelectElement) return;
    if (e.key in KEYS || e.key === " ") e.preventDefault();
    if (e.key === " ") held.clear();
    else if (e.key in KEYS) held.add(e.key);
  });
  window.addEventListener("keyup", (e) => held.delete(e.key));
  window.addEventListener("blur", () => held.clear());
  function command(): [number, number] {
    for (const pad of navigator.getGamepads?.() ?? []) {
      if (pad === null || pad.axes.length < 2) continue;
      const x = pad.axes[0] ?? 0;
      const y = pad.axes[1] ?? 0;
      if (Math.hypot(x, y) > DEADZONE) return [-y * Number(vmax.value), -x * Number(wmax.value)];
    }
    let fv = 0;
    let fw = 0;
    for (const key of held) {
      const k = KEYS[key] as [number, number];
      fv += k[0];
      fw += k[1];
    }
    return [Math.sign(fv) * Number(vmax.value), Math.sign(fw) * Number(wmax.value)];
  }
  setInterval(() => {
    const [v, w] = command();
    sent.textContent = `sending v ${v.toFixed(2)} m/s, ω ${w.toFixed(2)} rad/s`;
    document.body.dataset["sentV"] = String(v);
    document.body.dataset["sentW"] = String(w);
    fetch("api/command", { method: "POST", body: JSON.stringify({ v, w }) }).catch(() => undefined);
  }, SEND_PERIOD);

  gaitSelect.addEventListener("change", () => {
    fetch("api/gait", { method: "POST", body: JSON.stringify({ gait: gaitSelect.value }) }).catch(
      () => undefined,
    );
    gaitSelect.blur();
  });

  const stream = new EventSource("api/stream");
  stream.onopen = () => {
    link.textContent = "connected";
    document.body.dataset["connected"] = "1";
  };
  stream.onerror = () => {
    link.textContent = "disconnected";
    document.body.dataset["connected"] = "0";
  };
  stream.addEventListener("gait", (e) => {
    const name = (e as MessageEvent<string>).data;
    gaitSelect.value = name;
    document.title = `pedgait serve · ${name}`;
    document.body.dataset["gait"] = name;
  });
  stream.onmessage = (e: MessageEvent<string>) => {
    const f = parser.parse(e.data, frames.length + 2);
    frames.push(f);
    if (frames.length > KEEP_FRAMES) frames.splice(0, frames.length - KEEP_FRAMES);
    dir.update(f);
    shell.scene.appendPath(f);
    shell.show(f, frames.length - 1, Number.MAX_SAFE_INTEGER, dir.v, dir.w);
  };

  // plots: the last PLOT_WINDOW seconds, redrawn a few times a second
  setInterval(() => {
    const newest = frames[frames.length - 1];
    if (newest === undefined) return;
    let start = frames.length - 1;
    while (start > 0 && (frames[start - 1] as Frame).t > newest.t - PLOT_WINDOW) --start;
    shell.plots.setFrames(frames.slice(start));
    shell.plots.setTime(newest.t);
  }, 250);

  function animate(): void {
    shell.render();
    requestAnimationFrame(animate);
  }
  requestAnimationFrame(animate);
}
