// Fake-camera clips for the hand tests, made in the browser from still photos (no ffmpeg): each
// photo in turn over a grey background, gliding left and right or standing, as YUV4MPEG2 (4:2:0,
// 25 fps), which Chromium plays (looping) as its camera with --use-file-for-fake-video-capture.

import { readFileSync, writeFileSync } from "node:fs";

/// The I420 planes (base64) of `frames` frames of the image `src` (a data URL) over grey, gliding
/// across over one cosine period (`glide`) or standing in the middle. Runs in the page.
async function framesOf({ src, frames, width, height, glide }) {
  const im = new Image();
  im.src = src;
  await im.decode();
  const c = document.createElement("canvas");
  c.width = width;
  c.height = height;
  const g = c.getContext("2d", { willReadFrequently: true });
  const s = Math.min((height * 0.9) / im.naturalHeight, (width * 0.7) / im.naturalWidth);
  const iw = Math.round(im.naturalWidth * s);
  const ih = Math.round(im.naturalHeight * s);
  const clamp = (v) => Math.max(0, Math.min(255, Math.round(v)));
  const out = [];
  for (let f = 0; f < frames; f++) {
    const x = Math.round((width - iw) * (glide ? 0.5 - 0.5 * Math.cos((2 * Math.PI * f) / frames) : 0.5));
    g.fillStyle = "#808080";
    g.fillRect(0, 0, width, height);
    g.drawImage(im, x, Math.round((height - ih) / 2), iw, ih);
    const d = g.getImageData(0, 0, width, height).data;
    const buf = new Uint8Array((width * height * 3) / 2);
    const u0 = width * height;
    const v0 = u0 + (width / 2) * (height / 2);
    for (let i = 0; i < width * height; i++) buf[i] = clamp(0.299 * d[4 * i] + 0.587 * d[4 * i + 1] + 0.114 * d[4 * i + 2]);
    for (let y = 0; y < height / 2; y++) {
      for (let x2 = 0; x2 < width / 2; x2++) {
        let r = 0;
        let gg = 0;
        let b = 0;
        for (const [dy, dx] of [[0, 0], [0, 1], [1, 0], [1, 1]]) {
          const p = ((2 * y + dy) * width + 2 * x2 + dx) * 4;
          r += d[p] / 4;
          gg += d[p + 1] / 4;
          b += d[p + 2] / 4;
        }
        const k = y * (width / 2) + x2;
        buf[u0 + k] = clamp(128 - 0.168736 * r - 0.331264 * gg + 0.5 * b);
        buf[v0 + k] = clamp(128 + 0.5 * r - 0.418688 * gg - 0.081312 * b);
      }
    }
    let bin = "";
    for (let i = 0; i < buf.length; i += 0x8000) bin += String.fromCharCode(...buf.subarray(i, i + 0x8000));
    out.push(btoa(bin));
  }
  return out;
}

/// Writes `out` (.y4m) from `segments` in turn: `{ image, frames, glide }` (image: a JPEG file).
export async function clip(browser, segments, out, { width = 640, height = 480 } = {}) {
  const page = await browser.newPage();
  try {
    const parts = [Buffer.from(`YUV4MPEG2 W${width} H${height} F25:1 Ip A1:1 C420jpeg\n`)];
    for (const { image, frames, glide } of segments) {
      const src = `data:image/jpeg;base64,${readFileSync(image).toString("base64")}`;
      for (const p of await page.evaluate(framesOf, { src, frames, width, height, glide })) {
        parts.push(Buffer.from("FRAME\n"), Buffer.from(p, "base64"));
      }
    }
    writeFileSync(out, Buffer.concat(parts));
  } finally {
    await page.close();
  }
}
