// Entry point: a replay when the page carries a run (view.html written by `pedgait run`), live
// mode when it is served by `pedgait serve`.

import "uplot/dist/uPlot.min.css";
import "./style.css";

import { parseFrames } from "./data";
import type { Frames, Summary } from "./data";
import { startLive } from "./live";
import { startReplay } from "./replay";
import { parseRobot } from "./robot";

interface EmbeddedRun {
  summary: Omit<Summary, "robot"> & { robot: unknown }; // the robot is checked by parseRobot
  log_csv: string;
}

// The run's robot checked, its log parsed for the robot's legs; throws a message naming the file.
function readRun(run: EmbeddedRun): [Summary, Frames] {
  if (typeof run.summary !== "object" || run.summary === null) throw new Error("summary.json: not an object");
  if (typeof run.log_csv !== "string") throw new Error("log.csv: missing");
  const robot = parseRobot(run.summary.robot, "summary.json");
  const frames = parseFrames(run.log_csv, robot.legs.map((leg) => leg.name));
  return [{ ...run.summary, robot }, frames];
}

function fail(message: string): void {
  const box = document.getElementById("message") as HTMLElement;
  box.textContent = message;
  box.hidden = false;
  document.body.dataset["error"] = message;
}

async function main(): Promise<void> {
  const element = document.getElementById("pedgait-data");
  const run = JSON.parse(element?.textContent ?? "null") as EmbeddedRun | null;
  if (run !== null) {
    startReplay(...readRun(run));
  } else if (location.protocol === "http:" || location.protocol === "https:") {
    await startLive();
  } else {
    fail("This page carries no run data: open the view.html that `pedgait run` writes, or `pedgait serve`.");
  }
}

main().catch((e: unknown) => fail(e instanceof Error ? e.message : String(e)));
