// Shared by the end-to-end tests: Debian's Chromium through playwright-core, and the runs to show.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

import { chromium } from "playwright-core";

import { pedgaitBin } from "./serve-helpers.mjs";

// `pedgait serve` for the live tests (no browser needed there)
export { freePort, pedgaitBin, startServe } from "./serve-helpers.mjs";

export const viewerDir = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
export const repoDir = path.resolve(viewerDir, "..");
export const artifactsDir = path.join(viewerDir, "test-artifacts");
export const builtViewer = path.join(viewerDir, "dist", "index.html");

const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";

// extraArgs: more Chromium switches (tests/measure.mjs --uncapped lifts the 60 Hz frame cap)
export async function launchBrowser(extraArgs = []) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), "pedgait-chromium-"));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1400, height: 900 },
    args: [
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      ...extraArgs,
    ],
  });
  return {
    context,
    async close() {
      await context.close();
      fs.rmSync(userDataDir, { recursive: true, force: true });
    },
  };
}

// The page's console errors and uncaught exceptions, so that a test can fail on them.
export function collectErrors(page) {
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  return errors;
}

// The same injection as write_view_html in app/viewer.cpp, for runs made without the C++ tool.
export function injectRun(template, summaryText, logText) {
  const marker = '<script type="application/json" id="pedgait-data">null</script>';
  const at = template.indexOf(marker);
  if (at < 0) throw new Error("built viewer has no data marker");
  const json = JSON.stringify({ summary: JSON.parse(summaryText), log_csv: logText }).replace(/</g, "\\u003c");
  return (
    template.slice(0, at) +
    '<script type="application/json" id="pedgait-data">' + json + "</script>" +
    template.slice(at + marker.length)
  );
}

// A replay of paper-fig12 in dir: by the real tool when PEDGAIT_BIN is set, else the fixture.
// Returns { dir, html, source }.
export function makeReplay(dir, duration = 40) {
  fs.rmSync(dir, { recursive: true, force: true });
  const scenario = path.join(repoDir, "scenarios", "paper-fig12.yaml");
  if (pedgaitBin) {
    execFileSync(pedgaitBin, ["run", "--gait", "trot", "--scenario", scenario, "--out", dir], {
      stdio: ["ignore", "inherit", "inherit"],
    });
    // view.html from `pedgait run` itself, else from `pedgait view` (the same C++ function)
    if (!fs.existsSync(path.join(dir, "view.html"))) {
      execFileSync(pedgaitBin, ["view", dir], { stdio: ["ignore", "inherit", "inherit"] });
    }
    return { dir, html: path.join(dir, "view.html"), source: "pedgait" };
  }
  return { ...makeFixtureReplay(dir, [String(duration)]), source: "fixture" };
}

// A replay of tests/make-fixture.mjs run with `args` (duration, --robot, ...) in dir. `edit`
// may change the run before it goes into the page: it gets and returns { summary, log } (the
// parsed summary.json, the text of log.csv); dir keeps the files as written. Returns { dir, html }.
export function makeFixtureReplay(dir, args = [], edit = (run) => run) {
  fs.rmSync(dir, { recursive: true, force: true });
  execFileSync(process.execPath, [path.join(viewerDir, "tests", "make-fixture.mjs"), dir, ...args]);
  const run = edit({
    summary: JSON.parse(fs.readFileSync(path.join(dir, "summary.json"), "utf8")),
    log: fs.readFileSync(path.join(dir, "log.csv"), "utf8"),
  });
  const html = injectRun(fs.readFileSync(builtViewer, "utf8"), JSON.stringify(run.summary), run.log);
  fs.writeFileSync(path.join(dir, "view.html"), html);
  return { dir, html: path.join(dir, "view.html") };
}

// log.csv as { header: string[], rows: string[][] }
export function readCsv(file) {
  const lines = fs.readFileSync(file, "utf8").trim().split(/\r?\n/);
  return { header: lines[0].split(","), rows: lines.slice(1).map((l) => l.split(",")) };
}
