// Time-series plots under the scene (uPlot), all linked to one time cursor: command and limited
// speed, command and limited yaw rate, support pattern, normalized foot positions, t_m per leg.

import uPlot from "uplot";

import { legColor } from "./colors";
import type { Frame } from "./data";

const TM_DISPLAY_MAX = 3; // [s]; larger t_m (and inf) are drawn at the top edge

interface PlotSpec {
  id: string;
  title: string;
  series: uPlot.Series[];
  values: (f: Frame) => (number | null)[];
  range?: [number, number] | uPlot.Range.Function;
  yAxis?: uPlot.Axis;
  height: number; // [px]
}

const PLOT_HEIGHT = 140; // [px]

// auto range, but never narrower than +-0.1 around the data (a constant zero stays readable)
const paddedRange: uPlot.Range.Function = (_u, min, max) => {
  const lo = Math.min(min, max - 0.2, -0.1);
  const hi = Math.max(max, min + 0.2, 0.1);
  const pad = 0.08 * (hi - lo);
  return [lo - pad, hi + pad];
};

const finiteOrNull = (x: number): number | null => (Number.isFinite(x) ? x : null);

// The plots of a robot whose legs are named legNames (the order of robot.legs).
function plotSpecs(legNames: readonly string[]): PlotSpec[] {
  const n = legNames.length;
  const legSeries = (label: string, width = 1.5): uPlot.Series[] =>
    legNames.map((leg, i) => ({ label: `${leg} ${label}`, stroke: legColor(i), width }));
  // the support pattern keeps 18 px per leg from five legs on (four fit the common height)
  const supportHeight = Math.max(PLOT_HEIGHT, 68 + 18 * n);
  // the row labels are the leg names: room for the longest (about 7 px a character)
  const supportAxisSize = Math.max(44, 16 + 7 * Math.max(...legNames.map((l) => l.length)));
  return [
    {
      id: "speed",
      title: "speed v [m/s]",
      series: [
        { label: "command", stroke: "#888", width: 1.5, dash: [6, 4] },
        { label: "limited", stroke: "#1d4ed8", width: 2 },
      ],
      values: (f) => [f.cmdV, f.v],
      range: paddedRange,
      height: PLOT_HEIGHT,
    },
    {
      id: "yaw",
      title: "yaw rate ω [rad/s]",
      series: [
        { label: "command", stroke: "#888", width: 1.5, dash: [6, 4] },
        { label: "limited", stroke: "#c2410c", width: 2 },
      ],
      values: (f) => [f.cmdW, f.w],
      range: paddedRange,
      height: PLOT_HEIGHT,
    },
    {
      id: "support",
      title: "support pattern (bar = foot on the ground)",
      series: legSeries("support", 7),
      // one row per leg, the first leg of robot.legs at the top (row n), the last at the bottom (row 1)
      values: (f) => f.legs.map((leg, i) => (leg.phase === 0 ? n - i : null)),
      range: [0.4, n + 0.6],
      yAxis: {
        size: supportAxisSize,
        splits: () => legNames.map((_, i) => i + 1),
        values: (_u, splits) => splits.map((v) => legNames[n - v] ?? ""),
      },
      height: supportHeight,
    },
    {
      id: "lnorm",
      title: "normalized foot position l/l_max",
      series: legSeries("l/lmax"),
      values: (f) => f.legs.map((leg) => finiteOrNull(leg.lnorm)),
      range: [0, 1.05],
      height: PLOT_HEIGHT,
    },
    {
      id: "tm",
      title: `time to the movable limit t_m [s] (clipped at ${TM_DISPLAY_MAX})`,
      series: legSeries("t_m"),
      values: (f) => f.legs.map((leg) => (Number.isNaN(leg.tm) ? null : Math.min(leg.tm, TM_DISPLAY_MAX))),
      range: [0, TM_DISPLAY_MAX * 1.02],
      height: PLOT_HEIGHT,
    },
  ];
}

export class Plots {
  private readonly specs: PlotSpec[];
  private readonly plots: uPlot[] = [];
  private readonly cursors: HTMLDivElement[] = [];
  private time = 0;

  constructor(
    private readonly container: HTMLElement,
    legNames: readonly string[],
    private readonly onSeek: (t: number) => void,
  ) {
    this.specs = plotSpecs(legNames);
    const sync = uPlot.sync("pedgait");
    for (const [k, spec] of this.specs.entries()) {
      const box = document.createElement("div");
      box.className = "plot";
      box.dataset["plot"] = spec.id;
      box.dataset["series"] = String(spec.series.length);
      container.appendChild(box);
      const plotScale: uPlot.Scale = spec.range === undefined ? {} : { range: spec.range };
      const opts: uPlot.Options = {
        title: spec.title,
        width: 400,
        height: spec.height,
        scales: { x: { time: false }, y: plotScale },
        series: [{ label: "t [s]" }, ...spec.series],
        axes: [{}, spec.yAxis ?? { size: 44 }],
        cursor: { sync: { key: sync.key }, drag: { x: false, y: false } },
        legend: { live: true },
        // the cursor follows the scale whenever the plot is redrawn (new data, resize)
        hooks: { draw: [() => this.placeCursor(k)] },
      };
      const plot = new uPlot(opts, [[], ...spec.series.map(() => [])], box);
      const cursor = document.createElement("div");
      cursor.className = "time-cursor";
      plot.over.appendChild(cursor);
      this.attachSeek(plot);
      this.plots.push(plot);
      this.cursors.push(cursor);
    }
    this.resize();
    new ResizeObserver(() => this.resize()).observe(container);
  }

  // number of data series (without the time axis) of each plot
  seriesCounts(): number[] {
    return this.plots.map((p) => p.series.length - 1);
  }

  private attachSeek(plot: uPlot): void {
    let dragging = false;
    const seekAt = (e: MouseEvent): void => {
      const rect = plot.over.getBoundingClientRect();
      this.onSeek(plot.posToVal(e.clientX - rect.left, "x"));
    };
    plot.over.addEventListener("mousedown", (e) => {
      dragging = true;
      seekAt(e);
    });
    plot.over.addEventListener("mousemove", (e) => {
      if (dragging && (e.buttons & 1) !== 0) seekAt(e);
    });
    window.addEventListener("mouseup", () => {
      dragging = false;
    });
  }

  private resize(): void {
    const columns = this.container.clientWidth > 1100 ? 3 : this.container.clientWidth > 700 ? 2 : 1;
    const width = Math.floor(this.container.clientWidth / columns) - 12;
    this.plots.forEach((p, k) => p.setSize({ width: Math.max(200, width), height: this.specs[k]?.height ?? PLOT_HEIGHT }));
    this.setTime(this.time);
  }

  setFrames(frames: readonly Frame[]): void {
    const t = frames.map((f) => f.t);
    this.specs.forEach((spec, k) => {
      const columns: (number | null)[][] = spec.series.map(() => new Array<number | null>(frames.length));
      frames.forEach((f, i) => {
        spec.values(f).forEach((value, s) => {
          (columns[s] as (number | null)[])[i] = value;
        });
      });
      (this.plots[k] as uPlot).setData([t, ...columns] as uPlot.AlignedData);
    });
    this.setTime(this.time);
  }

  // Move the time cursor to t [s].
  setTime(t: number): void {
    this.time = t;
    for (let k = 0; k < this.plots.length; ++k) this.placeCursor(k);
  }

  private placeCursor(k: number): void {
    const plot = this.plots[k];
    const cursor = this.cursors[k];
    if (plot === undefined || cursor === undefined) return;
    const left = plot.valToPos(this.time, "x");
    const inside = Number.isFinite(left) && left >= 0 && left <= plot.over.clientWidth;
    cursor.style.display = inside ? "block" : "none";
    cursor.style.transform = `translateX(${left}px)`;
  }
}
