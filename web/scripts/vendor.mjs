// Copies MediaPipe Hands (npm `@mediapipe/hands`, pinned in package.json) from node_modules into
// static/vendor/mediapipe-hands/, which the binary embeds and serves at /vendor/mediapipe-hands/:
// the page's hand tracking loads its script, wasm and models from the console itself — no CDN,
// nothing fetched at run time (issue 22). Run by `npm run build`; `.ci/run` checks that the
// committed copy equals the package's. Writes SHA256SUMS beside the files.
import crypto from "node:crypto";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const web = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const from = path.join(web, "node_modules/@mediapipe/hands");
const to = path.join(web, "../static/vendor/mediapipe-hands");
// What hands.js asks `locateFile` for (both wasm builds: it picks the SIMD one where the browser
// has SIMD), both landmark models (lite and full), and the typings' licence-bearing manifest.
const files = [
  "hands.js",
  "hands.binarypb",
  "hands_solution_packed_assets_loader.js",
  "hands_solution_packed_assets.data",
  "hands_solution_simd_wasm_bin.js",
  "hands_solution_simd_wasm_bin.wasm",
  "hands_solution_wasm_bin.js",
  "hands_solution_wasm_bin.wasm",
  "hand_landmark_lite.tflite",
  "hand_landmark_full.tflite",
  "package.json",
];
fs.mkdirSync(to, { recursive: true });
const sums = [];
for (const file of files) {
  const data = fs.readFileSync(path.join(from, file));
  fs.writeFileSync(path.join(to, file), data);
  sums.push(`${crypto.createHash("sha256").update(data).digest("hex")}  ${file}`);
}
fs.writeFileSync(path.join(to, "SHA256SUMS"), sums.join("\n") + "\n");
