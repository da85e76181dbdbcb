// Entry point: a replay when the page carries a run (view.html written by `pedgait run`), live
// mode when it is served by `pedgait serve`.

import "uplot/dist/uPlot.min.css";
import "./style.css";

import { parseLog } from "./data";
import type { Summary } from "./data";
import { startLive } from "./live";
import { startReplay } from "./replay";

interface EmbeddedRun {
  summary: Summary;
  log_csv: string;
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
    startReplay(run.summary, parseLog(run.log_csv));
  } else if (location.protocol === "http:" || location.protocol === "https:") {
    await startLive();
  } else {
    fail("This page carries no run data: open the view.html that `pedgait run` writes, or `pedgait serve`.");
  }
}

main().catch((e: unknown) => fail(e instanceof Error ? e.message : String(e)));
