// Copies MediaPipe's Hand Landmarker runtime (npm `@mediapipe/tasks-vision`, pinned in
// package.json) from node_modules into static/vendor/mediapipe-tasks-vision/, which the binary
// embeds and serves at /vendor/mediapipe-tasks-vision/: the page's hand tracking loads its script,
// wasm and models from the console itself — no CDN, nothing fetched at run time (issues 22, 41).
// The model bundles beside them (`hand_landmarker_{lite,full}.task`) are made from the legacy
// `@mediapipe/hands` package's models by tools/hand_landmarker_task.py (Python, tflite-support):
// this script only checks they are there. Run by `npm run build`; `.ci/run` checks that the
// committed copy equals the packages' (and rebuilds the bundles to compare). Writes SHA256SUMS.
import crypto from "node:crypto";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const web = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const from = path.join(web, "node_modules/@mediapipe/tasks-vision");
const to = path.join(web, "../static/vendor/mediapipe-tasks-vision");
// The ES module the tracker imports, the classic wasm build it loads (one: every browser the
// console supports has wasm SIMD, which it needs), and the licence-bearing manifest.
const copied = ["vision_bundle.mjs", "wasm/vision_wasm_internal.js", "wasm/vision_wasm_internal.wasm", "package.json"];
const made = ["hand_landmarker_lite.task", "hand_landmarker_full.task"];
fs.mkdirSync(path.join(to, "wasm"), { recursive: true });
const sums = [];
for (const file of copied) {
  const data = fs.readFileSync(path.join(from, file));
  fs.writeFileSync(path.join(to, file), data);
  sums.push(`${crypto.createHash("sha256").update(data).digest("hex")}  ${file}`);
}
for (const file of made) {
  const at = path.join(to, file);
  if (!fs.existsSync(at)) {
    console.error(`${at} is missing: python tools/hand_landmarker_task.py web/node_modules/@mediapipe/hands static/vendor/mediapipe-tasks-vision (with tflite-support==0.4.4 from PyPI)`);
    process.exit(1);
  }
  sums.push(`${crypto.createHash("sha256").update(fs.readFileSync(at)).digest("hex")}  ${file}`);
}
fs.writeFileSync(path.join(to, "SHA256SUMS"), sums.join("\n") + "\n");
