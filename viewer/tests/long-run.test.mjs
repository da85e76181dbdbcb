// End-to-end: the replay of a long run (more rows than the viewer parses up front). `pedgait run`
// puts a compact copy of the log in view.html (numbers to 5 decimals); the page parses a row when
// it shows it, and draws its plots and path from every k-th row. Needs PEDGAIT_BIN.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { after, before, test } from "node:test";
import { pathToFileURL } from "node:url";

import { artifactsDir, collectErrors, launchBrowser, pedgaitBin, readCsv } from "./helpers.mjs";

const skip = pedgaitBin ? false : "PEDGAIT_BIN is not set (the C++ tool is needed)";
const dir = path.join(artifactsDir, "long-run");
const ROWS = 22000; // above the viewer's LAZY_ROWS (20000) and the writer's kViewExactRows
let browser;
let page;
let errors;
let log;

before(async () => {
  if (skip) return;
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  const scenario = path.join(dir, "long.yaml");
  fs.writeFileSync(scenario, `name: long\nrandom:\n  seed: 7\n  duration: ${(ROWS * 0.03).toFixed(2)}\n`);
  const out = path.join(dir, "run");
  const run = spawnSync(pedgaitBin, ["run", "--gait", "trot", "--scenario", scenario, "--out", out, "--no-figures"], {
    encoding: "utf8",
  });
  assert.equal(run.status, 0, run.stderr);
  log = readCsv(path.join(out, "log.csv"));
  browser = await launchBrowser();
  page = await browser.context.newPage();
  errors = collectErrors(page);
  await page.goto(pathToFileURL(path.join(out, "view.html")).href, { timeout: 60000 });
  await page.waitForSelector("body[data-ready='1']", { timeout: 60000 });
});

after(async () => {
  await browser?.close();
});

const col = (name) => log.header.indexOf(name);

test("log.csv keeps every digit; the page carries every row, rounded to 5 decimals", { skip }, () => {
  assert.equal(log.rows.length, ROWS);
  const html = fs.readFileSync(path.join(dir, "run", "view.html"), "utf8");
  const open = '<script type="application/json" id="pedgait-data">';
  const at = html.indexOf(open) + open.length;
  const data = JSON.parse(html.slice(at, html.indexOf("</script>", at)));
  assert.equal(data.log_decimals, 5);
  const lines = data.log_csv.trim().split("\n");
  assert.equal(lines.length, ROWS + 1);
  assert.equal(lines[0], log.header.join(","));
  // every number within half a unit of the fifth decimal of log.csv's, text cells the same
  for (const k of [0, 1, 777, 12345, ROWS - 1]) {
    const exact = log.rows[k];
    const compact = lines[k + 1].split(",");
    assert.equal(compact.length, exact.length);
    exact.forEach((cell, i) => {
      const x = Number(cell);
      if (cell === "" || !Number.isFinite(x)) {
        assert.equal(compact[i], cell, `row ${k} ${log.header[i]}`);
      } else {
        assert.ok(Math.abs(Number(compact[i]) - x) <= 0.5e-5 + 1e-12, `row ${k} ${log.header[i]}: ${compact[i]} vs ${cell}`);
        assert.ok(compact[i].length <= cell.length + 1, `row ${k} ${log.header[i]} is compact`);
      }
    });
  }
});

test("`pedgait view` of the run writes the very page the run wrote", { skip }, () => {
  const page = path.join(dir, "run", "view.html");
  const written = fs.readFileSync(page);
  const view = spawnSync(pedgaitBin, ["view", path.join(dir, "run")], { encoding: "utf8" });
  assert.equal(view.status, 0, view.stderr);
  assert.ok(fs.readFileSync(page).equals(written), "view.html differs after pedgait view");
});

test("the page opens without errors and draws its plots from at most 8001 rows", { skip }, async () => {
  assert.deepEqual(errors, []);
  const counts = await page.evaluate(() => window.pedgait.seriesCounts());
  assert.ok(counts.length > 0);
  for (const n of counts) assert.ok(n > 0 && n <= 8001, `a series of ${n} points`);
});

test("seeking shows any row at full resolution: the row, its time, pose and phases", { skip }, async () => {
  for (const k of [3, 9999, 15001, ROWS - 2]) {
    const row = log.rows[k];
    const t = Number(row[col("t")]);
    await page.evaluate((time) => window.pedgait.seek(time), t);
    const shown = await page.$eval("#state", (el) => ({ ...el.dataset }));
    assert.equal(Number(shown.row), k, `row at t = ${t}`);
    assert.ok(Math.abs(Number(shown.t) - t) <= 0.5e-5);
    for (const name of ["x", "y", "yaw", "v", "w"]) {
      assert.ok(Math.abs(Number(shown[name]) - Number(row[col(name)])) <= 0.5e-5 + 1e-12, `${name} of row ${k}`);
    }
    const phases = ["FL", "FR", "HL", "HR"].map((leg) => row[col(`${leg}_phase`)]).join(",");
    assert.equal(shown.phases, phases, `phases of row ${k}`);
  }
  assert.deepEqual(errors, []);
});

test("a long standstill: rows deep in it show at once with the last lift before it", { skip }, async () => {
  // 30 s trotting, 640 s standing (21 333 rows without a lift), 30 s trotting: 23 333 rows
  const out = path.join(dir, "standstill");
  const table = path.join(dir, "standstill.csv");
  fs.writeFileSync(table, "t,v,w\n0,0.3,0\n30,0,0\n670,0.3,0\n700,0.3,0\n");
  const run = spawnSync(pedgaitBin, ["run", "--gait", "trot", "--scenario", table, "--out", out, "--no-figures"], {
    encoding: "utf8",
  });
  assert.equal(run.status, 0, run.stderr);
  const stand = readCsv(path.join(out, "log.csv"));
  const c = (name) => stand.header.indexOf(name);
  // the last row with a lift before each row, from log.csv
  const lastLift = [];
  let lift = -1;
  stand.rows.forEach((row, k) => {
    if (row[c("lifted")] !== "") lift = k;
    lastLift.push(lift);
  });
  const p = await browser.context.newPage();
  const errs = collectErrors(p);
  await p.goto(pathToFileURL(path.join(out, "view.html")).href, { timeout: 60000 });
  await p.waitForSelector("body[data-ready='1']", { timeout: 60000 });
  for (const k of [2000, 12000, 21000, stand.rows.length - 1]) {
    const row = stand.rows[k];
    await p.evaluate((time) => window.pedgait.seek(time), Number(row[c("t")]));
    const shown = await p.$eval("#state", (el) => ({ ...el.dataset }));
    assert.equal(Number(shown.row), k);
    const expected = stand.rows[lastLift[k]];
    assert.ok(lastLift[k] >= 0);
    assert.equal(shown.lifted, expected[c("lifted")], `last lift of row ${k}`);
    assert.equal(shown.liftBy, expected[c("lift_by")], `last lift of row ${k}`);
  }
  // play a second inside the standstill: playback moves on through it, row by row
  const from = await p.evaluate(() => {
    window.pedgait.seek(300);
    window.pedgait.play();
    return window.pedgait.row();
  });
  await p.waitForTimeout(1000);
  const to = await p.evaluate(() => {
    window.pedgait.pause();
    return window.pedgait.row();
  });
  assert.ok(to - from >= 10, `played from row ${from} to ${to} in a second`);
  assert.deepEqual(errs, []);
  await p.close();
});
