// End-to-end test of the webcam hand teleop (issue 22) in a real browser: Debian's Chromium with
// its fake camera fed real photos and a real clip of a hand (`e2e/fixtures/hands/`), MediaPipe
// Hand Landmarker (tasks-vision) served by the console itself (on the CPU: headless Chromium has no GPU). It checks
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
// - the served Hand Landmarker bundles find on the fixture photos what the legacy package found;
// - the lane's stamps count the hand's way from the camera frame to the link (the model in it);
// - nothing of MediaPipe is fetched from anywhere but the console (every request is to it).
// With `--bench N`, it reports instead the model's time per frame and the time from a camera
// frame to the target sent and to the command on the link (the lane's stamps), median, p90 and
// worst over N frames, for the lite and the full model (on the gliding fist; HAND_BENCH_CLIP=FILE
// feeds another clip; HAND_BENCH_CONTROLLER the lane's controller, HAND_BENCH_RATE_HZ the loop's
// rate, HAND_BENCH_OUT=FILE writes the figures there, as `shared-control bench latency --hand`
// has it). The test itself checks that the hand's way to the link is stamped too.
//
//   SHARED_CONTROL_BIN=path/to/shared-control node e2e/hand.mjs [--bench N]

import { spawn } from "node:child_process";
import { strict as assert } from "node:assert";
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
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
  if (process.env.HAND_BENCH_CONTROLLER) await page.selectOption("#lane-0", process.env.HAND_BENCH_CONTROLLER);
  await page.selectOption("#lane-1", "");
  await page.check("#source-live");
  await page.click("#start");
  await page.waitForFunction(() => window.consoleState.snapshot().frame?.session.source.kind === "live", null, { timeout: 5000 });
  await page.selectOption("#hand-model", model);
  await page.click("#hand-start");
  await page.waitForFunction(() => (window.consoleState.snapshot().hand?.frames ?? 0) > 3, null, { timeout: 60000 });
  return { page, foreign, errors };
}

/// The samples of distinct tracker frames (a sample taken while the page was busy repeats one).
function distinctFrames(samples) {
  return samples.filter((s, i) => s.hand && (i === 0 || s.hand.frames !== samples[i - 1].hand?.frames));
}

/// The frame counters where runs of more than two frames without a hand begin: the tracker losing
/// the hand, not missing it for a frame as it jumps between two frames far apart (MediaPipe looks
/// for a lost hand anew from the next frame on) or as the clip cuts from one photo to the next.
function longLosses(frames) {
  const out = [];
  for (let i = 0; i < frames.length; i++) {
    if (frames[i].hand.found || (i > 0 && !frames[i - 1].hand.found)) continue;
    let j = i;
    while (j + 1 < frames.length && !frames[j + 1].hand.found) j++;
    if (j - i + 1 > 2) out.push(frames[i].hand.frames);
  }
  return out;
}

/// Samples of the hand and the streamed reference, every 50 ms for `ms`, and on until the tracker
/// has handled `frames` frames (for `ms` × 4 at most: software WebGL on a loaded machine handles a
/// few a second).
async function watch(page, ms, frames = 0) {
  return page.evaluate(
    async ({ ms, frames }) => {
      const out = [];
      const started = performance.now();
      const first = window.consoleState.snapshot().hand?.frames ?? 0;
      const more = () => {
        const elapsed = performance.now() - started;
        const handled = (window.consoleState.snapshot().hand?.frames ?? 0) - first;
        return elapsed < ms || (handled < frames && elapsed < 4 * ms);
      };
      while (more()) {
        const s = window.consoleState.snapshot();
        out.push({ t: performance.now(), hand: s.hand, p_d: s.frame?.p_d, latency: s.frame?.lanes?.[0]?.latency, state: document.querySelector("#hand-state")?.textContent, clutch: document.querySelector("#hand-state")?.dataset.clutch });
        await new Promise((r) => setTimeout(r, 50));
      }
      return out;
    },
    { ms, frames },
  );
}

const port = await freePort();
const url = `http://127.0.0.1:${port}`;
const rate = process.env.HAND_BENCH_RATE_HZ ? ["--rate-hz", process.env.HAND_BENCH_RATE_HZ] : [];
const server = spawn(binary, ["serve", "--addr", `127.0.0.1:${port}`, "--recordings", mkdtempSync(join(tmpdir(), "hand-e2e-")), ...rate], {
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
            const w = window.consoleState.snapshot().frame?.lanes?.[0]?.latency;
            const link = h.frameToTargetMs !== null && w?.input_to_server_ms != null ? w.input_to_server_ms + w.total_ms : null;
            out.push({ model: h.modelMs, sent: h.frameToTargetMs, decided: h.frameToDecisionMs, link });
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
        frame_to_link_ms: stat(samples.map((s) => s.link)),
      };
      await browser.close();
    }
    if (process.env.HAND_BENCH_OUT) writeFileSync(process.env.HAND_BENCH_OUT, JSON.stringify(figures));
    else console.log(JSON.stringify(figures, null, 1));
  } else {
    // 1. A fist gliding across the camera drives the reference.
    const fist = await launch(sweep);
    browsers.push(fist);
    const driving = await handPage(fist, url);
    const seen = await watch(driving.page, 13000, 40);
    // Found in the frames the tracker handled, lost for a frame at most (two at the clip's cuts):
    // a share of frames found would depend on how many frames a second the page handles (a few,
    // with software WebGL on a loaded machine, the fist moving far between two).
    const frames = distinctFrames(seen);
    const found = frames.filter((s) => s.hand.found);
    const lost = longLosses(frames);
    assert.ok(found.length >= 10 && found.length > frames.length / 2 && lost.length === 0, `the hand was found in ${found.length} of ${frames.length} frames, lost for more than two from frame(s) ${lost} (frames: ${frames.map((s) => (s.hand.engaged ? "G" : s.hand.found ? "o" : "_")).join("")}, G gripping, o open, _ none)`);
    const gripping = frames.filter((s) => s.hand.engaged);
    assert.ok(gripping.length > 0.4 * frames.length, `gripping in ${gripping.length} of ${frames.length} frames`);
    // Opened (or lost) after gripping: the reference stays where the grip left it until the next
    // grip.
    let released = 0;
    for (let i = 1; i < seen.length; i++) {
      if (!(seen[i - 1].hand?.engaged && !seen[i].hand?.engaged)) continue;
      // Up to the next grip, even one begun in a frame the sampler missed.
      let j = i;
      while (j + 1 < seen.length && !seen[j + 1].hand?.engaged && seen[j + 1].hand?.grips === seen[i].hand.grips) j++;
      // From 500 ms on (the last target may have been on its way, the page busy with the
      // model), p_d holds still.
      const open = seen.slice(i, j + 1).filter((s) => s.t >= seen[i].t + 500);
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
    // Frames of one grip (a new grip anchors anew, maybe in a frame the sampler missed).
    for (let i = 1; i < frames.length; i++) {
      const [a, b] = [frames[i - 1].hand, frames[i].hand];
      if (!a.target || !b.target || a.grips !== b.grips) continue;
      const dx = b.palm[0] - a.palm[0];
      const dr = along(b.target) - along(a.target);
      if (Math.abs(dx) < 0.005) continue;
      if (Math.sign(dr) === -Math.sign(dx)) agree++;
      else disagree++;
    }
    assert.ok(agree >= 5 && disagree === 0, `the target moved with the hand ${agree} times, against it ${disagree}`);
    // The server's reference reaches each target the hand sends within the next six samples or
    // 500 ms, whichever is longer: it is limited to its speed, and the page, busy with the model,
    // takes the frames in late.
    const late = [];
    for (let i = 0; i < seen.length; i++) {
      const target = seen[i].hand?.target;
      if (!target) continue;
      const next = seen.filter((s, j) => s.p_d && j >= i && (j <= i + 6 || s.t <= seen[i].t + 500));
      late.push(Math.min(...next.map((s) => Math.hypot(...s.p_d.map((v, k) => v - target[k])))));
    }
    late.sort((a, b) => a - b);
    const gap = late[late.length >> 1];
    assert.ok(late.length > 10 && gap < 0.005, `the streamed reference came within ${(gap * 1000).toFixed(1)} mm of the hand's target (median over ${late.length})`);
    // The hand's targets carry their camera frame's time: the lane's way from the camera to the
    // link counts the model's time on the frame.
    const cameraToLink = seen
      .filter((s) => s.hand?.engaged && s.latency?.input_to_server_ms != null)
      .map((s) => s.latency.input_to_server_ms + s.latency.total_ms)
      .sort((a, b) => a - b);
    const modelMs = frames.map((s) => s.hand.modelMs).sort((a, b) => a - b);
    const [cameraToLinkMs, modelMedianMs] = [cameraToLink[cameraToLink.length >> 1], modelMs[modelMs.length >> 1]];
    assert.ok(cameraToLink.length > 5 && cameraToLinkMs >= 0.5 * modelMedianMs, `camera → link ${cameraToLinkMs} ms (median of ${cameraToLink.length}), the model ${modelMedianMs} ms a frame`);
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

    // 4. The served model bundles (made from the legacy package's models, metadata added) find on
    // the fixture photos what the legacy package found there (expected.json): the same number of
    // hands, every landmark within 5 % of the image's size.
    const expected = JSON.parse(readFileSync(join(fixtures, "expected.json"), "utf8")).images;
    const photos = Object.keys(expected).filter((name) => existsSync(join(fixtures, name)));
    const detected = await refusing.evaluate(
      async ({ photos }) => {
        const vendor = "/vendor/mediapipe-tasks-vision/";
        const { HandLandmarker } = await import(`${vendor}vision_bundle.mjs`);
        const landmarker = await HandLandmarker.createFromOptions(
          { wasmLoaderPath: `${vendor}wasm/vision_wasm_internal.js`, wasmBinaryPath: `${vendor}wasm/vision_wasm_internal.wasm` },
          { baseOptions: { modelAssetPath: `${vendor}hand_landmarker_full.task`, delegate: "CPU" }, runningMode: "IMAGE", numHands: 2 },
        );
        const out = {};
        for (const [name, src] of photos) {
          const image = new Image();
          image.src = src;
          await image.decode();
          out[name] = landmarker.detect(image).landmarks.map((hand) => hand.map((l) => [l.x, l.y]));
        }
        landmarker.close();
        return out;
      },
      { photos: photos.map((name) => [name, `data:image/jpeg;base64,${readFileSync(join(fixtures, name)).toString("base64")}`]) },
    );
    let worstLandmark = 0;
    for (const name of photos) {
      const legacy = expected[name].landmarks;
      assert.equal(detected[name].length, legacy.length, `${name}: ${detected[name].length} hand(s) found, the legacy package ${legacy.length}`);
      for (const hand of detected[name]) {
        // The legacy hand with the nearest wrist.
        const twin = legacy.reduce((a, b) => (Math.hypot(b[0][0] - hand[0][0], b[0][1] - hand[0][1]) < Math.hypot(a[0][0] - hand[0][0], a[0][1] - hand[0][1]) ? b : a));
        const off = Math.max(...hand.map((p, k) => Math.hypot(p[0] - twin[k][0], p[1] - twin[k][1])));
        worstLandmark = Math.max(worstLandmark, off);
        assert.ok(off < 0.05, `${name}: a landmark ${(off * 100).toFixed(1)} % of the image from the legacy package's`);
      }
    }
    console.log(
      `hand e2e ok: a gripping hand found in ${found.length}/${frames.length} frames (lost for two at most) moved p_d ${(span * 100).toFixed(1)} cm with it, opened ${released} time(s) froze it (target with the hand in ${agree} moves, against it in ${disagree}; the streamed p_d within ${(gap * 1000).toFixed(1)} mm of its target six samples or 500 ms on, median; camera → link ${cameraToLinkMs.toFixed(0)} ms median, the model ${modelMedianMs.toFixed(0)} ms); an open palm found in ${inView.length}/${still.length} left it still, its state visible at 390×844; no camera: "${refusal}" on screen 2 s later; the served models on ${photos.length} photos within ${(worstLandmark * 100).toFixed(1)} % of the legacy landmarks; nothing fetched from outside the console`,
    );
  }
} finally {
  for (const b of browsers) await b.close().catch(() => {});
  server.kill();
}
