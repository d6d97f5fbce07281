// End-to-end test of the console in a real browser (Debian's Chromium, driven by
// playwright-core): starts `shared-control serve` on a free port and loads the page. It checks
// what the user sees, not that elements exist:
// - no arm moves when a page merely opens;
// - in a DRL-vs-MPC session on a built-in trace, every lane's drawn tool0 is at the tick's p_e
//   (within 1 mm), the drawn reference at p_d, and the table and boxes as in the scene; both arms
//   move and the plots update;
// - the shield is switched per lane: `direct` shielded beside `direct` raw, the spheres the
//   shield acts on are drawn where the server says they are, and only the first lane says +shield;
// - a hybrid on a set 3 trace hands over to the MPC, and the page shows it in charge and the state
//   out of distribution;
// - the recording is listed with its download link and viewer commands;
// - a malformed trace's error is shown inline and in the message log;
// - a scene change is drawn by every page (a second tab too) and said;
// - live teleop: one key press moves the reference by one small step from where it was, and no
//   arm lunges;
// - the E-STOP holds the arms, a refused Play is still on screen 2 s later, and at 390×844 the
//   E-STOP is in the viewport and clicking it stops the session;
// - a failed recording is shown on screen;
// - with an operator token, only the page holding it drives, and the viewer sees who does.
// Screenshots at 1600×1000, 1280×720 and 390×844 are saved next to the first one.
//
//   SHARED_CONTROL_BIN=path/to/shared-control node e2e/console.mjs [screenshot.png]

import { spawn } from "node:child_process";
import { strict as assert } from "node:assert";
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";
import { freePort, waitForServer } from "./serve.mjs";

/// A scene change restarts the session (its lanes, its recording) before the page draws it.
const SCENE_RESTART_MS = 5000;

/// Pixels of `colour` (#rrggbb) in the canvas of the plot titled `title…`: what a user sees of a
/// series' line there (the legend is HTML, not on the canvas).
async function linePixels(page, title, colour) {
  return page.evaluate(
    ([title, colour]) => {
      const plot = [...document.querySelectorAll(".plot")].find((p) => p.querySelector(".u-title")?.textContent.startsWith(title));
      const canvas = plot?.querySelector("canvas");
      if (!canvas) return -1;
      const { data } = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
      const [r, g, b] = [1, 3, 5].map((k) => parseInt(colour.slice(k, k + 2), 16));
      let n = 0;
      for (let k = 0; k < data.length; k += 4) {
        if (data[k + 3] > 128 && Math.abs(data[k] - r) < 40 && Math.abs(data[k + 1] - g) < 40 && Math.abs(data[k + 2] - b) < 40) n++;
      }
      return n;
    },
    [title, colour],
  );
}

const binary = process.env.SHARED_CONTROL_BIN ?? "../target/release/shared-control";
const screenshot = process.argv[2] ?? "console-e2e.png";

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
  // The UR5's meshes: every request for one must be answered (no 404, no fallback).
  const meshResponses = [];
  page.on("response", (r) => {
    if (r.url().includes("/urdf/meshes/")) meshResponses.push([r.url(), r.status(), r.headers()["content-type"]]);
  });
  await page.goto(url);
  await page.waitForSelector("#connection.ok", { timeout: 10000 });
  const model = await (await fetch(`${url}/api/model`)).json();
  const scene = await (await fetch(`${url}/api/scene`)).json();

  // A page that merely opens moves no arm: the default live session holds its arm at home.
  await page.waitForFunction(() => window.consoleState?.snapshot()?.frame, null, { timeout: 5000 });
  await page.waitForTimeout(1500);
  const opened = await page.evaluate(() => window.consoleState.snapshot());
  assert.equal(opened.session.source.kind, "live");
  for (const lane of opened.frame.lanes) {
    assert.ok(lane.held, "an arm is held while nobody holds the dead-man");
    const off = Math.max(...lane.q.map((v, i) => Math.abs(v - model.home[i])));
    assert.ok(off < 1e-6, `an arm moved ${off} rad when the page opened`);
  }
  // On loopback without a token, nobody driving: the page says it may drive (it does, below).
  await page.waitForFunction(() => /may drive \(no token needed\)|operator/.test(document.querySelector("#role")?.textContent ?? ""), null, { timeout: 5000 });
  // Every arm is drawn with the UR5's seven meshes, each fetched once and served by the binary.
  await page.waitForFunction(() => window.consoleState.snapshot().drawn.meshes.every((n) => n === 7), null, { timeout: 15000 });
  const meshed = await page.evaluate(() => ({ drawn: window.consoleState.snapshot().drawn, errors: window.consoleState.meshErrors() }));
  assert.deepEqual(meshed.errors, [], "no mesh failed to load");
  assert.equal(meshed.drawn.primitives, false, "the arms are drawn as meshes, not primitives");
  assert.equal(meshResponses.length, 7, `each mesh fetched once: ${JSON.stringify(meshResponses)}`);
  for (const [u, status, type] of meshResponses) assert.ok(status === 200 && type === "model/gltf-binary", `${u}: ${status} ${type}`);
  // The primitives (the collision geometry) are a toggle away.
  await page.check("#show-primitives");
  assert.equal(await page.evaluate(() => window.consoleState.snapshot().drawn.primitives), true);
  await page.uncheck("#show-primitives");
  // Every arm is drawn in its controller's colour, the one the recordings, the meshcat mirror
  // and the figures use; the lane's swatch in the form shows it too.
  const controllers = await (await fetch(`${url}/api/controllers`)).json();
  const colourOf = Object.fromEntries(controllers.map((c) => [c.name, c.colour]));
  assert.deepEqual(opened.drawn.colours, opened.session.lane_colours, "arms drawn in the lanes' colours");
  opened.session.lanes.forEach((lane, i) => {
    if (opened.session.lanes.indexOf(lane) === i) assert.equal(opened.session.lane_colours[i], colourOf[lane], `lane ${i + 1} (${lane})`);
  });
  const swatch = await page.evaluate(() => getComputedStyle(document.querySelector("#lane-0").parentElement.querySelector(".swatch")).backgroundColor);
  const [r, g, b] = [1, 3, 5].map((k) => parseInt(colourOf.drl.slice(k, k + 2), 16));
  assert.equal(swatch, `rgb(${r}, ${g}, ${b})`, "lane 1's swatch shows DRL's colour");
  // The form shows the running session.
  assert.ok(await page.isChecked("#source-live"), "the form shows the running live session");
  assert.equal(await page.inputValue("#lane-0"), "drl");
  assert.equal(await page.inputValue("#lane-1"), "");

  // The shield's default is the server's, stated under the lanes: on for live teleop, off for
  // a trace (as REST and the CLI play it); choosing the reference resets the boxes to it.
  const modelBody = await (await fetch(`${url}/api/model`)).json();
  assert.deepEqual(modelBody.shield_default, { live: true, trace: false, fixed: false });
  assert.match(await page.textContent("#shield-note"), /on for live teleop, off for traces/);
  assert.ok(await page.isChecked("#lane-0-shield"), "a live session's lanes are shielded by default");
  await page.check("#source-trace");
  assert.ok(!(await page.isChecked("#lane-0-shield")), "a trace's lanes run raw by default");
  await page.check("#lane-0-shield");
  await page.check("#source-live");
  assert.ok(await page.isChecked("#lane-1-shield"), "back to live: the default again");

  // DRL and MPC side by side on set1 #0.
  await page.selectOption("#lane-0", "drl");
  await page.selectOption("#lane-1", "mpc");
  await page.check("#source-trace");
  await page.uncheck("#lane-0-shield");
  await page.uncheck("#lane-1-shield");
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
  assert.ok(before.frame.lanes.every((l) => !l.shielded), "with the shield unticked the lanes play the controllers as they are");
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
  // The summary's rows keep their elements from tick to tick (only their values change): a click
  // on *solo* lands on the button it was aimed at, and hides the other lane; *show* brings it back.
  await page.evaluate(() => {
    document.querySelector("#solo-0").dataset.aimed = "yes";
  });
  await page.waitForTimeout(500);
  assert.equal(await page.getAttribute("#solo-0", "data-aimed"), "yes", "the solo button is the same element ten ticks later");
  await page.click("#solo-0", { timeout: 2000 });
  assert.equal(await page.isChecked('[data-show="1"]'), false, "solo hid lane 2");
  await page.click('[data-show="1"]', { timeout: 2000 });
  assert.equal(await page.isChecked('[data-show="1"]'), true, "show brought lane 2 back");
  assert.ok((await page.locator(".plot canvas").count()) >= 9, "shared and per-lane plots");
  // A series without a value at a tick (the MPC lane has no out-of-distribution score) leaves a
  // gap; the other lanes' lines are drawn beside it.
  const oodPixels = await linePixels(page, "Out-of-distribution score", after.session.lane_colours[0]);
  assert.ok(oodPixels > 20, `the DRL lane's score is drawn beside an MPC lane (${oodPixels} pixels of its colour)`);
  const thresholdPixels = await linePixels(page, "Out-of-distribution score", "#c92a2a");
  assert.ok(thresholdPixels > 20, `the out-of-distribution plot draws its threshold (${thresholdPixels} pixels)`);
  // What is drawn is where the loop says: every tool0 at its p_e, the marker at p_d, the scene.
  let worstDrawn = 0;
  const close = (a, b, what, tolerance = 0.001) => {
    const d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    worstDrawn = Math.max(worstDrawn, d);
    assert.ok(d <= tolerance, `${what}: drawn ${JSON.stringify(a)}, streamed ${JSON.stringify(b)} (${(d * 1000).toFixed(2)} mm apart)`);
  };
  for (let i = 0; i < 3; i++) {
    const s = await page.evaluate(() => window.consoleState.snapshot());
    s.frame.lanes.forEach((l, lane) => close(s.drawn.tools[lane], l.p_e, `lane ${lane} tool0`));
    close(s.drawn.reference, s.frame.p_d, "reference p_d");
    assert.ok(Math.abs(s.drawn.table - scene.table.height) < 1e-9, `the drawn table top ${s.drawn.table} is the scene's`);
    assert.deepEqual(
      s.drawn.boxes.map((b) => ({ name: b.name, center: b.center, size: b.size })),
      scene.box.map((b) => ({ name: b.name, center: b.center, size: b.size })),
      "the drawn boxes are the scene's",
    );
    await page.waitForTimeout(300);
  }
  // The plots run on session time, not ticks since the start.
  const plotTime = await page.evaluate(() => {
    const s = window.consoleState.snapshot();
    return { ref_t: s.frame.session.ref_t };
  });
  assert.ok(plotTime.ref_t > 2, "session time advances");

  // The session's recording is listed, with its download link and the command that opens it.
  const recording = after.frame.session.recording;
  assert.match(recording, /^session-\d{8}-\d{6}-\d+\.rrd$/);
  const item = page.locator(`#recordings li[data-name="${recording}"]`);
  await item.waitFor({ timeout: 5000 });
  assert.equal(await item.locator("a").getAttribute("href"), `/api/recordings/${recording}`);
  assert.equal(await item.locator("code.on-server").textContent(), `rerun ${join(recordings, recording)}`);
  assert.equal(await item.locator("code.downloaded").textContent(), `rerun ${recording}`);
  assert.match(await page.textContent("#session-line"), new RegExp(`recording ${recording}`));

  // Two lanes of one controller, raw, on one trace stand in one place tick by tick: the second is
  // drawn as a wireframe over the first, and each carries its name tag, stacked, in the view.
  // (`direct`: two MPC lanes at 500 Hz beside a software-rendering browser on two cores fall
  // behind their ticks by turns, and part.)
  await page.selectOption("#lane-0", "direct");
  await page.selectOption("#lane-1", "direct");
  await page.uncheck("#lane-0-shield");
  await page.uncheck("#lane-1-shield");
  await page.selectOption("#trace", "set1:0");
  await page.click("#start");
  const twins = await page.waitForFunction(
    () => {
      const s = window.consoleState?.snapshot();
      const l = s?.frame?.lanes;
      return l?.length === 2 && l[0].controller === "direct" && l[1].controller === "direct" && s.frame.session.state === "playing" && s.frame.session.ref_t > 0.5 ? s : null;
    },
    null,
    { timeout: 20000 },
  );
  const twinState = await twins.jsonValue();
  assert.deepEqual(twinState.frame.lanes[0].q, twinState.frame.lanes[1].q, "two raw direct lanes move alike");
  assert.deepEqual(twinState.drawn.overlaid, [false, true], "the second of two identical arms is drawn over the first");
  const canvasBox = await page.locator("#viewport canvas").boundingBox();
  twinState.drawn.tags.forEach((t, i) => {
    assert.ok(t && t[0] > canvasBox.x && t[0] < canvasBox.x + canvasBox.width && t[1] > canvasBox.y && t[1] < canvasBox.y + canvasBox.height, `lane ${i + 1}'s name tag in the view: ${JSON.stringify(t)}`);
  });
  assert.ok(Math.abs(twinState.drawn.tags[0][1] - twinState.drawn.tags[1][1]) > 10, `the two tags stacked, not on each other: ${JSON.stringify(twinState.drawn.tags)}`);

  // The shield per lane: `direct`, which ignores the box, shielded beside `direct` raw. The
  // spheres the shield holds back are drawn where the server says they are, on lane 1 only.
  await page.selectOption("#lane-0", "direct");
  await page.selectOption("#lane-1", "direct");
  await page.check("#lane-0-shield");
  await page.selectOption("#trace", "set1:0");
  await page.click("#start");
  const acting = await page.waitForFunction(
    () => {
      const s = window.consoleState?.snapshot();
      const l = s?.frame?.lanes;
      return l?.length === 2 && l[0].controller === "direct" && l[0].shield_spheres.length > 0 ? s : null;
    },
    null,
    { timeout: 20000 },
  );
  const shieldState = await acting.jsonValue();
  const [shieldedLane, rawLane] = shieldState.frame.lanes;
  assert.ok(shieldedLane.shielded && !rawLane.shielded, "the first lane shielded, the second raw");
  assert.ok(shieldedLane.intervention.modified > 0 && rawLane.intervention === null, "only the shielded lane has an intervention");
  assert.equal(shieldState.drawn.constraining[0].length, shieldedLane.shield_spheres.length, `every constraining sphere drawn: ${JSON.stringify(shieldedLane.intervention)} ${JSON.stringify(shieldedLane.shield_spheres)} ${JSON.stringify(shieldState.drawn.constraining)}`);
  shieldedLane.shield_spheres.forEach((sphere, i) =>
    close(shieldState.drawn.constraining[0][i], sphere.slice(0, 3), `constraining sphere ${i}`),
  );
  assert.equal(shieldState.drawn.constraining[1].length, 0, "no sphere drawn constraining the raw lane");
  // Each lane's status chip says what its arm does, tick by tick: the raw lane drives, the
  // shielded one goes to "held back by the shield" when the shield finds no safe motion towards
  // the reference (direct pushing into the box), and the chip says so while the frame does.
  const heldBack = await page.waitForFunction(
    () => {
      const l = window.consoleState?.snapshot()?.frame?.lanes;
      const chip = document.querySelector('[data-status="0"]');
      return l?.[0]?.intervention?.held_back && chip?.textContent === "held back by the shield"
        ? { chip: chip.textContent, raw: document.querySelector('[data-status="1"]')?.textContent }
        : null;
    },
    null,
    { timeout: 20000, polling: "raf" },
  );
  const chips = await heldBack.jsonValue();
  assert.equal(chips.raw, "driving", `the raw lane's chip while the shielded one is held back: ${JSON.stringify(chips)}`);
  assert.ok(await page.isVisible('[data-status="0"]'), "the held-back chip is on screen");
  // The raw lane has no shield figures: the shielded lane's correction is drawn all the same.
  await page.waitForTimeout(1000);
  const shieldPixels = await linePixels(page, "Shield intervention", shieldState.session.lane_colours[0]);
  assert.ok(shieldPixels > 20, `the shielded lane's correction is drawn beside a raw lane (${shieldPixels} pixels of its colour)`);
  const shieldSummary = await page.textContent("#summary");
  assert.match(shieldSummary, /1: direct \+shield/);
  assert.doesNotMatch(shieldSummary, /2: direct \+shield/);
  // A hybrid on a trace above the training range, in the paper's profile: its failure predictor
  // fires (the MPC would track far better there), the MPC takes over, and the summary says so on
  // screen; the out-of-distribution score, a second signal, is shown beside it.
  await page.selectOption("#profile", "paper");
  await page.selectOption("#lane-0", "hybrid");
  await page.selectOption("#lane-1", "drl");
  await page.selectOption("#trace", "set3:0");
  await page.click("#start");
  const handed = await page.waitForFunction(
    () => {
      const s = window.consoleState?.snapshot();
      const l = s?.frame?.lanes;
      return l?.length === 2 && l[0].controller === "hybrid" && l[0].watch?.in_charge === "mpc" && l[1].watch ? s : null;
    },
    null,
    { timeout: 20000 },
  );
  const handedState = await handed.jsonValue();
  const [hybridLane, drlLane] = handedState.frame.lanes;
  assert.equal(hybridLane.watch.failure_threshold, 1, `the hybrid's policy has a failure predictor: ${JSON.stringify(hybridLane.watch)}`);
  assert.ok(Number.isFinite(hybridLane.watch.failure_score), `the hybrid streams its failure score: ${JSON.stringify(hybridLane.watch)}`);
  assert.equal(drlLane.watch.in_charge, "policy", "a drl lane is always its policy's");
  await page.waitForFunction(() => document.querySelector('[data-in-charge="0"]')?.textContent === "MPC in charge", null, { timeout: 5000 });
  assert.ok(await page.isVisible('[data-in-charge="0"]'), "the hybrid's badge is on screen");
  // Who drives the hybrid, in the colour of the controller that drives: the MPC's green, the
  // DRL lane's badge never (it is always its policy's).
  const rgb = (hex) => `rgb(${parseInt(hex.slice(1, 3), 16)}, ${parseInt(hex.slice(3, 5), 16)}, ${parseInt(hex.slice(5, 7), 16)})`;
  const palette = Object.fromEntries((await (await fetch(`${url}/api/controllers`)).json()).map((c) => [c.name, c.colour]));
  assert.equal(
    await page.$eval('[data-in-charge="0"]', (e) => e.style.backgroundColor),
    rgb(palette.mpc),
    "the MPC-in-charge badge is in the MPC's colour",
  );
  await page.waitForSelector('[data-failure="0"]', { timeout: 10000 });
  assert.match(await page.textContent('[data-failure="0"]'), /failure predicted/, "the failure badge is on screen");
  const failurePixels = await linePixels(page, "Failure score", handedState.session.lane_colours[0]);
  assert.ok(failurePixels > 20, `the hybrid's failure score is drawn (${failurePixels} pixels of its colour)`);
  // Both lanes see the same state until the hand-over, so the later-drawn DRL line may cover the
  // hybrid's: either colour counts.
  const oodLines =
    (await linePixels(page, "Out-of-distribution score", handedState.session.lane_colours[0])) +
    (await linePixels(page, "Out-of-distribution score", handedState.session.lane_colours[1]));
  assert.ok(oodLines > 20, `the out-of-distribution score is drawn beside it, a second signal (${oodLines} pixels)`);
  assert.ok(
    (await page.locator(".plot .u-title").allTextContents()).some((t) => t.startsWith("Out-of-distribution score")),
    "the score is plotted",
  );
  assert.match(await page.textContent("#session-line"), /paper's cost/, "the session line says the paper's profile runs");
  // Back to DRL and MPC, both shielded (the page's default), in the operator's profile.
  await page.selectOption("#profile", "teleop");
  await page.selectOption("#lane-0", "drl");
  await page.selectOption("#lane-1", "mpc");
  await page.check("#lane-1-shield");

  // A malformed trace: the error appears inline, with the line.
  await page.setInputFiles("#upload", {
    name: "broken.csv",
    mimeType: "text/csv",
    buffer: Buffer.from("t,x,y,z\n0,0.4,0.1,0.3\n0.1,0.4,oops,0.3\n"),
  });
  await page.waitForSelector("#upload-message.error", { timeout: 5000 });
  const message = await page.textContent("#upload-message");
  // The error and the trace picker stay inside the panel, wrapped rather than cut at its edge.
  const inside = await page.evaluate(() => {
    const panel = document.querySelector("aside").getBoundingClientRect();
    return ["#upload-message", "#trace"].map((s) => {
      const r = document.querySelector(s).getBoundingClientRect();
      return { s, inside: r.left >= panel.left && r.right <= panel.right + 0.5, right: r.right, panel: panel.right };
    });
  });
  for (const i of inside) assert.ok(i.inside, `${i.s} runs past the panel's edge: ${JSON.stringify(i)}`);
  assert.match(message, /broken\.csv \(line 3, column 3\)/);
  assert.match(message, /oops/);
  assert.match(await page.textContent("#messages"), /Upload refused: broken\.csv \(line 3, column 3\)/);

  // A scene change is drawn by every page, a second tab too, and said.
  const second = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  second.on("pageerror", (e) => pageErrors.push(e.message));
  await second.goto(url);
  await second.waitForFunction(() => window.consoleState?.snapshot()?.frame, null, { timeout: 10000 });
  const moved = structuredClone(scene);
  moved.box[0].center = [moved.box[0].center[0], moved.box[0].center[1] - 0.1, moved.box[0].center[2]];
  const put = await page.evaluate(async (body) => {
    const headers = window.consoleState.headers({ "content-type": "application/json" });
    const r = await fetch("/api/scene", { method: "PUT", headers, body: JSON.stringify(body) });
    return r.status;
  }, moved);
  assert.equal(put, 200);
  for (const p of [page, second]) {
    await p.waitForFunction(
      (y) => Math.abs(window.consoleState.snapshot().drawn.boxes[0].center[1] - y) < 1e-9,
      moved.box[0].center[1],
      { timeout: SCENE_RESTART_MS },
    );
    await p.waitForFunction(
      () => /Scene changed \(1 boxes\): session \d+ restarted in it from home/.test(document.querySelector("#messages")?.textContent ?? ""),
      null,
      { timeout: SCENE_RESTART_MS },
    );
  }
  // The paper's policy was trained with the box where the scene file puts it: both lanes that
  // run it (the hybrid's too) say the scene is not theirs, on a badge and once in a message.
  await page.waitForFunction(() => document.querySelectorAll("#summary [data-scene-notice]").length === 2, null, { timeout: SCENE_RESTART_MS });
  assert.ok(await page.locator('#summary [data-scene-notice="1"]').isVisible(), "the untrained-scene badge is on screen");
  assert.match(
    await page.getAttribute('#summary [data-scene-notice="1"]', "title"),
    /box `[^`]+` is at \(0\.45, 0\.05, 0\.15\) m, it was trained with it at \(0\.45, 0\.15, 0\.15\) m/,
  );
  await page.waitForFunction(
    () => /Lane 2 \(drl\): not the scene its policy was trained in: box/.test(document.querySelector("#messages")?.textContent ?? ""),
    null,
    { timeout: SCENE_RESTART_MS },
  );
  // The scene edited in the page: a box added in the form and applied is drawn and said.
  await page.click("#scene-add");
  await page.click("#scene-apply");
  await page.waitForFunction(() => window.consoleState.snapshot().drawn.boxes.length === 2, null, { timeout: SCENE_RESTART_MS });
  await page.waitForFunction(() => /Scene changed \(2 boxes\)/.test(document.querySelector("#messages")?.textContent ?? ""), null, {
    timeout: SCENE_RESTART_MS,
  });
  const served = await (await fetch(`${url}/api/scene`)).json();
  assert.equal(served.box.length, 2, "the server runs the edited scene");
  assert.deepEqual((await page.evaluate(() => window.consoleState.snapshot().drawn.boxes)).map((b) => b.center), served.box.map((b) => b.center));
  await page.waitForFunction(() => window.consoleState.snapshot().plotted > 5, null, { timeout: 5000 });
  const restarted = await page.evaluate(() => window.consoleState.snapshot());
  restarted.frame.lanes.forEach((l, lane) => close(restarted.drawn.tools[lane], l.p_e, `lane ${lane} tool0 after the scene change`));
  // A box that moves is drawn where the stream has it at each tick, not where the scene file
  // put it.
  const crossing = structuredClone(served);
  crossing.box[1].velocity = [0, 0.1, 0];
  const putMoving = await page.evaluate(async (body) => {
    const headers = window.consoleState.headers({ "content-type": "application/json" });
    return (await fetch("/api/scene", { method: "PUT", headers, body: JSON.stringify(body) })).status;
  }, crossing);
  assert.equal(putMoving, 200);
  const start = crossing.box[1].center[1];
  await page.waitForFunction(
    (y) => (window.consoleState.snapshot().frame?.lanes[0]?.box_centers[1]?.[1] ?? y) > y + 0.02,
    start,
    { timeout: 5000 },
  );
  const movingState = await page.evaluate(() => window.consoleState.snapshot());
  movingState.frame.lanes[0].box_centers.forEach((c, i) => close(movingState.drawn.boxes[i].center, c, `moving scene: box ${i}`));
  assert.ok(movingState.drawn.boxes[1].center[1] > start + 0.02, "the moving box is drawn moved");
  // A box dragged during the session and let go: every page's scene editor shows where it is
  // now, and says the session goes on (issue 20).
  const placedAt = [crossing.box[0].center[0], crossing.box[0].center[1] - 0.05, crossing.box[0].center[2]];
  await page.evaluate(
    ([name, center]) => window.consoleState.send({ type: "move_box", name, center, done: true }),
    [crossing.box[0].name, placedAt],
  );
  for (const p of [page, second]) {
    await p.waitForFunction(
      (y) => Math.abs(Number(document.querySelector('#scene-boxes [aria-label="box 1 centre y"]')?.value) - y) < 1e-9,
      placedAt[1],
      { timeout: 2000 },
    );
    await p.waitForFunction(() => /Box “[^”]+” placed at .*: the session goes on/.test(document.querySelector("#messages")?.textContent ?? ""), null, {
      timeout: 2000,
    });
  }
  await second.close();
  // A drag that would sink the box into the table is refused on screen, with how far, and the
  // box stays where it was placed; the box gizmo offers no handle off the table's plane.
  const sunk = [placedAt[0], placedAt[1], placedAt[2] - 0.1];
  await page.evaluate(
    ([name, center]) => window.consoleState.send({ type: "move_box", name, center, done: true }),
    [crossing.box[0].name, sunk],
  );
  await page.waitForFunction(() => /Server: box `[^`]+`: its bottom would be \d+ mm inside the table top/.test(document.querySelector("#messages")?.textContent ?? ""), null, {
    timeout: 2000,
  });
  assert.ok(await page.locator("#messages li").first().isVisible(), "the refused drag is on screen");
  close(
    (await page.evaluate(() => window.consoleState.snapshot())).frame.lanes[0].box_centers[0],
    placedAt,
    "the box stays where it was placed",
  );
  assert.equal(
    (await page.evaluate(() => window.consoleState.snapshot())).drawn.boxHandles,
    "XY",
    "the box's drag handles are x, y and the plane between them",
  );

  // Live teleop: one key press moves the reference one small step from where it was.
  await page.check("#source-live");
  await page.click("#start");
  await page.waitForFunction(() => window.consoleState.snapshot().session?.source.kind === "live" && window.consoleState.snapshot().frame?.session.source.kind === "live", null, { timeout: 5000 });
  await page.waitForTimeout(500);
  const idle = await page.evaluate(() => window.consoleState.snapshot());
  // The lanes run under the shield, and the summary says so.
  assert.ok(idle.frame.lanes.every((l) => l.shielded), "live lanes run under the shield");
  assert.match(await page.textContent("#summary"), /1: drl \+shield/);
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press("ArrowUp");
  await page.waitForTimeout(800);
  const stepped = await page.evaluate(() => window.consoleState.snapshot());
  const step = Math.hypot(...stepped.frame.p_d.map((v, i) => v - idle.frame.p_d[i]));
  assert.ok(step > 0.008 && step < 0.012, `one key press moved the reference ${(step * 1000).toFixed(1)} mm (one 10 mm step)`);
  assert.ok(Math.abs(stepped.frame.p_d[2] - idle.frame.p_d[2]) < 1e-9, "an arrow key moves in the table plane");
  stepped.frame.lanes.forEach((l, lane) => {
    const travel = Math.hypot(...l.p_e.map((v, i) => v - idle.frame.lanes[lane].p_e[i]));
    assert.ok(travel < 0.03, `lane ${lane}'s tool travelled ${(travel * 1000).toFixed(0)} mm for one 10 mm step: no lunge`);
  });
  await page.waitForTimeout(1200);
  const settled = await page.evaluate(() => window.consoleState.snapshot());
  close(settled.drawn.reference, settled.frame.p_d, "the live reference drawn after the step");
  // The key's target's way to the arm, stage by stage, on screen with finite numbers.
  const way = await page.textContent('#readout [data-tool="0"]');
  const stages = [...(way.match(/target→link ([\d.]+) ms \(tick ([\d.]+), lane ([\d.]+), controller ([\d.]+), link ([\d.]+)\)/) ?? [])].slice(1).map(Number);
  assert.ok(stages.length === 5 && stages.every(Number.isFinite), `the latency strip reads: ${way}`);
  const toArm = Number(way.match(/link→arm ([\d.]+) ms/)?.[1]);
  assert.ok(Number.isFinite(toArm), `the latency strip reads from the link to the arm: ${way}`);
  // The page stamped the key's target: its way from the key press, the page and network included.
  const input = [...(way.match(/input→link ([\d.]+) ms \(input→server ([\d.]+)\)/) ?? [])].slice(1).map(Number);
  assert.ok(input.length === 2 && input.every(Number.isFinite) && input[0] >= stages[0] - 0.1, `the key's way from the page: ${way}`);
  // The strip in the summary draws the lane's streamed stamps: every stage's figure finite in its
  // title, the bar as long as the streamed total makes it (the log scale of latency_strip.ts),
  // split between the stages in proportion, the total written beside it.
  const strip = await page.evaluate(() => {
    const cell = document.querySelector('[data-latency="0"]');
    const w = window.consoleState.snapshot().frame.lanes[0].latency;
    return {
      title: cell.title,
      total: cell.querySelector(".latency-total").textContent,
      widths: Object.fromEntries([...cell.querySelectorAll("[data-stage]")].map((s) => [s.dataset.stage, s.getBoundingClientRect().width])),
      streamed: w,
    };
  });
  const stageFigures = [...strip.title.matchAll(/: ([\d.]+) ms/g)].map((m) => Number(m[1]));
  assert.ok(stageFigures.length === 6 && stageFigures.every(Number.isFinite), `every stage of the strip has a figure: ${strip.title}`);
  const w = strip.streamed;
  const sum = w.input_to_server_ms + w.target_to_tick_ms + w.tick_to_lane_ms + w.controller_ms + w.link_ms + w.link_to_arm_ms;
  const drawn = Object.values(strip.widths).reduce((a, v) => a + v, 0);
  const expected = (96 * Math.log1p(sum)) / Math.log1p(1000);
  assert.ok(Math.abs(drawn - expected) < 1, `the strip is ${drawn.toFixed(1)} px for ${sum.toFixed(2)} ms streamed (${expected.toFixed(1)} px expected)`);
  assert.ok(Math.abs(strip.widths.controller - (w.controller_ms / sum) * expected) < 0.6, `the controller's share drawn: ${JSON.stringify(strip.widths)} for ${JSON.stringify(w)}`);
  assert.equal(strip.total, `${sum.toFixed(1)} ms`, "the strip's total is the streamed one");

  // The dead-man held, then the tab hidden (another tab chosen, the phone locked): it lets go,
  // and the server sees no operator within the heartbeat's 0.5 s (and some slack).
  const holdBox = await page.locator("#hold").boundingBox();
  await page.mouse.move(holdBox.x + holdBox.width / 2, holdBox.y + holdBox.height / 2);
  await page.mouse.down();
  await page.waitForFunction(() => window.consoleState.snapshot().frame?.operator_active === true, null, { timeout: 2000 });
  await page.evaluate(() => {
    Object.defineProperty(document, "visibilityState", { value: "hidden", configurable: true });
    document.dispatchEvent(new Event("visibilitychange"));
  });
  await page.waitForFunction(() => window.consoleState.snapshot().frame?.operator_active === false, null, { timeout: 1500 });
  assert.ok(!(await page.locator("#hold").evaluate((b) => b.classList.contains("held"))), "a hidden tab lets the dead-man go");
  await page.evaluate(() => {
    delete document.visibilityState;
    document.dispatchEvent(new Event("visibilitychange"));
  });
  await page.mouse.up();

  // Dragging the target's gizmo 30 cm in free space: an `mpc` lane (the operator's profile, the
  // live default) brings its drawn tool within 2 cm of it within 2 s, while the drag holds.
  const formLanes = [await page.inputValue("#lane-0"), await page.inputValue("#lane-1")];
  await page.selectOption("#lane-0", "mpc");
  await page.selectOption("#lane-1", "");
  await page.click("#start");
  await page.waitForFunction(
    () => {
      const s = window.consoleState.snapshot();
      return s.frame?.session.source.kind === "live" && s.frame.lanes.length === 1 && s.frame.lanes[0].controller === "mpc";
    },
    null,
    { timeout: 5000 },
  );
  await page.waitForTimeout(500);
  const grab = await page.evaluate(() => window.consoleState.snapshot());
  assert.equal(grab.session.profile, "teleop", "a live session runs the operator's profile");
  const [gx, gy] = grab.drawn.referenceOnPage;
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  // Up and to the side of the home pose, away from the box and the table: free space.
  let dragged = 0;
  for (let i = 1; i <= 400 && dragged < 0.3; i++) {
    await page.mouse.move(gx - 2 * i, gy - 2 * i);
    const drawn = await page.evaluate(() => window.consoleState.snapshot().drawn.reference);
    dragged = Math.hypot(...drawn.map((v, k) => v - grab.drawn.reference[k]));
  }
  assert.ok(dragged >= 0.3, `the gizmo dragged the target ${(dragged * 100).toFixed(1)} cm`);
  const dropped = await page.evaluate(() => performance.now());
  const caught = await page.waitForFunction(
    () => {
      const s = window.consoleState.snapshot();
      const tool = s.drawn.tools[0];
      const gap = Math.hypot(...tool.map((v, k) => v - s.drawn.reference[k]));
      return gap <= 0.02 ? { gap, at: performance.now() } : null;
    },
    null,
    { timeout: 2000, polling: 20 },
  );
  const reached = await caught.jsonValue();
  await page.mouse.up();
  const followMs = reached.at - dropped;
  await page.selectOption("#lane-0", formLanes[0]);
  await page.selectOption("#lane-1", formLanes[1]);

  // Back to a trace for the E-STOP.
  await page.check("#source-trace");
  await page.click("#start");
  await page.waitForFunction(() => window.consoleState.snapshot().frame?.session.source.kind === "trace" && window.consoleState.snapshot().plotted > 5, null, { timeout: 5000 });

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

  // A refused action is still on screen 2 s later: Play after the E-STOP.
  await page.click("#play");
  await page.waitForTimeout(2000);
  assert.match(await page.textContent("#messages"), /Play refused: .*start a new session/);
  assert.ok(await page.locator("#messages li").first().isVisible(), "the refusal is visible");

  // On a desktop and on a phone, the E-STOP button and the stopped state are on screen.
  const armPointsSeen = [];
  for (const viewport of [{ width: 1600, height: 1000 }, { width: 1280, height: 720 }, { width: 390, height: 844 }]) {
    await page.setViewportSize(viewport);
    await page.evaluate(() => window.scrollTo(0, 0));
    const button = await page.locator("#estop").boundingBox();
    assert.ok(
      button && button.x >= 0 && button.y >= 0 && button.x + button.width <= viewport.width && button.y + button.height <= viewport.height,
      `E-STOP button inside the ${viewport.width}×${viewport.height} viewport: ${JSON.stringify(button)}`,
    );
    assert.ok(await page.locator("#session-line").isVisible(), `session line visible at ${viewport.width}×${viewport.height}`);
    assert.match(await page.textContent("#session-line"), /stopped \(E-STOP\)/);
    // The dead-man is on screen beside the E-STOP and nothing covers it; the latched E-STOP's red
    // banner is on screen, naming the reset, and the E-STOP button says it is latched.
    for (const selector of ["#hold", "#estop-banner"]) {
      const uncovered = await page.$eval(selector, (e) => {
        const r = e.getBoundingClientRect();
        const inside = r.width > 0 && r.left >= 0 && r.top >= 0 && r.right <= innerWidth && r.bottom <= innerHeight;
        const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
        return inside && (hit === e || e.contains(hit));
      });
      assert.ok(uncovered, `${selector} on screen and uncovered at ${viewport.width}×${viewport.height}`);
    }
    // The newest message (the refused Play) is on screen at the page's top, beside the summary
    // and over no plot on a desktop, floating beside the dead-man (not over it) on a phone.
    const toast = await page.$eval("#messages li", (li) => {
      const r = li.getBoundingClientRect();
      const overlaps = (o) => r.left < o.right && o.left < r.right && r.top < o.bottom && o.top < r.bottom;
      const under = innerWidth > 700 ? "#plots .plot, #hold, #viewport" : "#hold";
      const covered = [...document.querySelectorAll(under)].filter((e) => overlaps(e.getBoundingClientRect()));
      return {
        inside: r.width > 0 && r.top >= 0 && r.bottom <= innerHeight && r.left >= 0 && r.right <= innerWidth,
        covers: covered.map((e) => e.id || e.className),
      };
    });
    assert.ok(toast.inside, `the newest message is off screen at ${viewport.width}×${viewport.height}`);
    assert.deepEqual(toast.covers, [], `the newest message covers something at ${viewport.width}×${viewport.height}`);
    assert.match(await page.textContent("#estop-banner"), /E-STOP latched.*Start session.*reset/);
    assert.equal(await page.textContent("#estop"), "E-STOP latched");
    const view = await page.locator("#viewport").boundingBox();
    assert.ok(view && view.width >= Math.min(300, viewport.width - 20), `the 3D view is ${view?.width} px wide at ${viewport.width}`);
    // Nothing covers the arms: every point drawn on an arm (its link frames and sphere-cover
    // centres) is the 3D view's own pixel, not a panel's; on a desktop the whole arm is in view.
    await page.waitForTimeout(300);
    const sight = await page.evaluate(() => {
      const canvas = document.querySelector("#viewport canvas");
      const r = canvas.getBoundingClientRect();
      const seen = { inside: 0, outside: 0, covered: [] };
      window.consoleState.snapshot().drawn.onPage.forEach((points, lane) => {
        for (const [x, y] of points) {
          if (x < r.left || x > r.right || y < r.top || y > r.bottom) {
            seen.outside += 1;
            continue;
          }
          seen.inside += 1;
          const hit = document.elementFromPoint(x, y);
          if (hit !== canvas) seen.covered.push(`lane ${lane + 1} at (${x.toFixed(0)}, ${y.toFixed(0)}) under ${hit?.closest("[id]")?.id ?? hit?.tagName}`);
        }
      });
      return seen;
    });
    assert.ok(sight.inside > 0, `no arm drawn in the 3D view at ${viewport.width}×${viewport.height}`);
    assert.deepEqual(sight.covered, [], `arms covered at ${viewport.width}×${viewport.height}`);
    if (viewport.width >= 1280) assert.equal(sight.outside, 0, `arm points outside the 3D view at ${viewport.width}×${viewport.height}`);
    armPointsSeen.push(`${sight.inside} at ${viewport.width}×${viewport.height}`);
    await page.screenshot({ path: screenshot.replace(/\.png$/, `-${viewport.width}x${viewport.height}.png`) });
  }
  // At 390×844, clicking the E-STOP stops a running session.
  const fresh = await page.evaluate(async () => {
    // As the page itself asks: with its lease, which it holds since it drove the live session.
    const r = await fetch("/api/sessions", {
      method: "POST",
      headers: window.consoleState.headers({ "content-type": "application/json" }),
      body: JSON.stringify({ lanes: ["mpc"], source: { kind: "trace", id: "set1:0" } }),
    });
    const body = await r.json();
    if (r.status !== 201) throw new Error(`session refused: ${r.status} ${JSON.stringify(body)}`);
    return body.id;
  });
  await page.waitForFunction((id) => window.consoleState.snapshot().frame?.session.id === id && window.consoleState.snapshot().frame.session.state === "playing", fresh, { timeout: 5000 });
  await page.click("#estop");
  await page.waitForFunction(() => /stopped \(E-STOP\)/.test(document.querySelector("#session-line")?.textContent ?? ""), null, { timeout: 2000 });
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
    await operator.goto(`${tokenUrl}/#token=e2e-operator-token&name=Alice`);
    await operator.waitForFunction(() => document.querySelector("#role")?.textContent === "operator", null, {
      timeout: 10000,
    });
    const viewer = await browser.newPage();
    await viewer.goto(tokenUrl);
    await viewer.waitForFunction(() => /viewer · Alice at 127\.0\.0\.1 drives/.test(document.querySelector("#role")?.textContent ?? ""), null, {
      timeout: 10000,
    });
    await viewer.click("#start");
    await viewer.waitForTimeout(2000);
    assert.match(await viewer.textContent("#messages"), /Cannot start the session: the operator token is missing/);
    await operator.selectOption("#lane-1", "mpc");
    await operator.click("#start");
    await operator.waitForFunction(() => window.consoleState?.snapshot()?.session?.lanes?.length === 2, null, {
      timeout: 5000,
    });
  } finally {
    guarded.kill("SIGINT");
  }
  console.log(
    `e2e ok: no arm moved on opening; drawn tools, reference and scene equal the streamed ones (worst ${(worstDrawn * 1e6).toFixed(1)} µm apart); shield per lane with ${shieldedLane.shield_spheres.length} constraining sphere(s) drawn where streamed; hybrid on set3 handed to the MPC on its failure predictor (its failure score and badge drawn; OOD score ${(hybridLane.watch.ood_score / hybridLane.watch.threshold).toFixed(2)}× its threshold drawn beside it), badges on screen; both arms moved, ${after.plotted} ticks plotted; recording listed; upload error shown; scene change drawn by two pages; a moving box drawn where streamed; a dragged box's place shown in both editors; one key = one ${(step * 1000).toFixed(1)} mm step, no lunge; a 30 cm drag followed by the mpc lane to 2 cm in ${followMs.toFixed(0)} ms; E-STOP held, refusal on screen 2 s later, E-STOP on screen at 1600×1000, 1280×720 and 390×844 and stopping at 390; nothing over the arms (points seen: ${armPointsSeen.join(", ")}); failed recording shown; token: Alice drives and the viewer is refused; screenshots ${screenshot}`,
  );
} finally {
  await browser?.close();
  server.kill("SIGINT");
}
