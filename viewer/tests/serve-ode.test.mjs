// End-to-end: `pedgait serve --sim ode` (the physics simulation live) driven from the page in
// headless Chromium. Needs the C++ tool (PEDGAIT_BIN), built with the ODE simulator; skipped
// without it.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { after, before, test } from "node:test";

import { artifactsDir, collectErrors, freePort, launchBrowser, pedgaitBin, startServe } from "./helpers.mjs";

// the simulators this build of the tool can step live, from `pedgait serve --help`
const liveSims = () => {
  const help = spawnSync(pedgaitBin, ["serve", "--help"], { encoding: "utf8", timeout: 10000 });
  return /Simulator: ([a-z, ]+)/.exec(help.stdout ?? "")?.[1].split(", ") ?? [];
};
const skipCli = pedgaitBin ? false : "PEDGAIT_BIN is not set (the C++ tool is needed)";
const skip = skipCli || (liveSims().includes("ode") ? false : "the tool was built without the ODE simulator");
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
  server = await startServe(["--sim", "ode", "--gait", "trot", "--port", String(port), "--duration", "60"]);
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

test("ode: a key drives the physics robot, closing the page stops it", { skip }, async (t) => {
  const info = await (await fetch(`${base}api/info`)).json();
  assert.equal(info.simulator, "ode");
  assert.match(info.header, /,FL_force,/, "the streamed rows carry the physics columns");

  const page = await browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(base);
  await page.waitForSelector("body[data-connected='1'][data-ready='1']", { timeout: 10000 });
  assert.equal(await page.evaluate(() => window.pedgait.mode), "live");
  const start = await status();
  assert.equal(start.simulator, "ode");
  assert.equal(start.v, 0, "at rest before any key");

  // hold the up arrow: the command reaches the planner and the simulated body moves forward
  await page.keyboard.down("ArrowUp");
  const moving = await waitFor((s) => s.x > start.x + 0.05, "robot moving forward", 8000);
  assert.ok(moving.cmd_v > 0, `command v ${moving.cmd_v}`);
  assert.ok(moving.v > 0, `limited v ${moving.v}`);
  assert.equal(moving.streams, 1);
  assert.ok(Math.abs(moving.y - start.y) < 0.05, `straight ahead: y ${start.y} -> ${moving.y}`);
  // the page shows the streamed pose
  const shownX = Number(await page.$eval("#state", (el) => el.dataset.x));
  assert.ok(shownX > start.x + 0.02, `page shows x = ${shownX}`);
  const shot = path.join(artifactsDir, "serve-ode-driving.png");
  await page.screenshot({ path: shot });
  assert.ok(fs.statSync(shot).size > 20000);

  // close the page with the key still held: no stream, no commands -> command zero
  await page.close();
  const stopped = await waitFor((s) => s.streams === 0 && s.cmd_v === 0 && s.v === 0, "robot stopped", 3000);
  assert.equal(stopped.timed_out, true);
  // the physics body comes to rest: the returning legs are placed (touchdown from contact), the
  // body settles on them by a few millimetres, then it stays (the wheel drives hold their angle)
  await waitFor((s) => s.phases.every((p) => p === "support"), "all feet down", 3000);
  await sleep(300);
  const rest = await status();
  await sleep(500);
  const later = await status();
  assert.ok(later.cycles > rest.cycles, "the simulation keeps running");
  const drift = Math.hypot(later.x - rest.x, later.y - rest.y);
  t.diagnostic(`moved ${(moving.x - start.x).toFixed(3)} m; after the stop ${drift.toExponential(2)} m in 0.5 s`);
  assert.ok(drift < 0.003, `the body does not move after the stop: ${drift} m in 0.5 s`);
  assert.equal(later.v, 0);
  assert.deepEqual(errors, []);
});

test("serve: an unknown simulator is refused with a clear message", { skip: skipCli }, async () => {
  const r = spawnSync(pedgaitBin, ["serve", "--sim", "warp", "--port", "1", "--duration", "1"], {
    encoding: "utf8",
    timeout: 10000,
  });
  assert.equal(r.status, 2, `exit ${r.status}: ${r.stderr}`);
  assert.match(r.stderr, /unknown simulator 'warp' \(available: kinematic(, ode)?\)/);
});
