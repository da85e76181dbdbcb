// `pedgait serve` under the attacks of issue 11, on 127.0.0.1 only: slow clients, a crowd over
// the connection cap, oversized and compressed bodies, foreign origins on the event stream, a
// stream that never reads. Commands and status must keep answering, memory must stay small.
// Run by ctest (tests/CMakeLists.txt) with PEDGAIT_BIN set; node's test runner, no npm packages.
//
// Timings are asserted with generous bounds (a shared 2-core machine); the measured values are
// printed as test diagnostics (`ctest -V`, or `node --test` directly).
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import fs from "node:fs";
import net from "node:net";
import { performance } from "node:perf_hooks";
import { after, before, test } from "node:test";
import zlib from "node:zlib";

import { freePort, pedgaitBin, startServe } from "../../viewer/tests/serve-helpers.mjs";

const skip = pedgaitBin ? false : "PEDGAIT_BIN is not set (the C++ tool is needed)";
const HOST = "127.0.0.1";
let server;
let port;
let base;

// the bound on the server's memory [MB]; a sanitized build carries its shadow memory
const memoryBound = process.env.PEDGAIT_SANITIZED === "1" ? 400 : 100;

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const ms = (x) => `${x.toFixed(1)} ms`;

before(async () => {
  if (skip) return;
  port = await freePort();
  server = await startServe(["--gait", "trot", "--port", String(port), "--duration", "120"]);
  base = server.url;
});

after(async () => {
  if (server && server.child.exitCode === null) {
    const exited = new Promise((r) => server.child.once("exit", r));
    server.child.kill("SIGTERM");
    await exited;
  }
});

// The server's resident memory now and at its peak [MB], from /proc.
function memory() {
  const text = fs.readFileSync(`/proc/${server.child.pid}/status`, "utf8");
  const mb = (key) => Number(new RegExp(`${key}:\\s+(\\d+) kB`).exec(text)[1]) / 1024;
  return { rss: mb("VmRSS"), peak: mb("VmHWM") };
}

async function status() {
  const r = await fetch(`${base}api/status`, { signal: AbortSignal.timeout(3000) });
  assert.equal(r.status, 200);
  return r.json();
}

async function waitForStatus(predicate, what, timeoutMs) {
  const started = performance.now();
  let last;
  while (performance.now() - started < timeoutMs) {
    last = await status();
    if (predicate(last)) return { status: last, ms: performance.now() - started };
    await sleep(50);
  }
  assert.fail(`${what}: not within ${timeoutMs} ms; last status ${JSON.stringify(last)}`);
}

function head(requestLine, headers = {}) {
  const lines = [requestLine, `Host: ${HOST}:${port}`];
  for (const [name, value] of Object.entries(headers)) lines.push(`${name}: ${value}`);
  return lines.join("\r\n") + "\r\n\r\n";
}

const statusOf = (text) => Number(/^HTTP\/1\.[01] (\d{3})/.exec(text)?.[1] ?? 0);

// One exchange on a new connection: sends `data`, collects what the server sends until it closes
// (or timeoutMs, or more than maxBytes). Resolves { status, text, bytes, ms, closedByServer }.
function exchange(data, { timeoutMs = 3000, maxBytes = Infinity } = {}) {
  return new Promise((resolve) => {
    const sock = net.connect({ host: HOST, port });
    const started = performance.now();
    let text = "";
    let bytes = 0;
    let done = false;
    const finish = (closedByServer) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      sock.destroy();
      resolve({ status: statusOf(text), text, bytes, ms: performance.now() - started, closedByServer });
    };
    const timer = setTimeout(() => finish(false), timeoutMs);
    sock.on("connect", () => sock.write(data));
    sock.on("data", (d) => {
      bytes += d.length;
      if (bytes > maxBytes) return finish(false);
      text += d.toString("latin1");
    });
    sock.on("end", () => finish(true));
    sock.on("close", () => finish(true));
    sock.on("error", () => finish(true));
  });
}

// Sends `requestHead`, waits for the answer, then pushes up to `bytes` of body at full speed
// until the server closes (bounded by timeoutMs). Resolves { status, answerMs, pushed }.
function pushBody(requestHead, bytes, { timeoutMs = 10000 } = {}) {
  return new Promise((resolve) => {
    const sock = net.connect({ host: HOST, port });
    const started = performance.now();
    const chunk = Buffer.alloc(1 << 20, "x");
    let text = "";
    let answerMs = null;
    let pushed = 0;
    let done = false;
    const finish = () => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      sock.destroy();
      resolve({ status: statusOf(text), answerMs, pushed });
    };
    const timer = setTimeout(finish, timeoutMs);
    const push = () => {
      while (!done && pushed < bytes) {
        pushed += chunk.length;
        if (!sock.write(chunk)) return sock.once("drain", push);
      }
    };
    sock.on("connect", () => sock.write(requestHead));
    sock.on("data", (d) => {
      text += d.toString("latin1");
      if (answerMs === null && statusOf(text)) {
        answerMs = performance.now() - started;
        push();  // the body the server said it will not read
      }
    });
    sock.on("end", finish);
    sock.on("close", finish);
    sock.on("error", finish);
  });
}

// An attacker's connection, again and again until `until` (performance.now()): sends `first`
// at once, then one byte of `trickle` every `everyMs`; `lifetimes` gets the time from the
// first byte until the server closed the connection.
async function trickler(first, trickle, everyMs, until, lifetimes) {
  while (performance.now() < until) {
    await new Promise((resolve) => {
      const sock = net.connect({ host: HOST, port });
      let opened = 0;
      let i = 0;
      let timer = null;
      let ours = false;
      const end = () => {
        clearInterval(timer);
        if (!ours && opened) lifetimes.push(performance.now() - opened);
        sock.destroy();
        resolve();
      };
      sock.on("connect", () => {
        opened = performance.now();
        sock.write(first);
        timer = setInterval(() => {
          if (performance.now() >= until) {
            ours = true;
            return end();
          }
          sock.write(trickle[i++ % trickle.length]);
        }, everyMs);
      });
      sock.on("data", () => undefined);
      sock.on("close", end);
      sock.on("error", end);
    });
  }
}

// A connection that sends nothing; `closed` counts those the server closed (dropped, or refused
// with a 503 when too many came at once).
function silent(counter) {
  const sock = net.connect({ host: HOST, port });
  sock.on("data", () => undefined);
  sock.on("error", () => undefined);
  sock.on("close", () => {
    if (!sock.ours) ++counter.closed;
  });
  return {
    ready: new Promise((r) => sock.once("connect", r).once("close", r)),
    end() {
      sock.ours = true;
      sock.destroy();
    },
  };
}

// An event-stream client on its own connection; `reads` false: it never reads (paused).
function streamClient(reads, extraHeaders = {}) {
  const sock = net.connect({ host: HOST, port });
  const client = { text: "", bytes: 0, closed: false };
  sock.on("connect", () => {
    sock.write(head("GET /api/stream HTTP/1.1", { Accept: "text/event-stream", ...extraHeaders }));
    if (!reads) sock.pause();
  });
  sock.on("data", (d) => {
    client.bytes += d.length;
    if (client.text.length < 4096) client.text += d.toString("latin1");
  });
  sock.on("error", () => undefined);
  sock.on("close", () => (client.closed = true));
  client.end = () => sock.destroy();
  client.resume = () => sock.resume();
  client.status = () => statusOf(client.text);
  return client;
}

// The operator: a command and a status request every 50 ms until `until`, over fetch's pool of
// kept-alive connections. Resolves the latencies [ms] and the answers that were not 204/200.
async function operator(until, v) {
  const latencies = { command: [], status: [] };
  const failures = [];
  while (performance.now() < until) {
    const t0 = performance.now();
    try {
      const c = await fetch(`${base}api/command`, {
        method: "POST",
        body: JSON.stringify({ v, w: 0 }),
        signal: AbortSignal.timeout(3000),
      });
      await c.arrayBuffer();
      const t1 = performance.now();
      const s = await fetch(`${base}api/status`, { signal: AbortSignal.timeout(3000) });
      await s.json();
      const t2 = performance.now();
      latencies.command.push(t1 - t0);
      latencies.status.push(t2 - t1);
      if (c.status !== 204) failures.push(`command ${c.status}`);
      if (s.status !== 200) failures.push(`status ${s.status}`);
    } catch (e) {
      failures.push(String(e));
    }
    await sleep(Math.max(0, 50 - (performance.now() - t0)));
  }
  return { latencies, failures };
}

function describe(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const at = (q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
  return `n ${sorted.length}, median ${ms(at(0.5))}, p95 ${ms(at(0.95))}, max ${ms(sorted.at(-1))}`;
}

test("slow clients do not hold up commands and status", { skip }, async (t) => {
  // a viewer, so that the commands drive the robot
  const viewer = streamClient(true);
  await waitForStatus((s) => s.streams === 1, "viewer connected", 3000);
  // for comparison, the same without an attack
  const calm = await operator(performance.now() + 3000, 0.1);
  assert.deepEqual(calm.failures, []);

  const phaseMs = 8000;
  const until = performance.now() + phaseMs;
  const headerLifetimes = [];
  const bodyLifetimes = [];
  const attackers = [];
  // twelve clients sending one header byte every 3 s (issue 11), reconnecting when dropped
  const slowHead = head("GET /api/status HTTP/1.1").slice(0, -2) + "X-Slow: ";
  for (let i = 0; i < 12; ++i) attackers.push(trickler(slowHead[0], slowHead.slice(1) + "a".repeat(64), 3000, until, headerLifetimes));
  // six with a complete head and a body that comes one byte every 0.5 s
  const slowBody = head("POST /api/command HTTP/1.1", { "Content-Length": "100" });
  for (let i = 0; i < 6; ++i) attackers.push(trickler(slowBody, "{".repeat(100), 500, until, bodyLifetimes));
  // thirty that connect and send nothing
  const crowd = { closed: 0 };
  const quiet = Array.from({ length: 30 }, () => silent(crowd));

  await sleep(300);  // the attack under way
  const startCycles = (await status()).cycles;
  const startMs = performance.now();
  const { latencies, failures } = await operator(until, 0.1);
  await Promise.all(attackers);
  const driven = await status();
  // the real-time loop runs on its own thread: one cycle every 30 ms, attack or not
  const cycleRate = (driven.cycles - startCycles) / ((performance.now() - startMs) / 30);
  quiet.forEach((c) => c.end());
  viewer.end();

  t.diagnostic(`command latency without attack: ${describe(calm.latencies.command)}`);
  t.diagnostic(`status latency without attack: ${describe(calm.latencies.status)}`);
  t.diagnostic(`command latency under attack: ${describe(latencies.command)}`);
  t.diagnostic(`status latency under attack: ${describe(latencies.status)}`);
  t.diagnostic(`slow-header clients closed by the server after ${describe(headerLifetimes)}`);
  t.diagnostic(`slow-body clients closed by the server after ${describe(bodyLifetimes)}`);
  t.diagnostic(`silent connections closed by the server: ${crowd.closed} of 30`);
  t.diagnostic(`memory: ${JSON.stringify(memory())} MB`);
  t.diagnostic(`planner cycles during the attack: ${(100 * cycleRate).toFixed(1)} % of one per 30 ms`);
  assert.deepEqual(failures, []);
  assert.ok(cycleRate > 0.5, `planner cycles at ${cycleRate} of their rate`);
  assert.ok(latencies.command.length > 50, `only ${latencies.command.length} commands answered`);
  assert.ok(Math.max(...latencies.command) < 1000, `command latency ${describe(latencies.command)}`);
  assert.ok(Math.max(...latencies.status) < 1000, `status latency ${describe(latencies.status)}`);
  // each slow client is dropped once its request has taken 2 s, however it trickles
  assert.ok(headerLifetimes.length >= 12, `${headerLifetimes.length} slow-header clients dropped`);
  assert.ok(Math.max(...headerLifetimes) < 4000, `slow-header lifetimes ${describe(headerLifetimes)}`);
  assert.ok(bodyLifetimes.length >= 6 && Math.max(...bodyLifetimes) < 4000, `slow-body ${describe(bodyLifetimes)}`);
  assert.equal(driven.requested_v, 0.1, "the commands reached the robot");
  assert.equal(driven.timed_out, false);
});

test("a crowd beyond the connection cap does not lock out the operator", { skip }, async (t) => {
  const crowd = { closed: 0 };
  const quiet = [];
  for (let i = 0; i < 150; ++i) quiet.push(silent(crowd));
  await Promise.all(quiet.map((c) => c.ready));
  await sleep(200);
  const { latencies, failures } = await operator(performance.now() + 1500, 0);
  const closedByServer = crowd.closed;
  quiet.forEach((c) => c.end());
  t.diagnostic(`150 silent connections: ${closedByServer} closed by the server to stay under the cap`);
  t.diagnostic(`command latency: ${describe(latencies.command)}; status: ${describe(latencies.status)}`);
  assert.deepEqual(failures, []);
  assert.ok(closedByServer >= 150 - 64, `only ${closedByServer} of the crowd were closed`);
  assert.ok(Math.max(...latencies.command, ...latencies.status) < 1000);
});

test("clients that leave their answers unread do not hold up the operator", { skip }, async (t) => {
  // two clients pipelining status requests and reading none of the answers: once their side
  // holds no more, a worker would wait on them; the gate closes them instead
  const request = head("GET /api/status HTTP/1.1");
  const until = performance.now() + 4000;
  const readers = [0, 1].map(() => {
    const sock = net.connect({ host: HOST, port });
    const client = { sent: 0, closed: false, sock };
    const push = () => {
      while (performance.now() < until && !sock.destroyed) {
        client.sent += 1;
        if (!sock.write(request.repeat(100))) return sock.once("drain", push);
      }
    };
    sock.on("connect", () => {
      sock.pause();
      push();
    });
    sock.on("error", () => undefined);
    sock.on("close", () => (client.closed = true));
    return client;
  });
  await sleep(300);
  const { latencies, failures } = await operator(until, 0);
  readers.forEach((c) => c.sock.resume());  // read, to see the server's close
  for (let i = 0; i < 60 && !readers.every((c) => c.closed); ++i) await sleep(50);
  readers.forEach((c) => c.sock.destroy());
  t.diagnostic(`requests pipelined: ${readers.map((c) => c.sent * 100).join(", ")}; closed by the server: ${readers.map((c) => c.closed).join(", ")}`);
  t.diagnostic(`command latency: ${describe(latencies.command)}; status: ${describe(latencies.status)}`);
  assert.deepEqual(failures, []);
  assert.ok(Math.max(...latencies.command, ...latencies.status) < 1000);
  assert.ok(readers.every((c) => c.closed), "the server closed the clients that do not read");
});

test("an oversized body is refused before it is read", { skip }, async (t) => {
  const before = memory();
  // 300 MB declared: 413 without waiting for the body, then the server closes while it is pushed
  const big = await pushBody(head("POST /api/command HTTP/1.1", { "Content-Length": String(300e6) }), 300e6);
  assert.equal(big.status, 413);
  // the same from another site's page: 403 (Origin is checked first)
  const foreign = await pushBody(
    head("POST /api/command HTTP/1.1", { Origin: "http://evil.example", "Content-Length": String(300e6) }),
    300e6,
  );
  assert.equal(foreign.status, 403);
  // no Content-Length: chunked bodies are not read at all
  const chunked = await exchange(head("POST /api/command HTTP/1.1", { "Transfer-Encoding": "chunked" }) + "10\r\n");
  assert.equal(chunked.status, 411);
  // a head beyond 16 KB
  const huge = await exchange(head("GET /api/status HTTP/1.1").slice(0, -2) + "X-Big: " + "a".repeat(20000) + "\r\n\r\n");
  assert.equal(huge.status, 431);
  const after = memory();
  t.diagnostic(`413 after ${ms(big.answerMs)} (then ${big.pushed / 1e6} MB pushed before the server closed); 403 after ${ms(foreign.answerMs)}`);
  t.diagnostic(`memory before ${JSON.stringify(before)} MB, after ${JSON.stringify(after)} MB`);
  assert.ok(big.answerMs < 1000 && foreign.answerMs < 1000);
  assert.ok(after.rss < memoryBound, `VmRSS ${after.rss} MB`);
  assert.ok(after.peak < memoryBound, `VmHWM ${after.peak} MB`);
});

test("compressed bodies are refused, not expanded", { skip }, async (t) => {
  // a small gzip body (1 MB of zeros): 415
  const small = zlib.gzipSync(Buffer.alloc(1 << 20));
  const r1 = await exchange(
    Buffer.concat([
      Buffer.from(head("POST /api/command HTTP/1.1", { "Content-Encoding": "gzip", "Content-Length": String(small.length) })),
      small,
    ]),
  );
  assert.equal(r1.status, 415);
  // 1 MB of gzip members that expand to 1 GiB: refused by its size before the coding is looked at
  const member = zlib.gzipSync(Buffer.alloc(16 << 20));
  const bomb = Buffer.concat(Array.from({ length: 64 }, () => member));
  const r2 = await pushBody(
    head("POST /api/command HTTP/1.1", { "Content-Encoding": "gzip", "Content-Length": String(bomb.length) }),
    bomb.length,
  );
  assert.ok(r2.status === 413 || r2.status === 415, `status ${r2.status}`);
  const r3 = await exchange(
    head("POST /api/command HTTP/1.1", { "Content-Encoding": "deflate", "Content-Length": "2" }) + "{}",
  );
  assert.equal(r3.status, 415);
  const m = memory();
  t.diagnostic(`gzip ${small.length} B -> ${r1.status}; gzip bomb ${(bomb.length / 1e6).toFixed(2)} MB (1 GiB expanded) -> ${r2.status}; memory ${JSON.stringify(m)} MB`);
  assert.ok(m.rss < memoryBound && m.peak < memoryBound, JSON.stringify(m));
  // the server still takes commands
  const ok = await fetch(`${base}api/command`, { method: "POST", body: '{"v": 0, "w": 0}' });
  assert.equal(ok.status, 204);
});

// 1000 ranges of the whole page in a 3 KB request: httplib answered 206 with a multipart body it
// built in memory, a copy of the page per range (672 MB; the server's peak went from 13 MB to
// 700 MB, and 64 connections could ask at once). One range is served as before.
test("several ranges are refused, not built into a multipart answer", { skip }, async (t) => {
  const thousand = "bytes=" + Array(1000).fill("0-").join(",");
  const many = await exchange(head("GET / HTTP/1.1", { Range: thousand }), { maxBytes: 1 << 20 });
  assert.equal(many.status, 416, `${many.bytes} bytes: ${many.text.slice(0, 80)}`);
  assert.ok(many.bytes < 1024 && many.closedByServer, `${many.bytes} bytes`);
  const two = await exchange(head("GET /api/status HTTP/1.1", { Range: "bytes=0-3, 5-8" }));
  assert.equal(two.status, 416);
  // a second Range (httplib would take the first): 400
  const twice = await exchange(
    head("GET / HTTP/1.1", { Range: "bytes=0-9" }).slice(0, -2) + `Range: ${thousand}\r\n\r\n`,
  );
  assert.equal(twice.status, 400);
  const page = await fetch(base, { signal: AbortSignal.timeout(3000) });
  assert.equal(page.status, 200);
  const full = Buffer.from(await page.arrayBuffer());
  const one = await fetch(base, { headers: { Range: "bytes=0-99" }, signal: AbortSignal.timeout(3000) });
  assert.equal(one.status, 206);
  assert.deepEqual(Buffer.from(await one.arrayBuffer()), full.subarray(0, 100));
  const m = memory();
  t.diagnostic(`1000 ranges (${thousand.length} B): ${many.status}, ${many.bytes} B answered in ${ms(many.ms)}; the page ${full.length} B; memory ${JSON.stringify(m)} MB`);
  assert.ok(m.rss < memoryBound && m.peak < memoryBound, JSON.stringify(m));
});

test("other sites cannot take the event stream", { skip }, async (t) => {
  const foreign = [
    { Origin: "http://evil.example" },
    { Origin: "null" },
    { Origin: `http://127.0.0.1:${port + 1}` },
    { "Sec-Fetch-Site": "cross-site" },  // an <img> or <script> of another site: no Origin
    { "Sec-Fetch-Site": "same-site" },
  ];
  const refused = [];
  for (let i = 0; i < 8; ++i)
    refused.push(await exchange(head("GET /api/stream HTTP/1.1", foreign[i % foreign.length]), { timeoutMs: 2000 }));
  assert.deepEqual(refused.map((r) => r.status), Array(8).fill(403));
  assert.ok(refused.every((r) => r.closedByServer));
  assert.equal((await status()).streams, 0, "no foreign stream holds a slot");
  // a foreign DNS name for our address (DNS rebinding)
  const rebound = await exchange(`GET /api/stream HTTP/1.1\r\nHost: evil.example:${port}\r\n\r\n`);
  assert.equal(rebound.status, 403);

  // the four slots are all there for this server's viewers; a fifth is turned away
  const viewers = [0, 1, 2, 3].map(() => streamClient(true));
  await waitForStatus((s) => s.streams === 4, "four viewers", 3000);
  const fifth = await exchange(head("GET /api/stream HTTP/1.1"), { timeoutMs: 2000 });
  assert.equal(fifth.status, 503);
  await sleep(200);
  assert.ok(viewers.every((v) => v.status() === 200 && v.bytes > 1000 && !v.closed));
  viewers.forEach((v) => v.end());
  const gone = await waitForStatus((s) => s.streams === 0, "viewers gone", 3000);
  t.diagnostic(`8 foreign stream requests refused (403) in ${describe(refused.map((r) => r.ms))}; closed viewers counted out after ${ms(gone.ms)}`);
});

test("a stream that never reads is dropped and its slot freed", { skip }, async (t) => {
  const stalled = [0, 1, 2, 3].map(() => streamClient(false));
  await waitForStatus((s) => s.streams === 4, "four streams", 3000);
  const started = performance.now();
  const freed = await waitForStatus((s) => s.streams === 0, "stalled streams dropped", 30000);
  const dropMs = performance.now() - started;
  // once they read what they were sent, they see the server's close
  stalled.forEach((c) => c.resume());
  for (let i = 0; i < 60 && !stalled.every((c) => c.closed); ++i) await sleep(50);
  assert.ok(stalled.every((c) => c.closed), "the server closed the stalled connections");
  // a viewer that reads gets a slot and the rows
  const viewer = streamClient(true);
  await waitForStatus((s) => s.streams === 1, "a new viewer", 3000);
  await sleep(500);
  assert.equal(viewer.status(), 200);
  assert.match(viewer.text, /\r\n\r\n[\s\S]*data: /);
  viewer.end();
  stalled.forEach((c) => c.end());
  t.diagnostic(`four non-reading streams counted as viewers for ${ms(dropMs)} (status polls: ${ms(freed.ms)}), then dropped`);
  assert.ok(dropMs < 15000, `dropped after ${dropMs} ms`);
});

test("a key given twice in a body is refused by name", { skip }, async () => {
  // as the YAML readers refuse a key given twice: which of the two would be the command?
  const post = (path, body) => fetch(`${base}${path}`, { method: "POST", body, signal: AbortSignal.timeout(3000) });
  const twice = await post("api/command", '{"v": 0.3, "w": 0, "v": 0.5}');
  assert.equal(twice.status, 400);
  assert.match(await twice.text(), /^the key "v" is given twice/);
  const gait = await post("api/gait", '{"gait": "pace", "gait": "trot"}');
  assert.equal(gait.status, 400);
  assert.match(await gait.text(), /^the key "gait" is given twice/);
  assert.equal((await status()).pending_gait, "");
  // one of each is a command
  const once = await post("api/command", '{"v": 0.1, "w": 0}');
  assert.equal(once.status, 204);
  assert.equal((await status()).requested_v, 0.1);
});

// A session that ends before its server thread has begun to listen: stop() did nothing then, and
// the tool waited for that thread for ever (SIGTERM too); now and then a start hung. With threads
// that start late (PEDGAIT_SLOW_THREADS, preloaded; not beside a sanitizer's runtime) every one.
test("a session that ends at once exits", { skip }, async () => {
  const slow = process.env.PEDGAIT_SANITIZED === "1" ? "" : process.env.PEDGAIT_SLOW_THREADS || "";
  const env = slow ? { ...process.env, LD_PRELOAD: slow } : process.env;
  for (let i = 0; i < 3; ++i) {
    const p = await freePort();
    const child = spawn(pedgaitBin, ["serve", "--port", String(p), "--duration", "0.000001"], {
      stdio: "ignore",
      env,
    });
    const code = await new Promise((resolve) => {
      const timer = setTimeout(() => {
        child.kill("SIGKILL");
        resolve("hung");
      }, 10000);
      child.once("exit", (c) => {
        clearTimeout(timer);
        resolve(c);
      });
    });
    assert.equal(code, 0, `start ${i + 1}`);
  }
});

// A second server on the port of the first: with httplib's SO_REUSEPORT it bound the port too,
// and the kernel split the connections between the two robots. It exits at once, saying why.
test("a second server on the same port exits with the reason", { skip }, async () => {
  const second = spawn(pedgaitBin, ["serve", "--port", String(port), "--gait", "pace", "--duration", "3"], {
    stdio: ["ignore", "ignore", "pipe"],
  });
  let err = "";
  second.stderr.on("data", (d) => (err += d));
  const code = await new Promise((resolve) => {
    const timer = setTimeout(() => {
      second.kill("SIGKILL");
      resolve("hung");
    }, 10000);
    second.once("close", (c) => {
      clearTimeout(timer);
      resolve(c);
    });
  });
  assert.equal(code, 1, err);
  assert.match(err, new RegExp(`^pedgait serve: cannot listen on 127\\.0\\.0\\.1:${port}: the port is in use \\(`));
  // every new connection still reaches the first
  for (let i = 0; i < 8; ++i) {
    const r = await exchange(head("GET /api/status HTTP/1.1", { Connection: "close" }));
    assert.equal(r.status, 200);
    assert.match(r.text, /"gait":"trot"/);
  }
});

test("memory stays small through all of it", { skip }, async (t) => {
  const m = memory();
  t.diagnostic(`VmRSS ${m.rss.toFixed(1)} MB, peak (VmHWM) ${m.peak.toFixed(1)} MB`);
  assert.ok(m.peak < memoryBound, `peak ${m.peak} MB`);
  await waitForStatus((s) => s.streams === 0, "no viewer left", 3000);
});
