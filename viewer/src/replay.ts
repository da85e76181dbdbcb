// Replay of a finished run: play/pause, speed 0.25x-4x, scrubbing, step by cycle or to the next
// phase change, all linked to the plots' time cursor.

import { frameIndexAt, interpolateFrames, nextEventIndex, sampleRows } from "./data";
import type { Frames, Summary } from "./data";
import { escapeHtml, metricsPanel } from "./panel";
import { Shell, TrajectoryDirection } from "./shell";

const SPEEDS = [0.25, 0.5, 1, 2, 4];
// the plots and the path of a long run are drawn from at most so many rows (every k-th); the
// scene and the panel show every row
const MAX_DRAWN_ROWS = 8000;

export function startReplay(summary: Summary, frames: Frames): void {
  if (frames.length === 0) throw new Error("log.csv has no rows");
  const first = frames.at(0);
  const last = frames.at(frames.length - 1);
  let time = first.t;
  let playing = false;
  let speed = 1;
  let shownRow = -1;
  let lastNow = 0;

  // the rows drawn in the plots and the path (all of a short run)
  const drawnRows = sampleRows(frames.length, MAX_DRAWN_ROWS);
  const drawnFrames = drawnRows.map((i) => frames.at(i));
  const step = drawnRows.length > 1 ? (drawnRows[1] as number) : 1;
  // the path points travelled up to row r (the last row is the path's last point)
  const travelled = (r: number): number =>
    r >= frames.length - 1 ? drawnRows.length : Math.min(drawnRows.length, Math.floor(r / step) + 1);

  // trajectory direction of every row, computed once from the rows' twists and commands
  const dir = new TrajectoryDirection();
  const directions = new Float64Array(2 * frames.length);
  for (let i = 0; i < frames.length; ++i) {
    const [v, w, cmdV, cmdW] = frames.motion(i);
    dir.updateFrom(v, w, cmdV, cmdW);
    directions[2 * i] = dir.v;
    directions[2 * i + 1] = dir.w;
  }

  const shell = new Shell(summary.robot, "replay", (t) => seek(t));
  document.title = `pedgait · ${summary.gait} · ${summary.scenario}`;
  const bar = shell.bar;
  bar.insertAdjacentHTML(
    "afterbegin",
    `<span class="title">${escapeHtml(`${summary.gait} · ${summary.scenario} · ${summary.simulator}`)}</span>
     <button id="prev-event" title="previous phase change ([)">« event</button>
     <button id="prev-cycle" title="one cycle back (←)">◀</button>
     <button id="play" title="play/pause (space)">▶ play</button>
     <button id="next-cycle" title="one cycle on (→)">▶</button>
     <button id="next-event" title="next phase change (])">event »</button>
     <select id="speed" title="playback speed">${SPEEDS.map(
       (s) => `<option value="${s}"${s === 1 ? " selected" : ""}>${s}×</option>`,
     ).join("")}</select>
     <input id="scrub" type="range" min="${first.t}" max="${last.t}" step="${summary.cycle_time}" value="${first.t}">
     <span id="clock"></span>`,
  );
  const playButton = document.getElementById("play") as HTMLButtonElement;
  const scrub = document.getElementById("scrub") as HTMLInputElement;
  const clock = document.getElementById("clock") as HTMLElement;
  const speedSelect = document.getElementById("speed") as HTMLSelectElement;

  metricsPanel(shell.side, "Summary", {
    duration: summary.duration,
    cycle_time: summary.cycle_time,
    ...summary.metrics,
  });
  shell.addLegend();
  shell.scene.setPath(drawnFrames);
  shell.plots.setFrames(drawnFrames);

  function setPlaying(p: boolean): void {
    if (p && time >= last.t) time = first.t;
    playing = p;
    playButton.textContent = p ? "⏸ pause" : "▶ play";
    document.body.dataset["playing"] = p ? "1" : "0";
  }
  function seek(t: number): void {
    time = Math.min(last.t, Math.max(first.t, t));
    update();
  }
  function stepRow(delta: number): void {
    setPlaying(false);
    const row = Math.min(frames.length - 1, Math.max(0, frameIndexAt(frames, time) + delta));
    seek(frames.t(row));
  }
  function stepEvent(direction: 1 | -1): void {
    setPlaying(false);
    const row = nextEventIndex(frames, frameIndexAt(frames, time), direction);
    if (row >= 0) seek(frames.t(row));
  }
  function update(): void {
    const row = frameIndexAt(frames, time);
    const f = frames.at(row);
    const next = row + 1 < frames.length ? frames.at(row + 1) : undefined;
    // between two cycles the scene moves smoothly; the panel shows the cycle
    const drawn =
      next !== undefined && time > f.t ? interpolateFrames(f, next, (time - f.t) / (next.t - f.t)) : f;
    const v = directions[2 * row] as number;
    const w = directions[2 * row + 1] as number;
    shell.show(f, row, travelled(row), v, w, drawn);
    if (row !== shownRow) {
      shownRow = row;
      scrub.value = String(f.t);
      clock.textContent = `${f.t.toFixed(2)} / ${last.t.toFixed(2)} s`;
    }
    shell.plots.setTime(time);
  }

  playButton.addEventListener("click", () => setPlaying(!playing));
  scrub.addEventListener("input", () => {
    setPlaying(false);
    seek(Number(scrub.value));
  });
  speedSelect.addEventListener("change", () => {
    speed = Number(speedSelect.value);
  });
  (document.getElementById("prev-cycle") as HTMLElement).addEventListener("click", () => stepRow(-1));
  (document.getElementById("next-cycle") as HTMLElement).addEventListener("click", () => stepRow(1));
  (document.getElementById("prev-event") as HTMLElement).addEventListener("click", () => stepEvent(-1));
  (document.getElementById("next-event") as HTMLElement).addEventListener("click", () => stepEvent(1));
  window.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== "range") return;
    const actions: Record<string, () => void> = {
      " ": () => setPlaying(!playing),
      ArrowLeft: () => stepRow(-1),
      ArrowRight: () => stepRow(1),
      "[": () => stepEvent(-1),
      "]": () => stepEvent(1),
    };
    const action = actions[e.key];
    if (action !== undefined) {
      e.preventDefault();
      action();
    }
  });

  Object.assign(shell.hook, {
    seek,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setSpeed: (s: number) => {
      speed = s;
      speedSelect.value = String(s);
    },
  });

  function animate(now: number): void {
    if (playing) {
      time += (Math.min(now - lastNow, 100) / 1000) * speed;
      if (time >= last.t) {
        time = last.t;
        setPlaying(false);
      }
      update();
    }
    lastNow = now;
    shell.render();
    requestAnimationFrame(animate);
  }
  setPlaying(false);
  update();
  requestAnimationFrame((now) => {
    lastNow = now;
    animate(now);
  });
}
