// The MCAP of a run read by a reader that is not ours (@mcap/core, the library Foxglove's own
// tools use): `pedgait run --mcap` on paper-fig12 (trot, Chariot III) and on the six-legged
// walker, and `pedgait export-mcap` of a run folder, against the run's log.csv (docs/tools.md).
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { test } from "node:test";

import { McapIndexedReader } from "@mcap/core";

import { artifactsDir, pedgaitBin, readCsv, repoDir } from "./helpers.mjs";

const skip = pedgaitBin ? false : "PEDGAIT_BIN not set";

function run(name, args) {
  const dir = path.join(artifactsDir, name);
  fs.rmSync(dir, { recursive: true, force: true });
  execFileSync(pedgaitBin, ["run", ...args, "--out", dir, "--no-figures", "--mcap"], { stdio: "ignore" });
  return dir;
}

async function open(file) {
  const buf = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, length) => new Uint8Array(buf.buffer, buf.byteOffset + Number(offset), Number(length)),
  };
  return McapIndexedReader.Initialize({ readable });
}

async function messages(reader, topic) {
  const out = [];
  for await (const m of reader.readMessages({ topics: [topic] })) {
    out.push({ logTime: m.logTime, value: JSON.parse(new TextDecoder().decode(m.data)) });
  }
  return out;
}

// a log.csv cell as a JSON value of the MCAP: empty and inf are null there
const cell = (text) => (text === "" || text === "inf" || text === "-inf" || text === "nan" ? null : Number(text));

async function checkRun(dir, legs, wheelCount) {
  const reader = await open(path.join(dir, "run.mcap"));
  const log = readCsv(path.join(dir, "log.csv"));
  const col = (name) => {
    const k = log.header.indexOf(name);
    assert.ok(k >= 0, `log.csv has no column ${name}`);
    return k;
  };
  // channels and their schemas
  const topics = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
  const schemaOf = (topic) => reader.schemasById.get(topics.get(topic).schemaId);
  assert.equal(schemaOf("/tf").name, "foxglove.FrameTransforms");
  assert.equal(schemaOf("/scene").name, "foxglove.SceneUpdate");
  for (const [topic, name] of [["/command", "pedgait.Command"], ["/limited", "pedgait.Limited"],
    ["/legs", "pedgait.Legs"], ["/events", "pedgait.Events"]]) {
    assert.equal(schemaOf(topic).name, name);
    assert.equal(schemaOf(topic).encoding, "jsonschema");
    assert.equal(topics.get(topic).messageEncoding, "json");
    JSON.parse(new TextDecoder().decode(schemaOf(topic).data)); // the schema is JSON
  }
  // a summary with statistics and chunk indexes: one message per cycle per channel
  assert.ok(reader.chunkIndexes.length > 0);
  const rows = log.rows.length;
  assert.equal(reader.statistics.messageCount, BigInt(rows * topics.size));
  for (const c of topics.values()) assert.equal(reader.statistics.channelMessageCounts.get(c.id), BigInt(rows));
  // the robot description
  const attachments = [];
  for await (const a of reader.readAttachments()) attachments.push(a);
  const urdf = attachments.find((a) => a.name === "robot.urdf");
  assert.ok(urdf, "no robot.urdf attachment");
  const urdfText = new TextDecoder().decode(urdf.data);
  assert.match(urdfText, /<robot name=/);
  for (const leg of legs) assert.ok(urdfText.includes(`name="${leg}_hip_yaw"`), leg);

  // the wheels' joints of the URDF: their axle offset and radius, for the spin on /tf
  const wheels = ["wheel_left", "wheel_right"].flatMap((name) => {
    const joint = urdfText.match(new RegExp(`<joint name="${name}_joint"[\\s\\S]*?<origin xyz="([^"]+)"`));
    const link = urdfText.match(new RegExp(`<link name="${name}">[\\s\\S]*?<cylinder radius="([^"]+)"`));
    if (!joint || !link) return [];
    return [{ name, at: joint[1].split(" ").map(Number), radius: Number(link[1]) }];
  });
  const cycleTime = Number(log.rows[1][col("t")]) - Number(log.rows[0][col("t")]);
  const spin = wheels.map(() => 0);

  const limited = await messages(reader, "/limited");
  const command = await messages(reader, "/command");
  const legMsgs = await messages(reader, "/legs");
  const events = await messages(reader, "/events");
  const tf = await messages(reader, "/tf");
  for (const list of [limited, command, legMsgs, events, tf]) {
    assert.equal(list.length, rows);
    for (let k = 1; k < list.length; ++k) assert.ok(list[k].logTime > list[k - 1].logTime, "log times not increasing");
  }
  for (let k = 0; k < rows; ++k) {
    const row = log.rows[k];
    const t = Number(row[col("t")]);
    assert.equal(limited[k].logTime, BigInt(Math.round(t * 1e9)));
    assert.equal(command[k].value.v, Number(row[col("cmd_v")]));
    assert.equal(command[k].value.w, Number(row[col("cmd_w")]));
    for (const c of ["v", "w", "x", "y", "yaw"]) assert.equal(limited[k].value[c], Number(row[col(c)]), `${c} row ${k}`);
    assert.equal(limited[k].value.scale, cell(row[col("scale")]));
    assert.equal(legMsgs[k].value.margin, cell(row[col("margin")]));
    legMsgs[k].value.legs.forEach((leg, i) => {
      const n = legs[i];
      assert.equal(leg.name, n);
      assert.equal(leg.phase, row[col(`${n}_phase`)]);
      for (const c of ["x", "y", "z", "lnorm", "tm", "crt"]) {
        assert.equal(leg[c], cell(row[col(`${n}_${c}`)]), `${n}_${c} row ${k}`);
      }
      assert.equal(leg.target_x, Number(row[col(`${n}_xdx`)]));
      assert.deepEqual(
        [leg.joints[`${n}_hip_yaw`], leg.joints[`${n}_hip_pitch`], leg.joints[`${n}_knee`]],
        ["hip_yaw", "hip_pitch", "knee"].map((q) => Number(row[col(`${n}_${q}`)])),
      );
    });
    const lifted = row[col("lifted")];
    assert.deepEqual(events[k].value.lifted, lifted === "" ? [] : lifted.split("+"));
    assert.equal(events[k].value.lift_by ?? "", row[col("lift_by")]);
    assert.equal(events[k].value.lift_why ?? "", row[col("lift_why")]);
    const body = tf[k].value.transforms[0];
    assert.equal(body.parent_frame_id, "world");
    assert.equal(body.child_frame_id, "base_link");
    assert.equal(body.translation.x, Number(row[col("x")]));
    assert.equal(body.translation.y, Number(row[col("y")]));
    // and every leg's links from its joint angles
    const children = new Set(tf[k].value.transforms.map((f) => f.child_frame_id));
    for (const n of legs) for (const l of ["hip", "thigh", "shank", "foot"]) assert.ok(children.has(`${n}_${l}`));
    // and the wheels, turned by rolling without slip at the cycle's limited twist (the point of
    // the axle under the wheel moving at v - w y)
    wheels.forEach((wheel, s) => {
      spin[s] += (Number(row[col("v")]) - Number(row[col("w")]) * wheel.at[1]) * cycleTime / wheel.radius;
      const f = tf[k].value.transforms.find((x) => x.child_frame_id === wheel.name);
      assert.ok(f, `no transform of ${wheel.name}`);
      assert.equal(f.parent_frame_id, "base_link");
      for (const [a, i] of [["x", 0], ["y", 1], ["z", 2]]) assert.ok(Math.abs(f.translation[a] - wheel.at[i]) < 1e-9);
      // a rotation about +y by the spin: (0, sin(spin / 2), 0, cos(spin / 2))
      assert.ok(Math.abs(f.rotation.y - Math.sin(spin[s] / 2)) < 1e-6, `${wheel.name} row ${k}`);
      assert.ok(Math.abs(f.rotation.w - Math.cos(spin[s] / 2)) < 1e-6, `${wheel.name} row ${k}`);
      assert.equal(f.rotation.x, 0);
    });
  }
  assert.equal(wheels.length, wheelCount, "the URDF's wheels");
  const scene = await messages(reader, "/scene");
  assert.equal(scene.length, rows);
  const feet = scene[rows - 1].value.entities.find((e) => e.id === "feet");
  assert.equal(feet.spheres.length, legs.length);
  return reader;
}

test("paper-fig12 with trot: channels, schemas, one message per cycle, values of log.csv", { skip }, async () => {
  const dir = run("mcap-fig12", ["--gait", "trot", "--scenario", path.join(repoDir, "scenarios", "paper-fig12.yaml")]);
  await checkRun(dir, ["FL", "FR", "HL", "HR"], 2);
});

test("a six-legged run names its legs", { skip }, async () => {
  const dir = run("mcap-hexapod", ["--scenario", path.join(repoDir, "scenarios", "hexapod-walker.yaml")]);
  await checkRun(dir, ["L1", "R1", "L2", "R2", "L3", "R3"], 0);  // a walker: no wheels
});

test("export-mcap writes the same channels for a run folder; bad input gets one line", { skip }, async () => {
  const dir = path.join(artifactsDir, "mcap-export");
  fs.rmSync(dir, { recursive: true, force: true });
  execFileSync(pedgaitBin, ["run", "--gait", "pace", "--scenario", path.join(repoDir, "scenarios", "paper-fig12.yaml"),
    "--out", dir, "--no-figures"], { stdio: "ignore" });
  execFileSync(pedgaitBin, ["export-mcap", dir], { stdio: "ignore" });
  await checkRun(dir, ["FL", "FR", "HL", "HR"], 2);
  // a folder without a log
  const empty = path.join(artifactsDir, "mcap-empty");
  fs.mkdirSync(empty, { recursive: true });
  let r = spawnSync(pedgaitBin, ["export-mcap", empty], { encoding: "utf8" });
  assert.notEqual(r.status, 0);
  assert.equal(r.stderr.trim().split("\n").length, 1, r.stderr);
  assert.match(r.stderr, /no log\.csv/);
  // a log of another robot than the one named
  r = spawnSync(pedgaitBin, ["export-mcap", dir, "--robot", path.join(repoDir, "robots", "hexapod-walker.yaml")],
    { encoding: "utf8" });
  assert.notEqual(r.status, 0);
  assert.equal(r.stderr.trim().split("\n").length, 1, r.stderr);
  assert.match(r.stderr, /not those of/);
});
