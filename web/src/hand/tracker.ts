// The webcam as the hand tracker: the camera stream, MediaPipe's Hand Landmarker (npm
// `@mediapipe/tasks-vision`, served by the console itself from /vendor/mediapipe-tasks-vision/ —
// no CDN; its model bundles made from the legacy `@mediapipe/hands` package's models by
// tools/hand_landmarker_task.py), a frame at a time in its video mode (it tracks the hand from the
// last frame rather than looking for a palm anew), and a small preview with the landmarks drawn,
// mirrored as a selfie view is. Its results go through `HandTeleop`. The module, wasm and model
// (22–26 MB) load only when the operator starts the camera.

import type { HandLandmarker, HandLandmarkerOptions } from "@mediapipe/tasks-vision";
import type { Grip, Landmark, Palm } from "./gesture";
import { gripOf, palmOf } from "./gesture";

const VENDOR = "/vendor/mediapipe-tasks-vision/";

export interface TrackerOptions {
  /// `lite` (palm and landmark models lite: faster) or `full` (steadier).
  model: "lite" | "full";
  /// The model on the CPU (XNNPACK) rather than on the GPU (WebGL): the usable path without a GPU
  /// (a software rasteriser makes the GPU delegate slower than the CPU).
  cpu: boolean;
}

export interface TrackedFrame {
  palm: Palm | null;
  grip: Grip | null;
  landmarks: Landmark[] | null;
  /// When the camera captured the frame (else when it was presented; performance.now() ms), and
  /// the model's time on it (ms).
  frameMs: number;
  modelMs: number;
}

/// Where the runtime's loader script and wasm are (tasks-vision's `WasmFileset`, which its typings
/// do not export).
type WasmFileset = Parameters<typeof import("@mediapipe/tasks-vision").HandLandmarker.createFromOptions>[0];
type HandLandmarkerClass = { createFromOptions(fileset: WasmFileset, options: HandLandmarkerOptions): Promise<HandLandmarker> };
let loading: Promise<HandLandmarkerClass> | null = null;

/// Imports the vision module once (from the console: a URL, not bundled into the page's script).
function visionModule(): Promise<HandLandmarkerClass> {
  const url: string = `${VENDOR}vision_bundle.mjs`;
  loading ??= (import(url) as Promise<{ HandLandmarker?: HandLandmarkerClass }>).then(
    (module) => {
      if (!module.HandLandmarker) throw new Error(`${url} loaded but exports no HandLandmarker`);
      return module.HandLandmarker;
    },
    (e: unknown) => {
      loading = null;
      throw new Error(`cannot load ${url}: ${(e as Error).message}`);
    },
  );
  return loading;
}

/// A Hand Landmarker for one hand on the video's frames, on the delegate asked for; on the CPU
/// when the GPU one cannot start (no WebGL2), saying so through `fellBack`.
async function landmarker(options: TrackerOptions, fellBack: (why: string) => void): Promise<HandLandmarker> {
  const HandLandmarker = await visionModule();
  const fileset: WasmFileset = { wasmLoaderPath: `${VENDOR}wasm/vision_wasm_internal.js`, wasmBinaryPath: `${VENDOR}wasm/vision_wasm_internal.wasm` };
  const make = (delegate: "CPU" | "GPU") =>
    HandLandmarker.createFromOptions(fileset, {
      baseOptions: { modelAssetPath: `${VENDOR}hand_landmarker_${options.model}.task`, delegate },
      runningMode: "VIDEO",
      numHands: 1,
      minHandDetectionConfidence: 0.5,
      minHandPresenceConfidence: 0.5,
      minTrackingConfidence: 0.5,
    });
  if (options.cpu) return make("CPU");
  try {
    return await make("GPU");
  } catch (e) {
    fellBack(`the GPU delegate could not start (${(e as Error).message}); the model runs on the CPU`);
    return make("CPU");
  }
}

/// The 21 landmarks' connections, for drawing (MediaPipe's HAND_CONNECTIONS).
const BONES: [number, number][] = [
  [0, 1], [1, 2], [2, 3], [3, 4], [0, 5], [5, 6], [6, 7], [7, 8], [5, 9], [9, 10], [10, 11], [11, 12],
  [9, 13], [13, 14], [14, 15], [15, 16], [13, 17], [0, 17], [17, 18], [18, 19], [19, 20],
];

export class HandTracker {
  onFrame: (frame: TrackedFrame) => void = () => {};
  private stream: MediaStream | null = null;
  private hands: HandLandmarker | null = null;
  private running = false;

  constructor(
    private readonly video: HTMLVideoElement,
    private readonly preview: HTMLCanvasElement,
  ) {}

  get active(): boolean {
    return this.running;
  }

  /// Asks for the camera, loads the model, and tracks every new frame until `stop`. `note` hears
  /// what the operator should know of how it runs (a fallback to the CPU).
  async start(options: TrackerOptions, note: (text: string) => void = () => {}) {
    if (this.running) this.stop();
    if (!navigator.mediaDevices?.getUserMedia) throw new Error("this browser gives no camera (getUserMedia; a page not on localhost needs https)");
    // The camera first: without one there is nothing to load the model for, and the browser's
    // permission prompt comes at once.
    const stream = await navigator.mediaDevices.getUserMedia({ video: { width: 640, height: 480 }, audio: false });
    this.stream = stream;
    let hands: HandLandmarker;
    try {
      this.video.srcObject = stream;
      this.video.muted = true;
      await this.video.play();
      hands = await landmarker(options, note);
    } catch (e) {
      stream.getTracks().forEach((t) => t.stop());
      this.stream = null;
      throw e;
    }
    this.hands = hands;
    this.running = true;
    // One frame at a time, the newest: a slow model skips frames rather than queueing them.
    // The video mode wants strictly increasing time stamps.
    let lastStamp = -Infinity;
    const loop = async () => {
      while (this.running && this.hands === hands) {
        const frameMs = await this.nextFrame();
        if (!this.running || this.hands !== hands) break;
        const started = performance.now();
        lastStamp = Math.max(lastStamp + 1e-3, frameMs);
        let landmarks: Landmark[] | null;
        try {
          landmarks = hands.detectForVideo(this.video, lastStamp).landmarks[0] ?? null;
        } catch (e) {
          note(`hand tracking stopped: ${(e as Error).message}`);
          this.stop();
          break;
        }
        const modelMs = performance.now() - started;
        const aspect = this.video.videoHeight / Math.max(1, this.video.videoWidth);
        const frame: TrackedFrame = {
          landmarks,
          palm: landmarks ? palmOf(landmarks, aspect) : null,
          grip: landmarks ? gripOf(landmarks, aspect) : null,
          frameMs,
          modelMs,
        };
        // The target first, the preview after: drawing the camera image is not on the way
        // from the hand to the arm.
        this.onFrame(frame);
        this.draw(landmarks);
      }
    };
    void loop();
  }

  stop() {
    this.running = false;
    this.stream?.getTracks().forEach((t) => t.stop());
    this.stream = null;
    this.hands?.close();
    this.hands = null;
    this.draw(null);
  }

  /// Resolves at the next video frame, with the time the camera captured it where the browser
  /// says (a local camera's frames carry it), else when it was presented (`performance.now()` ms).
  private nextFrame(): Promise<number> {
    const video = this.video as HTMLVideoElement & {
      requestVideoFrameCallback?: (cb: (now: number, metadata: { captureTime?: number }) => void) => number;
    };
    return new Promise((resolve) => {
      if (video.requestVideoFrameCallback) video.requestVideoFrameCallback((now, metadata) => resolve(Math.min(now, metadata.captureTime ?? now)));
      else requestAnimationFrame(() => resolve(performance.now()));
    });
  }

  /// The camera image mirrored (a selfie view), the hand's bones and joints over it.
  private draw(landmarks: Landmark[] | null) {
    const c = this.preview;
    const g = c.getContext("2d");
    if (!g) return;
    g.save();
    g.setTransform(-1, 0, 0, 1, c.width, 0);
    if (this.running) g.drawImage(this.video, 0, 0, c.width, c.height);
    else g.clearRect(0, 0, c.width, c.height);
    if (landmarks) {
      g.strokeStyle = "#40e0a0";
      g.lineWidth = 2;
      for (const [a, b] of BONES) {
        g.beginPath();
        g.moveTo(landmarks[a].x * c.width, landmarks[a].y * c.height);
        g.lineTo(landmarks[b].x * c.width, landmarks[b].y * c.height);
        g.stroke();
      }
      g.fillStyle = "#ff5050";
      for (const l of landmarks) {
        g.beginPath();
        g.arc(l.x * c.width, l.y * c.height, 2.5, 0, 2 * Math.PI);
        g.fill();
      }
    }
    g.restore();
  }
}
