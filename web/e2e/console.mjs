// End-to-end test of the console in a real browser (Debian's Chromium, driven by
// playwright-core): starts `shared-control serve` on a free port, loads the page, runs a
// DRL-vs-MPC side-by-side session on a built-in trace, checks that both arms move and the plots
// update, finds the session's recording listed with its download link and viewer command,
// uploads a malformed trace and expects the error inline, presses the E-STOP and expects the
// page to say so and the arms to hold (the button and the state on screen at 1600×1000 and
// 390×844), removes the recordings directory and expects the failed recording on screen, saves a
// screenshot, and with an operator token checks
// that only the page holding it drives.
//
//   SHARED_CONTROL_BIN=path/to/shared-control node e2e/console.mjs [screenshot.png]

import { spawn } from "node:child_process";
import { strict as assert } from "node:assert";
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { createServer } from "node:net";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";

const binary = process.env.SHARED_CONTROL_BIN ?? "../target/release/shared-control";
const screenshot = process.argv[2] ?? "console-e2e.png";

function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
    server.on("error", reject);
  });
}

async function waitForServer(url, child) {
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

const port = await freePort();
const url = `http://127.0.0.1:${port}`;
const recordings = mkdtempSync(join(tmpdir(), "console-e2e-"));
const server = spawn(binary, ["serve", "--addr", `127.0.0.1:${port}`, "--recordings", recordings], {
  stdio: ["ignore", "inherit", "inherit"],
});
let browser;
try {
  await waitForServer(url, server);
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: [
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
    ],
  });
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const pageErrors = [];
  page.on("pageerror", (e) => pageErrors.push(e.message));
  await page.goto(url);
  await page.waitForSelector("#connection.ok", { timeout: 10000 });

  // DRL and MPC side by side on set1 #0.
  await page.selectOption("#lane-0", "drl");
  await page.selectOption("#lane-1", "mpc");
  await page.check("#source-trace");
  await page.selectOption("#trace", "set1:0");
  await page.click("#start");
  await page.waitForFunction(
    () => {
      const s = window.consoleState?.snapshot();
      return s?.session?.lanes?.length === 2 && s.session.source.kind === "trace" && s.plotted > 5;
    },
    null,
    { timeout: 10000 },
  );
  const before = await page.evaluate(() => window.consoleState.snapshot());
  await page.waitForTimeout(2500);
  const after = await page.evaluate(() => window.consoleState.snapshot());
  assert.equal(after.frame.lanes.length, 2);
  assert.deepEqual(after.frame.lanes.map((l) => l.controller), ["drl", "mpc"]);
  for (const lane of [0, 1]) {
    const moved = Math.max(...after.frame.lanes[lane].q.map((v, i) => Math.abs(v - before.frame.lanes[lane].q[i])));
    assert.ok(moved > 0.01, `lane ${lane} moved ${moved} rad`);
  }
  assert.ok(after.plotted >= before.plotted + 30, `plots grew from ${before.plotted} to ${after.plotted} ticks`);
  assert.ok(after.frame.session.ref_t > before.frame.session.ref_t + 1.5, "the reference advances");
  // The summary table shows both lanes, the plots are drawn.
  assert.equal(await page.locator("#summary tr").count(), 2);
  assert.ok((await page.locator(".plot canvas").count()) >= 9, "shared and per-lane plots");

  // The session's recording is listed, with its download link and the command that opens it.
  const recording = after.frame.session.recording;
  assert.match(recording, /^session-\d{8}-\d{6}-\d+\.rrd$/);
  const item = page.locator(`#recordings li[data-name="${recording}"]`);
  await item.waitFor({ timeout: 5000 });
  assert.equal(await item.locator("a").getAttribute("href"), `/api/recordings/${recording}`);
  assert.equal(await item.locator("code").textContent(), `rerun ${join(recordings, recording)}`);
  assert.match(await page.textContent("#session-line"), new RegExp(`recording ${recording}`));

  // A malformed trace: the error appears inline, with the line.
  await page.setInputFiles("#upload", {
    name: "broken.csv",
    mimeType: "text/csv",
    buffer: Buffer.from("t,x,y,z\n0,0.4,0.1,0.3\n0.1,0.4,oops,0.3\n"),
  });
  await page.waitForSelector("#upload-message.error", { timeout: 5000 });
  const message = await page.textContent("#upload-message");
  assert.match(message, /broken\.csv \(line 3, column 3\)/);
  assert.match(message, /oops/);

  // The E-STOP: within 2 s the page says the session is stopped by it, and the arms hold still.
  await page.click("#estop");
  await page.waitForFunction(() => /stopped \(E-STOP\)/.test(document.querySelector("#session-line")?.textContent ?? ""), null, {
    timeout: 2000,
  });
  const held = await page.evaluate(() => window.consoleState.snapshot());
  await page.waitForTimeout(1000);
  const still = await page.evaluate(() => window.consoleState.snapshot());
  for (const lane of [0, 1]) {
    const moved = Math.max(...still.frame.lanes[lane].q.map((v, i) => Math.abs(v - held.frame.lanes[lane].q[i])));
    assert.ok(moved < 0.02, `lane ${lane} moved ${moved} rad in the second after the E-STOP`);
    assert.ok(still.frame.lanes[lane].held, `lane ${lane} is held`);
  }

  // On a desktop and on a phone, the E-STOP button and the stopped state are on screen.
  for (const viewport of [{ width: 1600, height: 1000 }, { width: 390, height: 844 }]) {
    await page.setViewportSize(viewport);
    await page.evaluate(() => window.scrollTo(0, 0));
    const button = await page.locator("#estop").boundingBox();
    assert.ok(
      button && button.x >= 0 && button.y >= 0 && button.x + button.width <= viewport.width && button.y + button.height <= viewport.height,
      `E-STOP button inside the ${viewport.width}×${viewport.height} viewport: ${JSON.stringify(button)}`,
    );
    assert.ok(await page.locator("#session-line").isVisible(), `session line visible at ${viewport.width}×${viewport.height}`);
    assert.match(await page.textContent("#session-line"), /stopped \(E-STOP\)/);
  }
  await page.setViewportSize({ width: 1400, height: 1000 });

  // A recording that fails is said on screen: the recordings directory goes away, and the next
  // session's line says its recording failed, within 2 s.
  rmSync(recordings, { recursive: true, force: true });
  await page.click("#start");
  await page.waitForFunction(() => /recording failed: cannot create a recording/.test(document.querySelector("#session-line")?.textContent ?? ""), null, {
    timeout: 2000,
  });
  mkdirSync(recordings, { recursive: true });

  await page.screenshot({ path: screenshot, fullPage: true });
  assert.deepEqual(pageErrors, [], "no errors in the page");

  // With a token: the page opened with #token=… drives; another is a viewer and is refused.
  const tokenPort = await freePort();
  const tokenUrl = `http://127.0.0.1:${tokenPort}`;
  const guarded = spawn(
    binary,
    ["serve", "--addr", `127.0.0.1:${tokenPort}`, "--recordings", recordings, "--token", "e2e-operator-token"],
    { stdio: ["ignore", "inherit", "inherit"] },
  );
  try {
    await waitForServer(tokenUrl, guarded);
    const operator = await browser.newPage();
    await operator.goto(`${tokenUrl}/#token=e2e-operator-token`);
    await operator.waitForFunction(() => document.querySelector("#role")?.textContent === "operator", null, {
      timeout: 10000,
    });
    const viewer = await browser.newPage();
    await viewer.goto(tokenUrl);
    await viewer.waitForFunction(() => /viewer · .* drives/.test(document.querySelector("#role")?.textContent ?? ""), null, {
      timeout: 10000,
    });
    await viewer.click("#start");
    await viewer.waitForFunction(() => /cannot start: the operator token is missing/.test(document.querySelector("#session-line")?.textContent ?? ""), null, {
      timeout: 5000,
    });
    await operator.click("#start");
    await operator.waitForFunction(() => window.consoleState?.snapshot()?.session?.lanes?.length === 2, null, {
      timeout: 5000,
    });
  } finally {
    guarded.kill("SIGINT");
  }
  console.log(
    `e2e ok: both arms moved, ${after.plotted} ticks plotted, recording listed, upload error shown, E-STOP shown and held at 1600×1000 and 390×844, failed recording shown, token: operator drives and viewer is refused; screenshot ${screenshot}`,
  );
} finally {
  await browser?.close();
  server.kill("SIGINT");
}
