// What the browser tests share: a free loopback port, waiting for `shared-control serve`, and
// what the benchmarks start: a console of its own and headless Chromium on software WebGL.

import { spawn } from "node:child_process";
import { mkdtempSync, rmSync } from "node:fs";
import { createServer } from "node:net";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";

export function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
    server.on("error", reject);
  });
}

/// Resolves once the console at `url` answers, or fails when `child` (its process) exits or 10 s
/// pass.
export async function waitForServer(url, child) {
  for (let i = 0; i < 100; i++) {
    if (child.exitCode !== null) throw new Error(`server exited with ${child.exitCode}`);
    try {
      const r = await fetch(`${url}/api/controllers`);
      if (r.ok) return;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error("server did not come up in 10 s");
}

/// `binary serve` on a free loopback port with recordings in a temporary directory, once it
/// answers; `stop()` ends it and removes the recordings.
export async function startConsole(binary, name) {
  const port = await freePort();
  const url = `http://127.0.0.1:${port}`;
  const recordings = mkdtempSync(join(tmpdir(), `${name}-`));
  const server = spawn(binary, ["serve", "--addr", `127.0.0.1:${port}`, "--recordings", recordings], {
    stdio: ["ignore", "ignore", "ignore"],
  });
  const stop = () => {
    server.kill("SIGTERM");
    rmSync(recordings, { recursive: true, force: true });
  };
  try {
    await waitForServer(url, server);
  } catch (e) {
    stop();
    throw e;
  }
  return { url, stop };
}

/// Headless Chromium drawing WebGL in software (SwiftShader), as on a machine without a GPU.
export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-first-run"],
  });
}
