// Fake-camera clips for the hand tests, made in the browser from a still photo (no ffmpeg): the
// photo glides left and right over a grey background, as YUV4MPEG2 (4:2:0, 25 fps), which
// Chromium plays as its camera with --use-file-for-fake-video-capture.

import { readFileSync, writeFileSync } from "node:fs";

/// Writes `out` (.y4m): `frames` frames of `image` (a JPEG file) gliding across a w×h picture
/// over one cosine period.
export async function glidingClip(browser, image, out, { frames = 50, width = 640, height = 480 } = {}) {
  const page = await browser.newPage();
  try {
    const src = `data:image/jpeg;base64,${readFileSync(image).toString("base64")}`;
    const planes = await page.evaluate(
      async ({ src, frames, width, height }) => {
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
        const out = [];
        for (let f = 0; f < frames; f++) {
          const x = Math.round((width - iw) * (0.5 - 0.5 * Math.cos((2 * Math.PI * f) / frames)));
          g.fillStyle = "#808080";
          g.fillRect(0, 0, width, height);
          g.drawImage(im, x, Math.round((height - ih) / 2), iw, ih);
          const d = g.getImageData(0, 0, width, height).data;
          const buf = new Uint8Array((width * height * 3) / 2);
          const u0 = width * height;
          const v0 = u0 + (width / 2) * (height / 2);
          const clamp = (v) => Math.max(0, Math.min(255, Math.round(v)));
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
      },
      { src, frames, width, height },
    );
    const header = Buffer.from(`YUV4MPEG2 W${width} H${height} F25:1 Ip A1:1 C420jpeg\n`);
    const parts = [header];
    for (const p of planes) parts.push(Buffer.from("FRAME\n"), Buffer.from(p, "base64"));
    writeFileSync(out, Buffer.concat(parts));
  } finally {
    await page.close();
  }
}
