// `pedgait serve` for the tests that talk to it: the browser's (helpers.mjs re-exports these) and
// the server's own (tests/app/serve_test.mjs, which runs without npm packages).
import { spawn } from "node:child_process";
import net from "node:net";

export const pedgaitBin = process.env.PEDGAIT_BIN || "";

export function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

// Starts `pedgait serve`, resolves once it answers /api/status.
export async function startServe(args) {
  const child = spawn(pedgaitBin, ["serve", ...args], { stdio: ["ignore", "pipe", "pipe"] });
  let output = "";
  child.stdout.on("data", (d) => (output += d));
  child.stderr.on("data", (d) => (output += d));
  const port = args[args.indexOf("--port") + 1];
  const deadline = Date.now() + 10000;
  while (Date.now() < deadline) {
    if (child.exitCode !== null) throw new Error(`pedgait serve exited: ${output}`);
    try {
      const r = await fetch(`http://127.0.0.1:${port}/api/status`);
      if (r.ok) return { child, url: `http://127.0.0.1:${port}/`, output: () => output };
    } catch {
      // not listening yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  child.kill();
  throw new Error(`pedgait serve did not answer on port ${port}: ${output}`);
}
