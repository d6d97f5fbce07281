// End-to-end test of the webcam hand teleop (issue 22) in a real browser: Debian's Chromium with
// its fake camera fed real photos and a real clip of a hand (`e2e/fixtures/hands/`), MediaPipe
// Hands served by the console itself (CPU inference: headless Chromium has no GPU). It checks
// what the user sees and what the server gets:
// - a gripping hand (the thumbs-up photo: a closed fist) gliding left and right across the
//   camera is found in the frames, the clutch shows "gripping", and the streamed reference p_d
//   follows it: to the operator's right on screen as the hand goes to their right (the preview
//   is mirrored), over more than 5 cm; when the hand opens (an open-palm photo follows in the
//   clip), the reference freezes where the grip left it, and the page says so;
// - an open palm (the real 2 s clip) is found, the clutch shows "open", and the reference does
//   not move while it is in view;
// - at 390×844 the clutch state is on screen in the controls drawer;
// - with no camera to be had, "Hand tracking could not start: …" is on screen, and 2 s later;
// - nothing of MediaPipe is fetched from anywhere but the console (every request is to it).
// With `--bench N`, it reports instead the model's time per frame and the time from a camera
// frame to the target sent, median, p90 and worst over N frames, for the lite and the full model
// (on the gliding fist; HAND_BENCH_CLIP=FILE feeds another clip).
//
//   SHARED_CONTROL_BIN=path/to/shared-control node e2e/hand.mjs [--bench N]

import { spawn } from "node:child_process";
import { strict as assert } from "node:assert";
import { mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";
import { freePort, waitForServer } from "./serve.mjs";
import { clip } from "./fake_camera.mjs";

const binary = process.env.SHARED_CONTROL_BIN ?? "../target/release/shared-control";
const fixtures = new URL("./fixtures/hands/", import.meta.url).pathname;
const benchIndex = process.argv.indexOf("--bench");
const benchFrames = benchIndex > 0 ? Number(process.argv[benchIndex + 1] ?? 60) : 0;

const FLAGS = ["--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync"];
const launch = (camera) =>
  chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: camera ? [...FLAGS, "--use-fake-device-for-media-stream", "--use-fake-ui-for-media-stream", `--use-file-for-fake-video-capture=${camera}`] : FLAGS,
  });

/// A page on the console in a live session of one DRL lane, the camera started with `model`;
/// resolves once the hand tracker has handled a first frame.
async function handPage(browser, url, model = "lite") {
  const page = await browser.newPage({ viewport: { width: 1600, height: 1000 } });
  const foreign = [];
  page.on("request", (r) => {
    if (!r.url().startsWith(url) && !r.url().startsWith("data:") && !r.url().startsWith("blob:")) foreign.push(r.url());
  });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForSelector("#connection.ok", { timeout: 10000 });
  await page.selectOption("#lane-1", "");
  await page.check("#source-live");
  await page.click("#start");
  await page.waitForFunction(() => window.consoleState.snapshot().frame?.session.source.kind === "live", null, { timeout: 5000 });
  await page.selectOption("#hand-model", model);
  await page.click("#hand-start");
  await page.waitForFunction(() => (window.consoleState.snapshot().hand?.frames ?? 0) > 3, null, { timeout: 60000 });
  return { page, foreign, errors };
}

/// Samples of the hand and the streamed reference, every 50 ms for `ms`.
async function watch(page, ms) {
  return page.evaluate(async (ms) => {
    const out = [];
    const end = performance.now() + ms;
    while (performance.now() < end) {
      const s = window.consoleState.snapshot();
      out.push({ hand: s.hand, p_d: s.frame?.p_d, state: document.querySelector("#hand-state")?.textContent, clutch: document.querySelector("#hand-state")?.dataset.clutch });
      await new Promise((r) => setTimeout(r, 50));
    }
    return out;
  }, ms);
}

const port = await freePort();
const url = `http://127.0.0.1:${port}`;
const server = spawn(binary, ["serve", "--addr", `127.0.0.1:${port}`, "--recordings", mkdtempSync(join(tmpdir(), "hand-e2e-"))], {
  stdio: ["ignore", "inherit", "inherit"],
});
const browsers = [];
try {
  await waitForServer(url, server);
  const plain = await launch(null);
  browsers.push(plain);
  // 4 s of a fist gliding across and back, then 2 s of an open palm standing (the clip loops).
  const sweep = join(mkdtempSync(join(tmpdir(), "hand-clip-")), "fist-sweep.y4m");
  await clip(
    plain,
    [
      { image: join(fixtures, "thumb_up.jpg"), frames: 100, glide: true },
      { image: join(fixtures, "open_palm_down.jpg"), frames: 50, glide: false },
    ],
    sweep,
  );

  if (benchFrames > 0) {
    const figures = {};
    for (const model of ["lite", "full"]) {
      const browser = await launch(process.env.HAND_BENCH_CLIP || sweep);
      browsers.push(browser);
      const { page } = await handPage(browser, url, model);
      const samples = await page.evaluate(async (n) => {
        const out = [];
        let seen = 0;
        while (out.length < n) {
          const h = window.consoleState.snapshot().hand;
          if (h && h.frames > seen) {
            seen = h.frames;
            out.push({ model: h.modelMs, sent: h.frameToTargetMs, decided: h.frameToDecisionMs });
          }
          await new Promise((r) => setTimeout(r, 5));
        }
        return out;
      }, benchFrames);
      const stat = (v) => {
        const s = v.filter((x) => x !== null).sort((a, b) => a - b);
        if (s.length === 0) return null;
        return { median: +s[s.length >> 1].toFixed(1), p90: +s[Math.floor(0.9 * (s.length - 1))].toFixed(1), worst: +s[s.length - 1].toFixed(1), frames: s.length };
      };
      figures[model] = {
        model_ms: stat(samples.map((s) => s.model)),
        frame_to_decision_ms: stat(samples.map((s) => s.decided)),
        frame_to_target_sent_ms: stat(samples.map((s) => s.sent)),
      };
      await browser.close();
    }
    console.log(JSON.stringify(figures, null, 1));
  } else {
    // 1. A fist gliding across the camera drives the reference.
    const fist = await launch(sweep);
    browsers.push(fist);
    const driving = await handPage(fist, url);
    const seen = await watch(driving.page, 13000);
    const found = seen.filter((s) => s.hand?.found);
    assert.ok(found.length > 0.8 * seen.length, `the hand was found in ${found.length} of ${seen.length} samples`);
    const gripping = seen.filter((s) => s.hand?.engaged);
    assert.ok(gripping.length > 0.4 * seen.length, `gripping in ${gripping.length} of ${seen.length}`);
    // Opened (or lost) after gripping: the reference stays where the grip left it until the next
    // grip.
    let released = 0;
    for (let i = 1; i < seen.length; i++) {
      if (!(seen[i - 1].hand?.engaged && !seen[i].hand?.engaged)) continue;
      let j = i;
      while (j + 1 < seen.length && !seen[j + 1].hand?.engaged) j++;
      // From the next sample on (the last target may have been on its way), p_d holds still.
      const open = seen.slice(i + 1, j + 1);
      for (const s of open) {
        assert.ok(Math.hypot(...s.p_d.map((v, k) => v - open[0].p_d[k])) < 1e-9, `released, the reference moved: ${s.p_d} vs ${open[0].p_d}`);
      }
      released += open.length >= 2 ? 1 : 0;
    }
    assert.ok(released > 0, "the hand was opened after gripping, and the reference froze");
    assert.ok(seen.some((s) => s.clutch === "open" && /hand open: the target is frozen/.test(s.state)), "the frozen state is on screen");
    assert.ok(seen.some((s) => s.clutch === "engaged" && /gripping: the target follows your hand/.test(s.state)), "the clutch state is on screen");
    // Screen right (the view's default camera): the hand to the operator's right is the raw
    // image's left (x falls), and it must move p_d along the view's right.
    const axes = await driving.page.evaluate(() => window.consoleState.view.screenAxes());
    const along = (p) => p[0] * axes.right[0] + p[1] * axes.right[1];
    let agree = 0;
    let disagree = 0;
    // Consecutive samples of one grip (a new grip anchors anew).
    for (let i = 1; i < seen.length; i++) {
      const [a, b] = [seen[i - 1].hand, seen[i].hand];
      if (!a?.target || !b?.target) continue;
      const dx = b.palm[0] - a.palm[0];
      const dr = along(b.target) - along(a.target);
      if (Math.abs(dx) < 0.005) continue;
      if (Math.sign(dr) === -Math.sign(dx)) agree++;
      else disagree++;
    }
    assert.ok(agree >= 5 && disagree === 0, `the target moved with the hand ${agree} times, against it ${disagree}`);
    // The server's reference reaches each target the hand sends within 300 ms (six samples): it
    // is limited to its speed, and the lanes step once a tick.
    const late = [];
    for (let i = 0; i < seen.length; i++) {
      const target = seen[i].hand?.target;
      if (!target) continue;
      const next = seen.slice(i, i + 7).filter((s) => s.p_d);
      late.push(Math.min(...next.map((s) => Math.hypot(...s.p_d.map((v, k) => v - target[k])))));
    }
    late.sort((a, b) => a - b);
    const gap = late[late.length >> 1];
    assert.ok(late.length > 10 && gap < 0.005, `the streamed reference came within ${(gap * 1000).toFixed(1)} mm of the hand's target (median over ${late.length})`);
    const rights = seen.filter((s) => s.p_d).map((s) => along(s.p_d));
    const span = Math.max(...rights) - Math.min(...rights);
    assert.ok(span > 0.05, `the reference moved ${(span * 100).toFixed(1)} cm across`);
    assert.deepEqual(driving.foreign, [], "everything is served by the console");
    assert.deepEqual(driving.errors, [], "no page errors");
    await driving.page.screenshot({ path: process.argv[2] && !process.argv[2].startsWith("--") ? process.argv[2] : join(tmpdir(), "hand-e2e.png") });
    await fist.close();

    // 2. An open palm (the real clip) is found, and the reference stays where it is.
    const open = await launch(join(fixtures, "open_palm_clip.mjpeg"));
    browsers.push(open);
    const resting = await handPage(open, url);
    const still = await watch(resting.page, 3000);
    const inView = still.filter((s) => s.hand?.found);
    assert.ok(inView.length > 0.8 * still.length, `the open hand was found in ${inView.length} of ${still.length}`);
    assert.ok(inView.every((s) => !s.hand.engaged), "an open hand does not grip");
    assert.ok(still.some((s) => s.clutch === "open" && /hand open: the target is frozen/.test(s.state)), "the frozen state is on screen");
    const first = inView[0].p_d;
    for (const s of inView) assert.ok(Math.hypot(...s.p_d.map((v, i) => v - first[i])) < 1e-9, `the reference moved under an open hand: ${s.p_d} vs ${first}`);
    // On a phone-sized screen the clutch state is on screen in the controls drawer.
    await resting.page.setViewportSize({ width: 390, height: 844 });
    await resting.page.click("#toggle-controls");
    await resting.page.locator("#hand-state").scrollIntoViewIfNeeded();
    assert.ok(await resting.page.locator("#hand-state").isVisible(), "the clutch state is visible at 390×844");
    assert.match(await resting.page.textContent("#hand-state"), /hand open: the target is frozen|no hand in view/);
    await resting.page.screenshot({ path: join(tmpdir(), "hand-e2e-390.png") });
    await open.close();

    // 3. No camera to be had (the browser refuses it): the error is on screen, and still 2 s later.
    const refusing = await plain.newPage({ viewport: { width: 1600, height: 1000 } });
    await refusing.goto(url);
    await refusing.waitForSelector("#connection.ok", { timeout: 10000 });
    await refusing.click("#hand-start");
    await refusing.waitForFunction(() => /Hand tracking could not start: /.test(document.querySelector("#messages")?.textContent ?? ""), null, { timeout: 10000 });
    await refusing.waitForTimeout(2000);
    assert.match(await refusing.textContent("#messages"), /Hand tracking could not start: /, "the refusal stays on screen");
    assert.match(await refusing.textContent("#hand-state"), /Hand tracking could not start: /);
    const refusal = (await refusing.textContent("#hand-state")).trim();
    console.log(
      `hand e2e ok: a gripping hand found in ${found.length}/${seen.length} samples moved p_d ${(span * 100).toFixed(1)} cm with it, opened ${released} time(s) froze it (target with the hand in ${agree} moves, against it in ${disagree}; the streamed p_d within ${(gap * 1000).toFixed(1)} mm of its target 300 ms on, median); an open palm found in ${inView.length}/${still.length} left it still, its state visible at 390×844; no camera: "${refusal}" on screen 2 s later; nothing fetched from outside the console`,
    );
  }
} finally {
  for (const b of browsers) await b.close().catch(() => {});
  server.kill();
}
