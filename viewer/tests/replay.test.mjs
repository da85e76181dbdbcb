// End-to-end: the replay of paper-fig12 (view.html) in headless Chromium.
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { after, before, test } from "node:test";
import { pathToFileURL } from "node:url";

import { artifactsDir, collectErrors, launchBrowser, makeReplay, readCsv } from "./helpers.mjs";

let browser;
let page;
let errors;
let log;
let replay;

before(async () => {
  fs.mkdirSync(artifactsDir, { recursive: true });
  replay = makeReplay(path.join(artifactsDir, "replay-paper-fig12"));
  log = readCsv(path.join(replay.dir, "log.csv"));
  browser = await launchBrowser();
  page = await browser.context.newPage();
  errors = collectErrors(page);
  await page.goto(pathToFileURL(replay.html).href);
  await page.waitForSelector("body[data-ready='1']", { timeout: 15000 });
});

after(async () => {
  await browser?.close();
});

const col = (name) => log.header.indexOf(name);
const phasesOf = (row) => ["FL", "FR", "HL", "HR"].map((leg) => row[col(`${leg}_phase`)]).join(",");

async function shownState() {
  return page.$eval("#state", (el) => ({ ...el.dataset }));
}

test("the page makes no network request and logs no error", async () => {
  assert.deepEqual(errors, []);
  const requests = [];
  page.on("request", (r) => requests.push(r.url()));
  await page.reload();
  await page.waitForSelector("body[data-ready='1']");
  assert.deepEqual(requests.filter((u) => !u.startsWith("file:") && !u.startsWith("data:")), []);
  assert.deepEqual(errors, []);
});

test("the 3-D scene is rendered (canvas not blank)", async () => {
  const stats = await page.evaluate(() => {
    const gl = document.querySelector("#view canvas");
    const c = document.createElement("canvas");
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext("2d");
    ctx.drawImage(gl, 0, 0);
    const data = ctx.getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    let differing = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      colours.add((r >> 3) * 1024 + (g >> 3) * 32 + (b >> 3));
      if (Math.abs(r - 0xf4) + Math.abs(g - 0xf6) + Math.abs(b - 0xf8) > 24) ++differing;
    }
    return { pixels: data.length / 4, differing, colours: colours.size };
  });
  assert.ok(stats.pixels > 100000, `canvas too small: ${stats.pixels} px`);
  assert.ok(stats.differing / stats.pixels > 0.02, `only ${stats.differing} of ${stats.pixels} pixels drawn`);
  assert.ok(stats.colours > 20, `only ${stats.colours} colours`);
});

test("the scene has the four legs of summary.json, their feet and workspaces, and two wheels", async () => {
  const summary = JSON.parse(fs.readFileSync(path.join(replay.dir, "summary.json"), "utf8"));
  const names = summary.robot.legs.map((l) => l.name);
  assert.deepEqual(names, ["FL", "FR", "HL", "HR"]);
  const scene = await page.evaluate(() => window.pedgait.sceneContents());
  assert.deepEqual(scene.legs, names);
  assert.deepEqual(scene.feet, names);
  assert.deepEqual(scene.sectors, names);
  assert.deepEqual(scene.feetInView, names);
  // on the axle at the body origin (no axle_x in the file)
  const half = summary.robot.wheels.tread / 2;
  assert.deepEqual(scene.wheels, [[0, half], [0, -half]]);
  const panel = await page.$$eval("#state tbody tr", (rows) => rows.map((tr) => tr.dataset.leg));
  assert.deepEqual(panel, names);
});

test("the plots have the expected series and are drawn", async () => {
  const counts = await page.evaluate(() => window.pedgait.seriesCounts());
  // speed (command, limited), yaw rate (command, limited), support, l/l_max, t_m (one per leg)
  assert.deepEqual(counts, [2, 2, 4, 4, 4]);
  const legendRows = await page.$$eval(".plot", (plots) =>
    plots.map((p) => p.querySelectorAll(".u-legend .u-series").length),
  );
  assert.deepEqual(legendRows, [3, 3, 5, 5, 5]);
  const inked = await page.$$eval(".plot canvas", (canvases) =>
    canvases.map((c) => {
      const data = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < data.length; i += 4) if (data[i] > 0) ++n;
      return n;
    }),
  );
  for (const n of inked) assert.ok(n > 2000, `a plot canvas has only ${n} drawn pixels`);
});

test("scrubbing to a time shows the phases of that row of log.csv", async () => {
  // rows where the legs are in different phases: first lift, a swing, a placing, late in the run
  const pick = (pred) => log.rows.findIndex(pred);
  const picks = [
    pick((r) => phasesOf(r).includes("lifting") && Number(r[0]) > 5),
    pick((r) => phasesOf(r).includes("swinging") && Number(r[0]) > 12),
    pick((r) => phasesOf(r).includes("placing") && Number(r[0]) > 20),
    Math.floor(log.rows.length * 0.9),
  ];
  for (const k of picks) {
    assert.ok(k >= 0, "log.csv lacks the phases this test looks for");
    const row = log.rows[k];
    await page.locator("#scrub").fill(row[0]);
    const state = await shownState();
    assert.equal(Number(state.t), Number(row[0]), `scrub to ${row[0]}`);
    assert.equal(state.phases, phasesOf(row), `phases at t = ${row[0]}`);
    const cells = await page.$$eval("#state td.phase", (tds) => tds.map((td) => td.dataset.phase).join(","));
    assert.equal(cells, phasesOf(row));
    // the gait of the row when the log has a gait column, else none
    assert.equal(state.gait, col("gait") < 0 ? undefined : row[col("gait")]);
  }
  // one cycle on with the keyboard
  const before = Number((await shownState()).row);
  await page.keyboard.press("ArrowRight");
  const next = await shownState();
  assert.equal(Number(next.row), before + 1);
  assert.equal(next.phases, phasesOf(log.rows[before + 1]));
});

test("the panel shows why: the support margin and the last lift, its trigger and rule", async () => {
  if (col("lifted") < 0) return; // a fixture log without the why columns
  // a row two cycles after a lift: the panel still names that lift
  const k = log.rows.findIndex((r) => r[col("lifted")] !== "" && Number(r[0]) > 10);
  assert.ok(k >= 0, "no lift after 10 s in log.csv");
  const lift = log.rows[k];
  const row = log.rows[k + 2];
  assert.equal(row[col("lifted")], "", "two lifts in three cycles");
  await page.locator("#scrub").fill(row[0]);
  const state = await shownState();
  assert.equal(Number(state.t), Number(row[0]));
  assert.equal(Number(state.margin), Number(row[col("margin")]));
  assert.equal(state.lifted, lift[col("lifted")]);
  assert.equal(state.liftBy, lift[col("lift_by")]);
  assert.equal(state.liftWhy, lift[col("lift_why")]);
  // trot lifts a diagonal pair by the chain rule
  assert.ok(["FL+HR", "FR+HL"].includes(state.lifted), state.lifted);
  assert.ok(["chain", "first_in_line"].includes(state.liftWhy), state.liftWhy);
  const text = await page.$eval("#state .why", (el) => el.textContent);
  assert.match(text, /support margin \d\.\d{3} m/);
  assert.ok(text.includes(`set off by ${state.liftBy}`), text);
});

test("a click on a plot moves the time cursor there", async () => {
  const box = await page.locator(".plot[data-plot='speed'] .u-over").boundingBox();
  await page.mouse.click(box.x + box.width * 0.25, box.y + box.height / 2);
  const t = Number((await shownState()).t);
  const tEnd = Number(log.rows[log.rows.length - 1][0]);
  assert.ok(Math.abs(t - 0.25 * tEnd) < 0.05 * tEnd, `clicked at a quarter, shows t = ${t}`);
});

test("the legs drawn from the joint angles reach the logged feet", async () => {
  if (col("FL_hip_yaw") < 0 && col("FL_q1") < 0) assert.fail("log.csv has no joint columns");
  for (const t of ["3", "11.1", "22.2", "33.3"]) {
    await page.evaluate((time) => window.pedgait.seek(Number(time)), t);
    const error = await page.evaluate(() => window.pedgait.kinematicsError());
    assert.ok(error < 1e-3, `forward kinematics of the logged angles misses the foot by ${error} m at t = ${t}`);
  }
});

test("playback advances and stops at the end", async () => {
  await page.evaluate(() => {
    window.pedgait.seek(0);
    window.pedgait.setSpeed(4);
    window.pedgait.play();
  });
  await page.waitForTimeout(800);
  const t = Number((await shownState()).t);
  assert.ok(t > 1.5, `after 0.8 s at 4x the replay is at t = ${t}`);
  await page.evaluate(() => window.pedgait.seek(1e9));
  await page.waitForTimeout(200);
  assert.equal(await page.$eval("body", (b) => b.dataset.playing), "0");
  await page.evaluate(() => window.pedgait.pause());
});

test("screenshot artifact", async () => {
  await page.evaluate(() => window.pedgait.seek(16.2));
  await page.waitForTimeout(100);
  const file = path.join(artifactsDir, "replay-paper-fig12.png");
  await page.screenshot({ path: file });
  assert.ok(fs.statSync(file).size > 20000);
  console.log(`screenshot: ${file} (run from ${replay.source})`);
});
