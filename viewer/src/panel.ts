// Side panel: the current cycle's gait, twist and legs (also exposed as data attributes for tests
// and scripts), the run's summary metrics, and the colour legend.

import { LIFT_REASONS, PHASE_NAMES } from "./data";
import type { Frame } from "./data";
import { PHASE_COLORS } from "./colors";

const fmt = (x: number, digits = 3): string =>
  Number.isNaN(x) ? "–" : x === Infinity ? "∞" : x === -Infinity ? "−∞" : x.toFixed(digits);

export class StatePanel {
  private readonly root: HTMLElement;
  private readonly twist: HTMLElement;
  private readonly why: HTMLElement;
  private readonly cells: { phase: HTMLElement; lnorm: HTMLElement; tm: HTMLElement; crt: HTMLElement }[] = [];

  constructor(parent: HTMLElement, legNames: readonly string[]) {
    this.root = document.createElement("section");
    this.root.id = "state";
    this.root.innerHTML = `<h2>Cycle</h2><div class="twist"></div><div class="why"></div>
      <table><thead><tr><th>leg</th><th>phase</th><th>l/l<sub>max</sub></th><th>t<sub>m</sub> [s]</th><th>C<sub>rt</sub></th></tr></thead>
      <tbody></tbody></table>`;
    this.twist = this.root.querySelector(".twist") as HTMLElement;
    this.why = this.root.querySelector(".why") as HTMLElement;
    const body = this.root.querySelector("tbody") as HTMLElement;
    for (const leg of legNames) {
      const tr = document.createElement("tr");
      tr.dataset["leg"] = leg;
      tr.innerHTML = `<td>${escapeHtml(leg)}</td><td class="phase"></td><td class="lnorm"></td><td class="tm"></td><td class="crt"></td>`;
      body.appendChild(tr);
      this.cells.push({
        phase: tr.querySelector(".phase") as HTMLElement,
        lnorm: tr.querySelector(".lnorm") as HTMLElement,
        tm: tr.querySelector(".tm") as HTMLElement,
        crt: tr.querySelector(".crt") as HTMLElement,
      });
    }
    parent.appendChild(this.root);
  }

  update(f: Frame, row: number): void {
    const phases = f.legs.map((l) => PHASE_NAMES[l.phase] ?? "?");
    this.root.dataset["row"] = String(row);
    this.root.dataset["t"] = String(f.t);
    this.root.dataset["phases"] = phases.join(",");
    this.root.dataset["x"] = String(f.x);
    this.root.dataset["y"] = String(f.y);
    this.root.dataset["yaw"] = String(f.yaw);
    this.root.dataset["v"] = String(f.v);
    this.root.dataset["w"] = String(f.w);
    // the gait in force, when the log has a gait column
    if (f.gait === null) delete this.root.dataset["gait"];
    else this.root.dataset["gait"] = f.gait;
    const gait = f.gait === null ? "" : `gait <b class="gait">${escapeHtml(f.gait)}</b><br>`;
    const limited = Number.isNaN(f.scale) ? "" : ` (s = ${fmt(f.scale, 2)})`;
    this.twist.innerHTML =
      gait +
      `t = ${fmt(f.t, 2)} s · row ${row + 1}<br>` +
      `command v ${fmt(f.cmdV, 2)} m/s, ω ${fmt(f.cmdW, 2)} rad/s<br>` +
      `limited v ${fmt(f.v, 2)} m/s, ω ${fmt(f.w, 2)} rad/s${limited}<br>` +
      `pose (${fmt(f.x, 2)}, ${fmt(f.y, 2)}) m, ${fmt((f.yaw * 180) / Math.PI, 1)}°`;
    this.showWhy(f);
    f.legs.forEach((leg, i) => {
      const c = this.cells[i];
      if (c === undefined) return;
      const name = phases[i] ?? "?";
      c.phase.textContent = name;
      c.phase.dataset["phase"] = name;
      c.phase.style.color = PHASE_COLORS[leg.phase] ?? "";
      c.lnorm.textContent = fmt(leg.lnorm, 2);
      c.tm.textContent = fmt(leg.tm, 2);
      c.crt.textContent = fmt(leg.crt, 2);
    });
  }

  // Why the legs are where they are: the support's stability margin, and the last lift up to this
  // cycle (the legs, the leg that set it off, the rule).
  private showWhy(f: Frame): void {
    const ds = this.root.dataset;
    if (Number.isNaN(f.margin)) delete ds["margin"];
    else ds["margin"] = String(f.margin);
    const lift = f.lastLift;
    let last = "";
    if (lift === null) {
      delete ds["lifted"];
      delete ds["liftBy"];
      delete ds["liftWhy"];
    } else {
      ds["lifted"] = lift.lifted.join("+");
      ds["liftBy"] = lift.liftBy ?? "";
      ds["liftWhy"] = lift.liftWhy ?? "";
      const rule = lift.liftWhy === null ? "" : (LIFT_REASONS[lift.liftWhy] ?? lift.liftWhy);
      const partners = lift.lifted.filter((leg) => leg !== lift.liftBy);
      last =
        `last lift at ${fmt(lift.t, 2)} s: <b>${escapeHtml(lift.lifted.join(" + "))}</b>` +
        (lift.liftBy === null ? "" : `, set off by ${escapeHtml(lift.liftBy)}`) +
        (rule === "" ? "" : ` (${escapeHtml(rule)})`) +
        (partners.length > 0 && lift.liftBy !== null && lift.lifted.includes(lift.liftBy)
          ? `, with ${escapeHtml(partners.join(", "))}`
          : "");
    }
    const margin = Number.isNaN(f.margin) ? "" : `support margin ${fmt(f.margin, 3)} m<br>`;
    this.why.innerHTML = margin + last;
  }
}

// The summary metrics, flattened: numbers, arrays of numbers (per leg), nested objects.
export function metricsPanel(parent: HTMLElement, title: string, metrics: Record<string, unknown>): void {
  const section = document.createElement("section");
  section.id = "metrics";
  section.innerHTML = `<h2>${escapeHtml(title)}</h2>`;
  const table = document.createElement("table");
  const add = (key: string, value: unknown): void => {
    if (typeof value === "number") {
      row(key, Number.isInteger(value) ? String(value) : value.toPrecision(4));
    } else if (Array.isArray(value) && value.every((v) => typeof v === "number")) {
      row(key, value.map((v: number) => (Number.isInteger(v) ? String(v) : v.toPrecision(3))).join(" · "));
    } else if (Array.isArray(value)) {
      row(key, `${value.length} entries`);
    } else if (value !== null && typeof value === "object") {
      for (const [k, v] of Object.entries(value as Record<string, unknown>)) add(`${key}.${k}`, v);
    } else {
      row(key, String(value));
    }
  };
  const row = (key: string, text: string): void => {
    const tr = document.createElement("tr");
    tr.innerHTML = `<td>${escapeHtml(key)}</td><td>${escapeHtml(text)}</td>`;
    table.appendChild(tr);
  };
  for (const [k, v] of Object.entries(metrics)) add(k, v);
  section.appendChild(table);
  parent.appendChild(section);
}

export function legendPanel(parent: HTMLElement): void {
  const section = document.createElement("section");
  section.id = "legend";
  section.innerHTML =
    "<h2>Legend</h2>" +
    PHASE_NAMES.map(
      (p, i) => `<span class="swatch" style="background:${PHASE_COLORS[i] ?? "#888"}"></span>${p} `,
    ).join("") +
    `<br><span class="swatch ring"></span>target landing point x<sub>d</sub>; line in the sector: instantaneous foot trajectory; blue: body path`;
  parent.appendChild(section);
}

export function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}
