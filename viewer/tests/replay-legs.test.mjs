// End-to-end: robots other than Chariot III in the replay, from the fixtures of make-fixture.mjs:
// six legs (L1 .. R3, wheels on an axle at x = -0.3, a gait column), eight legs without wheels,
// wheels absent or {"present": false}, and a summary.json whose legs disagree with log.csv.
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { after, before, test } from "node:test";
import { pathToFileURL } from "node:url";

import { artifactsDir, collectErrors, launchBrowser, makeFixtureReplay, readCsv } from "./helpers.mjs";

const SIX = ["L1", "R1", "L2", "R2", "L3", "R3"];
const EIGHT = ["L1", "R1", "L2", "R2", "L3", "R3", "L4", "R4"];

let browser;

before(async () => {
  fs.mkdirSync(artifactsDir, { recursive: true });
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
});

// A page of the replay `html`, once it shows its first frame (or its error message when
// `expectError`); the page's console errors and uncaught exceptions collect in `errors`.
async function open(html, expectError = false) {
  const page = await browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(pathToFileURL(html).href);
  await page.waitForSelector(expectError ? "body[data-error]" : "body[data-ready='1']", { timeout: 15000 });
  return { page, errors };
}

const shownState = (page) => page.$eval("#state", (el) => ({ ...el.dataset }));
const panelLegs = (page) =>
  page.$$eval("#state tbody tr", (rows) => rows.map((tr) => [tr.dataset.leg, tr.cells[0].textContent]));

// The support-pattern plot as drawn: for each leg series its label, its colour in the legend, and
// the mean height on the canvas of the pixels of that colour (0 at the top; NaN when none).
async function supportRows(page) {
  return page.$eval(".plot[data-plot='support']", (plot) => {
    const rgb = (css) => css.match(/\d+/g).slice(0, 3).map(Number);
    const series = [...plot.querySelectorAll(".u-legend .u-series")].slice(1).map((row) => ({
      label: row.querySelector(".u-label").textContent,
      color: rgb(getComputedStyle(row.querySelector(".u-marker")).borderTopColor),
    }));
    const canvas = plot.querySelector("canvas");
    const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
    return series.map(({ label, color }) => {
      let n = 0;
      let ySum = 0;
      for (let i = 0; i < data.length; i += 4) {
        const d = Math.abs(data[i] - color[0]) + Math.abs(data[i + 1] - color[1]) + Math.abs(data[i + 2] - color[2]);
        if (data[i + 3] > 200 && d < 10) {
          ++n;
          ySum += Math.floor(i / 4 / canvas.width);
        }
      }
      return { label, color: color.join(","), pixels: n, y: n > 0 ? ySum / n : Number.NaN };
    });
  });
}

// One row per leg, in the order of the file from the top, each in its own colour.
function assertSupportRows(rows, names) {
  assert.deepEqual(rows.map((r) => r.label), names.map((n) => `${n} support`));
  assert.equal(new Set(rows.map((r) => r.color)).size, names.length, `leg colours not distinct: ${rows.map((r) => r.color)}`);
  for (const r of rows) assert.ok(r.pixels > 200, `${r.label}: only ${r.pixels} pixels drawn`);
  for (let k = 1; k < rows.length; ++k) {
    assert.ok(rows[k].y > rows[k - 1].y + 4, `row of ${rows[k].label} (y ${rows[k].y}) not below ${rows[k - 1].label} (y ${rows[k - 1].y})`);
  }
}

test("six legs: scene, plots and panel show L1 .. R3 from the file", async () => {
  const replay = makeFixtureReplay(path.join(artifactsDir, "replay-six-legs"), ["40", "--robot", "hexapod", "--gait-column"]);
  const log = readCsv(path.join(replay.dir, "log.csv"));
  const summary = JSON.parse(fs.readFileSync(path.join(replay.dir, "summary.json"), "utf8"));
  assert.deepEqual(summary.robot.legs.map((l) => l.name), SIX);
  const { page, errors } = await open(replay.html);

  // the scene: one leg, foot and workspace outline per leg, all feet in the picture, the wheels
  // on the axle at x = -0.3
  const scene = await page.evaluate(() => window.pedgait.sceneContents());
  assert.deepEqual(scene.legs, SIX);
  assert.deepEqual(scene.feet, SIX);
  assert.deepEqual(scene.sectors, SIX);
  assert.deepEqual(scene.feetInView, SIX);
  assert.deepEqual(scene.wheels, [[-0.3, 0.25], [-0.3, -0.25]]);

  // the plots: every per-leg plot has six series, the support pattern six rows, L1 at the top
  assert.deepEqual(await page.evaluate(() => window.pedgait.seriesCounts()), [2, 2, 6, 6, 6]);
  const legend = await page.$$eval(".plot", (plots) => plots.map((p) => p.querySelectorAll(".u-legend .u-series").length));
  assert.deepEqual(legend, [3, 3, 7, 7, 7]);
  assertSupportRows(await supportRows(page), SIX);

  // the panel: six rows named by the file
  assert.deepEqual(await panelLegs(page), SIX.map((n) => [n, n]));

  // scrubbing: phases and gait of the row, the legs in the order of the file
  const col = (name) => log.header.indexOf(name);
  const phasesOf = (row) => SIX.map((leg) => row[col(`${leg}_phase`)]).join(",");
  const pick = (pred) => log.rows.findIndex(pred);
  const picks = [
    pick((r) => phasesOf(r).includes("lifting") && Number(r[0]) > 5),
    pick((r) => phasesOf(r).includes("swinging") && r[col("gait")] === "tripod" && Number(r[0]) > 16),
    pick((r) => phasesOf(r).includes("placing") && r[col("gait")] === "creep"),
    log.rows.length - 1,
  ];
  for (const k of picks) {
    assert.ok(k >= 0, "log.csv lacks the phases this test looks for");
    const row = log.rows[k];
    await page.locator("#scrub").fill(row[0]);
    const state = await shownState(page);
    assert.equal(Number(state.t), Number(row[0]), `scrub to ${row[0]}`);
    assert.equal(state.phases, phasesOf(row), `phases at t = ${row[0]}`);
    const cells = await page.$$eval("#state td.phase", (tds) => tds.map((td) => td.dataset.phase).join(","));
    assert.equal(cells, phasesOf(row));
    assert.equal(state.gait, row[col("gait")], `gait at t = ${row[0]}`);
    assert.equal(await page.$eval("#state .gait", (el) => el.textContent), row[col("gait")]);
  }

  // the legs drawn from the logged joint angles reach the logged feet, for all six
  for (const t of [3, 11.1, 22.2, 33.3]) {
    await page.evaluate((time) => window.pedgait.seek(time), t);
    const error = await page.evaluate(() => window.pedgait.kinematicsError());
    assert.ok(error < 1e-3, `forward kinematics misses a foot by ${error} m at t = ${t}`);
  }

  await page.evaluate(() => window.pedgait.seek(12.3));
  await page.waitForTimeout(100);
  await page.screenshot({ path: path.join(artifactsDir, "replay-six-legs.png") });
  assert.deepEqual(errors, []);
  await page.close();
});

test("eight legs without wheels: eight of everything, eight colours", async () => {
  const replay = makeFixtureReplay(path.join(artifactsDir, "replay-eight-legs"), ["20", "--robot", "octopod"]);
  const { page, errors } = await open(replay.html);
  const scene = await page.evaluate(() => window.pedgait.sceneContents());
  assert.deepEqual(scene.feet, EIGHT);
  assert.deepEqual(scene.sectors, EIGHT);
  assert.deepEqual(scene.feetInView, EIGHT);
  assert.deepEqual(scene.wheels, []);
  assert.deepEqual(await page.evaluate(() => window.pedgait.seriesCounts()), [2, 2, 8, 8, 8]);
  assertSupportRows(await supportRows(page), EIGHT);
  assert.deepEqual(await panelLegs(page), EIGHT.map((n) => [n, n]));
  // no gait column in this log: no gait in the panel
  assert.equal((await shownState(page)).gait, undefined);
  assert.equal(await page.$("#state .gait"), null);
  await page.evaluate(() => window.pedgait.seek(8));
  await page.waitForTimeout(100);
  await page.screenshot({ path: path.join(artifactsDir, "replay-eight-legs.png") });
  assert.deepEqual(errors, []);
  await page.close();
});

test("no wheels: \"present\": false, or no wheels key at all", async () => {
  const withFalse = makeFixtureReplay(path.join(artifactsDir, "replay-no-wheels"), ["10", "--robot", "hexapod", "--no-wheels"]);
  const summary = JSON.parse(fs.readFileSync(path.join(withFalse.dir, "summary.json"), "utf8"));
  assert.deepEqual(summary.robot.wheels, { present: false });
  const withoutKey = makeFixtureReplay(path.join(artifactsDir, "replay-no-wheels-key"), ["10", "--robot", "hexapod"], (run) => {
    delete run.summary.robot.wheels;
    return run;
  });
  for (const replay of [withFalse, withoutKey]) {
    const { page, errors } = await open(replay.html);
    const scene = await page.evaluate(() => window.pedgait.sceneContents());
    assert.deepEqual(scene.wheels, [], replay.dir);
    assert.deepEqual(scene.feet, SIX);
    await page.evaluate(() => window.pedgait.seek(5));
    assert.ok(Number((await shownState(page)).t) > 4.9);
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test("legs of summary.json and columns of log.csv that disagree: a message naming both", async () => {
  // the six-legged log with Chariot III's summary
  const chariot = JSON.parse(
    fs.readFileSync(makeFixtureReplay(path.join(artifactsDir, "replay-chariot-summary"), ["2"]).dir + "/summary.json", "utf8"),
  );
  const mixed = makeFixtureReplay(path.join(artifactsDir, "replay-legs-disagree"), ["2", "--robot", "hexapod"], (run) => ({
    ...run,
    summary: { ...run.summary, robot: chariot.robot },
  }));
  const { page, errors } = await open(mixed.html, true);
  const message = await page.$eval("body", (b) => b.dataset.error);
  assert.equal(
    message,
    "The legs of summary.json (FL, FR, HL, HR) and of log.csv (L1, R1, L2, R2, L3, R3) disagree: " +
      "log.csv has no columns for FL, FR, HL, HR; summary.json names no leg L1, R1, L2, R2, L3, R3. " +
      "Were they written by the same run?",
  );
  assert.ok(await page.$eval("#message", (el) => !el.hidden && el.textContent.includes("disagree")));
  await page.screenshot({ path: path.join(artifactsDir, "replay-legs-disagree.png") });
  assert.deepEqual(errors, []);
  await page.close();

  // one leg fewer in summary.json than in log.csv
  const fewer = makeFixtureReplay(path.join(artifactsDir, "replay-leg-missing"), ["2", "--robot", "hexapod"], (run) => {
    run.summary.robot.legs.pop();
    return run;
  });
  const second = await open(fewer.html, true);
  assert.match(await second.page.$eval("body", (b) => b.dataset.error), /\(L1, R1, L2, R2, L3\) and of log\.csv .*: summary\.json names no leg R3\./);
  assert.deepEqual(second.errors, []);
  await second.page.close();
});

test("a wrong field of robot.legs is named", async () => {
  const bad = makeFixtureReplay(path.join(artifactsDir, "replay-bad-leg"), ["2", "--robot", "hexapod"], (run) => {
    delete run.summary.robot.legs[2].outer_radius;
    return run;
  });
  const { page, errors } = await open(bad.html, true);
  assert.equal(
    await page.$eval("body", (b) => b.dataset.error),
    "summary.json: robot.legs[2].outer_radius: missing or not a finite number",
  );
  assert.deepEqual(errors, []);
  await page.close();
});
