// What replay and live mode share: the scene, the plots, the side panel, and the page's
// scripting hook `window.pedgait` (used by the end-to-end tests and for measurements).

import type { Frame } from "./data";
import { legForwardKinematics } from "./geometry";
import { legendPanel, StatePanel } from "./panel";
import { Plots } from "./plots";
import type { RobotInfo } from "./robot";
import { RobotScene } from "./scene";
import type { SceneContents } from "./scene";

export interface PedgaitHook {
  mode: "replay" | "live";
  readyMs: number; // time from navigation start to the first rendered frame [ms]
  renderedFrames: number; // animation frames rendered so far (an unchanged scene is not redrawn)
  renderMs: number; // time spent in those frames' scene updates and rendering [ms]
  row: () => number;
  seriesCounts: () => number[];
  // largest distance [m] between the forward kinematics of the logged joint angles and the
  // logged foot target, over the legs of the current frame (NaN without joint columns)
  kinematicsError: () => number;
  // the legs, feet, workspaces and wheels in the 3-D scene (its objects, by leg name)
  sceneContents: () => SceneContents;
  seek?: (t: number) => void;
  play?: () => void;
  pause?: () => void;
  setSpeed?: (factor: number) => void;
}

declare global {
  interface Window {
    pedgait?: PedgaitHook;
  }
}

export class Shell {
  readonly scene: RobotScene;
  readonly plots: Plots;
  readonly panel: StatePanel;
  readonly side: HTMLElement;
  readonly bar: HTMLElement;
  current: Frame | null = null;
  currentRow = -1;
  readonly hook: PedgaitHook;

  constructor(
    readonly robot: RobotInfo,
    mode: "replay" | "live",
    onSeek: (t: number) => void,
  ) {
    this.bar = document.getElementById("bar") as HTMLElement;
    this.side = document.getElementById("side") as HTMLElement;
    this.scene = new RobotScene(document.getElementById("view") as HTMLElement, robot);
    const legNames = robot.legs.map((leg) => leg.name);
    this.plots = new Plots(document.getElementById("plots") as HTMLElement, legNames, onSeek);
    this.panel = new StatePanel(this.side, legNames);
    document.body.dataset["mode"] = mode;
    document.body.dataset["renderer"] = this.scene.software ? "software" : "gpu";

    const follow = document.createElement("label");
    follow.innerHTML = `<input type="checkbox" id="follow" checked> follow`;
    this.bar.appendChild(follow);
    (follow.querySelector("input") as HTMLInputElement).addEventListener("change", (e) => {
      this.scene.follow = (e.target as HTMLInputElement).checked;
    });

    this.hook = {
      mode,
      readyMs: Number.NaN,
      renderedFrames: 0,
      renderMs: 0,
      row: () => this.currentRow,
      seriesCounts: () => this.plots.seriesCounts(),
      kinematicsError: () => this.kinematicsError(),
      sceneContents: () => this.scene.contents(),
    };
    window.pedgait = this.hook;
  }

  addLegend(): void {
    legendPanel(this.side);
  }

  // Show cycle `row` (frame f) in the panel and `drawn` (f, or a state between f and the next
  // cycle) in the scene.
  show(f: Frame, row: number, travelled: number, dirV: number, dirW: number, drawn: Frame = f): void {
    const start = performance.now();
    if (row !== this.currentRow || f !== this.current) this.panel.update(f, row);
    this.current = f;
    this.currentRow = row;
    this.scene.setFrame(drawn, travelled, dirV, dirW);
    this.hook.renderMs += performance.now() - start;
  }

  // One animation frame: render, count, mark the page ready after the first.
  render(): void {
    const start = performance.now();
    if (!this.scene.render()) return;
    this.hook.renderMs += performance.now() - start;
    ++this.hook.renderedFrames;
    if (Number.isNaN(this.hook.readyMs) && this.current !== null) {
      this.hook.readyMs = performance.now();
      document.body.dataset["ready"] = "1";
    }
  }

  private kinematicsError(): number {
    const f = this.current;
    if (f === null) return Number.NaN;
    let worst = 0;
    for (let i = 0; i < f.legs.length; ++i) {
      const leg = f.legs[i];
      const geometry = this.robot.legs[i];
      if (leg === undefined || geometry === undefined || leg.q === null) return Number.NaN;
      const foot = legForwardKinematics(this.robot, geometry, leg.q)[3] as [number, number, number];
      worst = Math.max(worst, Math.hypot(foot[0] - leg.foot[0], foot[1] - leg.foot[1], foot[2] - leg.foot[2]));
    }
    return worst;
  }
}

// Direction of the instantaneous trajectories (algorithm.md §2): the limited twist, else the command,
// else the last non-zero one before.
export class TrajectoryDirection {
  v = 1;
  w = 0;
  update(f: Frame): void {
    this.updateFrom(f.v, f.w, f.cmdV, f.cmdW);
  }
  updateFrom(v: number, w: number, cmdV: number, cmdW: number): void {
    if (Math.hypot(v, w) > 1e-9) {
      this.v = v;
      this.w = w;
    } else if (Math.hypot(cmdV, cmdW) > 1e-9) {
      this.v = cmdV;
      this.w = cmdW;
    }
  }
}
