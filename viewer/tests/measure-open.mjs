// Measurements for docs/viewer.md (not a test): time to open a run's view.html, from the start
// of the page load to the viewer's "ready" (the log parsed and the first frame drawn), in
// headless Chromium; the least and the median of three loads.
//
// usage: node tests/measure-open.mjs RUN_DIR/view.html
import fs from "node:fs";
import { pathToFileURL } from "node:url";

import { launchBrowser } from "./helpers.mjs";

const file = process.argv[2];
if (!file || !fs.existsSync(file)) {
  console.error("usage: node tests/measure-open.mjs RUN_DIR/view.html");
  process.exit(2);
}
const size = fs.statSync(file).size;
const browser = await launchBrowser();
const walls = [];
const readies = [];
let frames = 0;
for (let run = 0; run < 3; ++run) {
  const page = await browser.context.newPage();
  const t0 = Date.now();
  await page.goto(pathToFileURL(file).href, { timeout: 120000 });
  await page.waitForSelector("body[data-ready='1']", { timeout: 120000 });
  walls.push(Date.now() - t0);
  readies.push(await page.evaluate(() => window.pedgait.readyMs));
  frames = await page.evaluate(() => window.pedgait.seriesCounts());
  await page.close();
}
await browser.close();
const sorted = (a) => [...a].sort((x, y) => x - y);
console.log(
  JSON.stringify({
    file,
    bytes: size,
    frames,
    open_ms_min: sorted(walls)[0],
    open_ms_median: sorted(walls)[1],
    ready_ms_median: sorted(readies)[1],
  }),
);
