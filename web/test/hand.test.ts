// The hand's mapping, filter and clutch on landmark sequences: MediaPipe's own landmarks for real
// photos (`e2e/fixtures/hands/expected.json`) and sequences made between them. Run by `npm test`
// (bundled for node by esbuild, run by `node --test`).

import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import test from "node:test";

import { Clutch, FIST_ENGAGE, FIST_RELEASE, gripOf, type Landmark, palmOf } from "../src/hand/gesture";
import { DEFAULT_MAPPING, mapPalm, type ScreenAxes } from "../src/hand/mapping";
import { OneEuroFilter } from "../src/hand/one_euro";
import { HandTeleop } from "../src/hand/teleop";
import type { Vec3 } from "../src/protocol";

interface Fixture {
  width: number;
  height: number;
  landmarks: [number, number, number][][];
}
const fixtures: Record<string, Fixture> = JSON.parse(
  // `npm test` runs in web/.
  fs.readFileSync(path.join(process.cwd(), "e2e/fixtures/hands/expected.json"), "utf8"),
).images;

function hand(name: string): { landmarks: Landmark[]; aspect: number } {
  const f = fixtures[name];
  return { landmarks: f.landmarks[0].map(([x, y, z]) => ({ x, y, z })), aspect: f.height / f.width };
}

/// The landmarks of `a` and `b` mixed, s = 0 → a, 1 → b (in a's image, a's place).
function between(a: Landmark[], b: Landmark[], s: number): Landmark[] {
  const shift = { x: a[0].x - b[0].x, y: a[0].y - b[0].y };
  return a.map((p, i) => ({ x: (1 - s) * p.x + s * (b[i].x + shift.x), y: (1 - s) * p.y + s * (b[i].y + shift.y) }));
}

function moved(landmarks: Landmark[], dx: number, dy: number, scale = 1): Landmark[] {
  const c = landmarks[0];
  return landmarks.map((p) => ({ x: c.x + dx + (p.x - c.x) * scale, y: c.y + dy + (p.y - c.y) * scale }));
}

const AXES: ScreenAxes = { forward: [1, 0], right: [0, -1] };
const close = (a: number[], b: number[], tolerance: number, what: string) =>
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tolerance, `${what}: ${a} vs ${b}`));

test("open palms do not grip; the thumbs-up's curled fingers do", () => {
  const clutchOf = (name: string) => {
    const { landmarks, aspect } = hand(name);
    return new Clutch().update(gripOf(landmarks, aspect));
  };
  for (const open of ["open_palm_down.jpg", "two_open_hands.jpg"]) assert.equal(clutchOf(open), false, open);
  for (const fist of ["thumb_up.jpg", "thumb_up_white_bg.jpg"]) assert.equal(clutchOf(fist), true, fist);
});

test("the clutch engages below its threshold, holds between the two, releases above, and drops a lost hand", () => {
  const open = hand("open_palm_down.jpg");
  const fist = hand("thumb_up.jpg");
  const clutch = new Clutch();
  const states: boolean[] = [];
  const curls: number[] = [];
  // Closing then opening the hand in 21 steps each way.
  const steps = [...Array(21).keys()].map((k) => k / 20);
  for (const s of [...steps, ...steps.reverse()]) {
    const grip = gripOf(between(open.landmarks, fist.landmarks, s), open.aspect);
    assert.ok(grip);
    curls.push(grip.curl);
    states.push(clutch.update({ ...grip, pinch: 9 }));
  }
  const engagedAt = states.indexOf(true);
  const releasedAt = states.indexOf(false, engagedAt);
  assert.ok(engagedAt > 0 && curls[engagedAt] < FIST_ENGAGE && curls[engagedAt - 1] >= FIST_ENGAGE, `engaged at ${curls[engagedAt]}`);
  assert.ok(releasedAt > engagedAt && curls[releasedAt] >= FIST_RELEASE && curls[releasedAt - 1] < FIST_RELEASE, `released at ${curls[releasedAt]}`);
  // Between the thresholds on the way out it still held.
  assert.ok(curls.slice(engagedAt, releasedAt).some((c) => c > FIST_ENGAGE), "held between the thresholds");
  assert.equal(clutch.update(null), false, "a lost hand lets go");
});

test("the One Euro filter steadies a still hand and follows a moving one", () => {
  const filter = new OneEuroFilter();
  // Landmark jitter of ±3 px in 640 at 20 Hz around a still palm.
  let seed = 1;
  const noise = () => ((seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5) * (6 / 640);
  const raw: number[] = [];
  const out: number[] = [];
  for (let k = 0; k < 200; k++) {
    const x = 0.5 + noise();
    raw.push(x);
    out.push(filter.filter([x, 0.5, 0.2], k * 0.05)[0]);
  }
  const spread = (v: number[]) => Math.max(...v.slice(50)) - Math.min(...v.slice(50));
  assert.ok(spread(out) < spread(raw) / 2.5, `still: ${spread(out)} vs raw ${spread(raw)}`);
  // A sweep across half the image in 1 s: after 0.5 s in motion the lag is under 3 % of the image.
  const moving = new OneEuroFilter();
  let lag = 0;
  for (let k = 0; k <= 20; k++) {
    const x = 0.25 + 0.5 * (k / 20);
    lag = x - moving.filter([x, 0.5, 0.2], k * 0.05)[0];
  }
  assert.ok(lag >= 0 && lag < 0.03, `lag ${lag}`);
  assert.deepEqual(new OneEuroFilter().filter([0.1, 0.2, 0.3], 0), [0.1, 0.2, 0.3], "the first sample passes");
});

test("the mapping moves the reference as the hand moves, in the view's directions", () => {
  const { landmarks, aspect } = hand("thumb_up.jpg");
  const palm = palmOf(landmarks, aspect);
  assert.ok(palm);
  const reference: Vec3 = [0.4, 0.1, 0.3];
  const anchor = { palm, reference, axes: AXES };
  const s = { ...DEFAULT_MAPPING };
  close(mapPalm(anchor, palm, s), reference, 1e-12, "no move, no change");
  // To the operator's right: in the raw camera image the hand goes left (x falls), mirrored.
  const right = mapPalm(anchor, { ...palm, x: palm.x - 0.1 }, s);
  close(right, [0.4, 0.1 - 0.1 * s.scaleM, 0.3], 1e-12, "right on screen is −y here");
  const unmirrored = mapPalm(anchor, { ...palm, x: palm.x - 0.1 }, { ...s, mirror: false });
  close(unmirrored, [0.4, 0.1 + 0.1 * s.scaleM, 0.3], 1e-12, "unmirrored: the other way");
  const up = mapPalm(anchor, { ...palm, y: palm.y - 0.1 }, s);
  close(up, [0.4, 0.1, 0.3 + 0.1 * aspect * s.scaleM], 1e-12, "up is +z");
  // Twice the size: the hand came towards the camera, the target towards the viewer (−forward).
  const nearer = mapPalm(anchor, { ...palm, size: 2 * palm.size }, s);
  close(nearer, [0.4 - s.depthScaleM, 0.1, 0.3], 1e-12, "nearer");
});

test("a session of frames: grip anchors at the reference, moves it, opening or losing the hand freezes it", () => {
  const fist = hand("thumb_up.jpg");
  const open = hand("open_palm_down.jpg");
  const teleop = new HandTeleop();
  let reference: Vec3 = [0.45, 0.0, 0.3];
  let t = 0;
  const frame = (landmarks: Landmark[] | null, aspect: number) => {
    t += 0.05;
    const out = teleop.frame(
      { palm: landmarks ? palmOf(landmarks, aspect) : null, grip: landmarks ? gripOf(landmarks, aspect) : null, t },
      () => reference,
      () => AXES,
    );
    if (out.target) reference = out.target;
    return out;
  };
  assert.equal(frame(open.landmarks, open.aspect).target, null, "open: nothing moves");
  const gripped = frame(fist.landmarks, fist.aspect);
  assert.ok(gripped.engaged && gripped.target);
  close(gripped.target, [0.45, 0.0, 0.3], 1e-9, "the grip anchors where the reference is: no jump");
  // The gripping hand moves to the operator's left (raw x up) and up, over 1 s.
  let last = gripped.target;
  for (let k = 1; k <= 20; k++) {
    const out = frame(moved(fist.landmarks, 0.01 * k, -0.005 * k), fist.aspect);
    assert.ok(out.engaged && out.target);
    last = out.target;
  }
  assert.ok(last[1] > 0.05 && last[2] > 0.33, `moved left (+y here) and up: ${last}`);
  // Opened where it is: frozen there.
  const frozen = frame(moved(open.landmarks, 0.3, -0.1), open.aspect);
  assert.equal(frozen.target, null);
  assert.deepEqual(reference, last, "frozen where it was");
  // Lost, then gripped far away: anchored anew at the frozen reference, no jump.
  assert.equal(frame(null, 1).found, false);
  const again = frame(moved(fist.landmarks, -0.3, 0.2), fist.aspect);
  assert.ok(again.target);
  close(again.target, last, 1e-9, "re-anchored");
  // PageUp while gripping moves where the hand points.
  assert.ok(teleop.nudge([0, 0, 0.01]));
  const nudged = frame(moved(fist.landmarks, -0.3, 0.2), fist.aspect);
  assert.ok(nudged.target && Math.abs(nudged.target[2] - (last[2] + 0.01)) < 1e-3, `${nudged.target}`);
});

test("a headset hand (WebXR joints, metres) drives the reference one to one through the same clutch", () => {
  const teleop = new HandTeleop();
  const reference: Vec3 = [0.45, 0.0, 0.3];
  const open = { curl: 2.2, pinch: 1.2 };
  const pinched = { curl: 2.2, pinch: 0.1 };
  const frame = (position: Vec3 | null, grip: typeof open | null) => teleop.frameXr({ position, grip }, () => reference, () => AXES);
  assert.equal(frame([0.1, 1.2, -0.3], open).target, null, "an open hand moves nothing");
  const anchored = frame([0.1, 1.2, -0.3], pinched);
  assert.ok(anchored.engaged && anchored.target);
  close(anchored.target, reference, 1e-12, "a pinch anchors at the reference");
  // 5 cm to the operator's right, 2 cm up, 10 cm towards them.
  const moved = frame([0.15, 1.22, -0.2], pinched);
  assert.ok(moved.target);
  close(moved.target, [0.45 - 0.1, 0.0 - 0.05, 0.32], 1e-12, "one to one, along the view");
  assert.equal(frame([0.2, 1.2, -0.2], open).target, null, "let go: frozen");
  assert.equal(frame(null, null).found, false, "no hand tracked");
});
