// The console's frame-time benchmark: the page in headless Chromium on software WebGL (SwiftShader,
// what a machine without a GPU draws with), four lanes on a set 1 trace, for a stated time at each
// of the three sizes the browser test screenshots. Reported per size: the time of a render call of
// the 3D view (median, p99, worst) and the interval between the page's animation frames, the
// latter being what the operator sees as smoothness (a stalled main thread shows there). Not a
// test: it asserts nothing and is run by hand (`npm run bench:frames`).
//
//   SHARED_CONTROL_BIN=…/shared-control node e2e/frames.mjs [--seconds 20]

import { launchChromium, startConsole } from "./serve.mjs";

const binary = process.env.SHARED_CONTROL_BIN ?? "../target/release/shared-control";
const lanesArg = process.argv.indexOf("--lanes");
const laneCount = lanesArg > 0 ? Number(process.argv[lanesArg + 1]) : 4;
const secondsArg = process.argv.indexOf("--seconds");
const seconds = secondsArg > 0 ? Number(process.argv[secondsArg + 1]) : 20;
if (!(seconds > 0)) throw new Error("--seconds takes a positive number");

const sizes = [
  { width: 1600, height: 1000 },
  { width: 1280, height: 720 },
  { width: 390, height: 844 },
];

function quantile(sorted, q) {
  return sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : NaN;
}

function describe(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const f = (v) => v.toFixed(1);
  return `median ${f(quantile(sorted, 0.5))} ms, p99 ${f(quantile(sorted, 0.99))} ms, worst ${f(sorted[sorted.length - 1] ?? NaN)} ms (${sorted.length})`;
}

const { url, stop } = await startConsole(binary, "frames-bench");
let browser;
try {
  browser = await launchChromium();
  for (const size of sizes) {
    const page = await browser.newPage({ viewport: size });
    await page.goto(url);
    await page.waitForFunction(() => window.consoleState?.snapshot()?.frame, null, { timeout: 20000 });
    const lanes = ["drl", "mpc", "hybrid", "direct"].slice(0, laneCount);
    await page.evaluate(async (lanes) => {
      const r = await fetch("/api/sessions", {
        method: "POST",
        headers: window.consoleState.headers({ "content-type": "application/json" }),
        body: JSON.stringify({ lanes, source: { kind: "trace", id: "set1:0" } }),
      });
      if (r.status !== 201) throw new Error(`session refused: ${r.status} ${await r.text()}`);
    }, lanes);
    await page.waitForFunction((n) => window.consoleState.snapshot().frame?.lanes.length === n, lanes.length, { timeout: 10000 });
    // The frames between now and the end: intervals of requestAnimationFrame, and render calls.
    const measured = await page.evaluate(async (ms) => {
      const renders = window.consoleState.snapshot().renderMs.length;
      const intervals = [];
      let last = performance.now();
      const end = last + ms;
      await new Promise((done) => {
        const frame = (now) => {
          intervals.push(now - last);
          last = now;
          if (now < end) requestAnimationFrame(frame);
          else done();
        };
        requestAnimationFrame(frame);
      });
      // The page keeps its last 600 render times: all of them if the window filled it.
      const all = window.consoleState.snapshot().renderMs;
      return { intervals, renders: all.length < 600 ? all.slice(renders) : all };
    }, seconds * 1000);
    console.log(
      `${size.width}×${size.height}, ${lanes.length} lanes, ${seconds} s: render ${describe(measured.renders)}; frame interval ${describe(measured.intervals)}`,
    );
    await page.close();
  }
} finally {
  await browser?.close();
  stop();
}
