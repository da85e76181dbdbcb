// Measurements for docs/viewer.md (not a test): time to open the replay of a 40 s run, and the
// frame rate while it plays, in headless Chromium (software rendering: --disable-gpu).
//
// usage: [PEDGAIT_BIN=.../pedgait] node tests/measure.mjs [SECONDS_OF_PLAYBACK] [--uncapped]
// --uncapped: without Chromium's 60 Hz frame cap (and vsync), to see how many frames per second
// the page could render, not only whether it keeps up with the display.
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";

import { artifactsDir, launchBrowser, makeReplay } from "./helpers.mjs";

const args = process.argv.slice(2);
const uncapped = args.includes("--uncapped");
const seconds = Number(args.find((a) => !a.startsWith("--")) ?? 10);
fs.mkdirSync(artifactsDir, { recursive: true });
const replay = makeReplay(path.join(artifactsDir, "measure-40s"));
const rows = fs.readFileSync(path.join(replay.dir, "log.csv"), "utf8").trim().split("\n").length - 1;
const size = fs.statSync(replay.html).size;
const browser = await launchBrowser(uncapped ? ["--disable-frame-rate-limit", "--disable-gpu-vsync"] : []);
const results = [];
for (let run = 0; run < 3; ++run) {
  const page = await browser.context.newPage();
  const t0 = Date.now();
  await page.goto(pathToFileURL(replay.html).href);
  await page.waitForSelector("body[data-ready='1']", { timeout: 30000 });
  const wall = Date.now() - t0;
  const ready = await page.evaluate(() => window.pedgait.readyMs);
  // play at 1x and count animation frames, in the page's own clock
  const fps = await page.evaluate(async (s) => {
    const hook = window.pedgait;
    hook.seek(0);
    hook.setSpeed(1);
    hook.play();
    const f0 = hook.renderedFrames;
    const ms0 = hook.renderMs;
    const t = performance.now();
    await new Promise((r) => setTimeout(r, s * 1000));
    const frames = hook.renderedFrames - f0;
    const elapsed = performance.now() - t;
    return { fps: (frames * 1000) / elapsed, msPerFrame: (hook.renderMs - ms0) / frames };
  }, seconds);
  results.push({ wall, ready, ...fps });
  await page.close();
}
await browser.close();
console.log(
  `replay of ${rows} rows (${replay.source}), view.html ${(size / 1e6).toFixed(2)} MB` +
    (uncapped ? ", frame rate uncapped" : ""),
);
for (const r of results) {
  console.log(
    `open: ${r.wall} ms to ready (navigation start to first frame ${r.ready.toFixed(0)} ms); ` +
      `playback: ${r.fps.toFixed(1)} fps, ${r.msPerFrame.toFixed(2)} ms of update+render per frame`,
  );
}
