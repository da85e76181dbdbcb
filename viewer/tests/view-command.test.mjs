// `pedgait view` and write_view_html (app/viewer.cpp): the data is inlined safely, and a
// missing viewer build is a clear message that does not fail the run. Needs PEDGAIT_BIN.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { after, before, test } from "node:test";
import { pathToFileURL } from "node:url";

import { artifactsDir, collectErrors, launchBrowser, pedgaitBin, repoDir } from "./helpers.mjs";

const skip = pedgaitBin ? false : "PEDGAIT_BIN is not set (the C++ tool is needed)";
const dir = path.join(artifactsDir, "view-command");
const scenario = path.join(repoDir, "scenarios", "paper-fig12.yaml");
let browser;

const pedgait = (args, env = {}) =>
  spawnSync(pedgaitBin, args, { encoding: "utf8", env: { ...process.env, ...env } });

before(async () => {
  if (skip) return;
  fs.rmSync(dir, { recursive: true, force: true });
  const run = pedgait(["run", "--gait", "pace", "--scenario", scenario, "--out", dir]);
  assert.equal(run.status, 0, run.stderr);
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
});

test("markup in the run's data stays data", { skip }, async () => {
  // a scenario name that would end the data element and run a script if it were not escaped
  const hostile = "</script><script>window.hacked=1</script><!-- x";
  const summaryFile = path.join(dir, "summary.json");
  const summary = JSON.parse(fs.readFileSync(summaryFile, "utf8"));
  summary.scenario = hostile;
  fs.writeFileSync(summaryFile, JSON.stringify(summary));
  const view = pedgait(["view", dir]);
  assert.equal(view.status, 0, view.stderr);
  assert.match(view.stdout, /view\.html/);
  const html = fs.readFileSync(path.join(dir, "view.html"), "utf8");
  assert.equal(html.split("</script>").length, 3, "exactly the bundle's and the data's closing tags");

  const page = await browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(pathToFileURL(path.join(dir, "view.html")).href);
  await page.waitForSelector("body[data-ready='1']", { timeout: 15000 });
  assert.equal(await page.evaluate(() => window.hacked), undefined);
  assert.ok((await page.title()).includes(hostile), await page.title());
  assert.match(await page.$eval(".title", (el) => el.textContent), /^pace · <\/script>/);
  assert.deepEqual(errors, []);
  await page.close();
});

test("without a viewer build: a clear message, and the run still succeeds", { skip }, () => {
  const env = { PEDGAIT_VIEWER_HTML: path.join(dir, "no-such-viewer.html") };
  const view = pedgait(["view", dir], env);
  // as every command's error: "pedgait: ..." and exit code 2
  assert.equal(view.status, 2);
  assert.match(view.stderr, /^pedgait: viewer not built: run `npm ci && npm run build` in .*viewer/);

  const out = path.join(dir, "run-without-viewer");
  const run = pedgait(["run", "--gait", "trot", "--scenario", scenario, "--out", out], env);
  assert.equal(run.status, 0, run.stderr);
  assert.match(run.stderr, /viewer not built/);
  assert.ok(fs.existsSync(path.join(out, "log.csv")));
  assert.ok(!fs.existsSync(path.join(out, "view.html")));
});
