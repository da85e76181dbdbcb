// End-to-end: `pedgait serve` driven from the page in headless Chromium. Needs the C++ tool
// (PEDGAIT_BIN); skipped without it.
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { after, before, test } from "node:test";

import { artifactsDir, collectErrors, freePort, launchBrowser, pedgaitBin, startServe } from "./helpers.mjs";

const skip = pedgaitBin ? false : "PEDGAIT_BIN is not set (the C++ tool is needed)";
let server;
let browser;
let base;

const status = async () => (await fetch(`${base}api/status`)).json();
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function waitFor(predicate, what, timeoutMs = 5000) {
  const deadline = Date.now() + timeoutMs;
  let last;
  while (Date.now() < deadline) {
    last = await status();
    if (predicate(last)) return last;
    await sleep(50);
  }
  assert.fail(`${what}: not within ${timeoutMs} ms; last status ${JSON.stringify(last)}`);
}

before(async () => {
  if (skip) return;
  fs.mkdirSync(artifactsDir, { recursive: true });
  const port = await freePort();
  server = await startServe(["--gait", "trot", "--port", String(port), "--duration", "60"]);
  base = server.url;
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  if (server && server.child.exitCode === null) {
    const exited = new Promise((r) => server.child.once("exit", r));
    server.child.kill("SIGTERM");
    await exited;
  }
});

test("a key drives the robot, closing the page stops it", { skip }, async () => {
  const page = await browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(base);
  await page.waitForSelector("body[data-connected='1'][data-ready='1']", { timeout: 10000 });
  assert.equal(await page.evaluate(() => window.pedgait.mode), "live");
  const start = await status();
  assert.equal(start.v, 0, "at rest before any key");

  // hold the up arrow: the command reaches the planner and the body moves forward
  await page.keyboard.down("ArrowUp");
  const moving = await waitFor((s) => s.x > start.x + 0.05, "robot moving forward");
  assert.ok(moving.cmd_v > 0, `command v ${moving.cmd_v}`);
  assert.equal(moving.streams, 1);
  // the page shows the streamed pose
  const shownX = Number(await page.$eval("#state", (el) => el.dataset.x));
  assert.ok(shownX > start.x + 0.02, `page shows x = ${shownX}`);
  const shot = path.join(artifactsDir, "serve-driving.png");
  await page.screenshot({ path: shot });
  assert.ok(fs.statSync(shot).size > 20000);

  // close the page with the key still held: no stream, no commands -> command zero
  await page.close();
  const stopped = await waitFor((s) => s.streams === 0 && s.cmd_v === 0 && s.v === 0, "robot stopped", 3000);
  assert.equal(stopped.timed_out, true);
  await sleep(300);
  const later = await status();
  assert.equal(later.x, stopped.x, "the body does not move after the stop");
  assert.equal(later.y, stopped.y);
  assert.deepEqual(errors, []);
});

test("without commands the robot stops after the timeout", { skip }, async () => {
  // a client that stops sending (a hung page) while its stream stays open
  const page = await browser.context.newPage();
  await page.goto(base);
  await page.waitForSelector("body[data-connected='1']", { timeout: 10000 });
  await page.keyboard.down("ArrowUp");
  await waitFor((s) => s.v > 0, "robot moving");
  await page.evaluate(() => {
    const last = setInterval(() => undefined, 1000);
    for (let id = 0; id <= last; ++id) clearInterval(id);
  });
  const stopped = await waitFor((s) => s.v === 0 && s.cmd_v === 0, "robot stopped by the command timeout", 2000);
  assert.ok(stopped.command_age >= 0.5, `command age ${stopped.command_age}`);
  assert.equal(stopped.streams, 1, "the stream is still open");
  await page.close();
});

test("the gait switches from the page", { skip }, async () => {
  const page = await browser.context.newPage();
  await page.goto(base);
  await page.waitForSelector("body[data-connected='1']", { timeout: 10000 });
  await page.selectOption("#gait", "pace");
  const switched = await waitFor((s) => s.gait === "pace" && s.pending_gait === "", "gait switched to pace", 5000);
  // a PEDM gait is taken over by the running planner: no new planner, no reset of the feet
  assert.equal(switched.restarts, 0, "no restart");
  assert.ok(switched.gait_changes >= 1, `gait changes ${switched.gait_changes}`);
  await page.waitForSelector("body[data-gait='pace']", { timeout: 3000 });
  await page.close();
});

test("commands from other origins are refused", { skip }, async () => {
  const r = await fetch(`${base}api/command`, {
    method: "POST",
    headers: { Origin: "http://example.com" },
    body: JSON.stringify({ v: 1, w: 0 }),
  });
  assert.equal(r.status, 403);
  const bad = await fetch(`${base}api/command`, { method: "POST", body: '{"v": "fast"}' });
  assert.equal(bad.status, 400);
});
