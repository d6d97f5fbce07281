// The operator's wait, from the browser: the page in headless Chromium drives a live session of
// one lane (`--controller`, default direct; shield on, the console's 500 Hz loop) with the
// arrow keys, a press every 150 ms, and reads each new latency stamp the server streams back:
// from the key's input event to the server (on the server's clock by the connection's offset),
// and from there to the command on the arm's link, stage by stage. Reported: median, p99 and
// worst of each, and of the whole way (input event → command on the link). Not a test: it
// asserts nothing and is run by hand (`npm run bench:latency`).
//
//   SHARED_CONTROL_BIN=…/shared-control node e2e/latency.mjs [--seconds 20] [--controller mpc]

import { launchChromium, startConsole } from "./serve.mjs";

const binary = process.env.SHARED_CONTROL_BIN ?? "../target/release/shared-control";
const option = (name, fallback) => {
  const at = process.argv.indexOf(name);
  return at > 0 ? process.argv[at + 1] : fallback;
};
const seconds = Number(option("--seconds", "20"));
const controller = option("--controller", "direct");
if (!(seconds > 0)) throw new Error("--seconds takes a positive number");

function quantile(sorted, q) {
  return sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : NaN;
}

function describe(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const f = (v) => v.toFixed(2).padStart(7);
  return `${f(quantile(sorted, 0.5))} / ${f(quantile(sorted, 0.99))} / ${f(sorted[sorted.length - 1] ?? NaN)}`;
}

const { url, stop } = await startConsole(binary, "latency-bench");
let browser;
try {
  browser = await launchChromium();
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(url);
  await page.waitForFunction(() => window.consoleState?.snapshot()?.frame, null, { timeout: 20000 });
  await page.evaluate(async (controller) => {
    const r = await fetch("/api/sessions", {
      method: "POST",
      headers: window.consoleState.headers({ "content-type": "application/json" }),
      body: JSON.stringify({ lanes: [controller], source: { kind: "live" } }),
    });
    if (r.status !== 201) throw new Error(`session refused: ${r.status} ${await r.text()}`);
  }, controller);
  await page.waitForFunction((c) => window.consoleState.snapshot().frame?.lanes[0]?.controller === c, controller, { timeout: 10000 });
  await page.evaluate(() => document.activeElement?.blur());
  const stamps = [];
  let last = null;
  const keys = ["ArrowUp", "ArrowLeft", "ArrowDown", "ArrowRight"];
  const end = Date.now() + seconds * 1000;
  for (let i = 0; Date.now() < end; i++) {
    await page.keyboard.press(keys[i % keys.length]);
    await page.waitForTimeout(150);
    const latency = await page.evaluate(() => window.consoleState.snapshot().frame?.lanes[0]?.latency ?? null);
    if (latency && latency.input_to_server_ms !== null && JSON.stringify(latency) !== last) {
      last = JSON.stringify(latency);
      stamps.push(latency);
    }
  }
  const column = (f) => stamps.map(f);
  console.log(`${controller}, live, shielded, ${stamps.length} key presses measured (median / p99 / worst, ms)`);
  console.log(`  key event → the server               ${describe(column((s) => s.input_to_server_ms))}`);
  console.log(`  the server → the tick that used it   ${describe(column((s) => s.target_to_tick_ms))}`);
  console.log(`  the controller                       ${describe(column((s) => s.controller_ms))}`);
  console.log(`  target received → command on link    ${describe(column((s) => s.total_ms))}`);
  console.log(`  total: key event → command on link   ${describe(column((s) => s.input_to_server_ms + s.total_ms))}`);
  console.log(`  then: link → the arm's next state    ${describe(column((s) => s.link_to_arm_ms))}`);
} finally {
  await browser?.close();
  stop();
}
