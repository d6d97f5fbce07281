// The webcam as the hand tracker: the camera stream, MediaPipe Hands (npm `@mediapipe/hands`,
// served by the console itself from /vendor/mediapipe-hands/ — no CDN), a frame at a time, and a
// small preview with the landmarks drawn, mirrored as a selfie view is. Its results go through
// `HandTeleop`. The script and models (24 MB) load only when the operator starts the camera.

import type { Grip, Landmark, Palm } from "./gesture";
import { gripOf, palmOf } from "./gesture";

const VENDOR = "/vendor/mediapipe-hands/";

/// The subset of hands.js (a classic script defining `window.Hands`) used here.
interface HandsResults {
  multiHandLandmarks?: Landmark[][];
}
interface HandsSolution {
  setOptions(options: Record<string, unknown>): void;
  onResults(callback: (results: HandsResults) => void): void;
  initialize(): Promise<void>;
  send(input: { image: HTMLVideoElement }): Promise<void>;
  close(): Promise<void>;
}
type HandsConstructor = new (config: { locateFile: (file: string) => string }) => HandsSolution;

export interface TrackerOptions {
  /// `lite` (hand_landmark_lite, faster) or `full` (hand_landmark_full, steadier).
  model: "lite" | "full";
  /// TFLite on the CPU (`useCpuInference`, an option hands.js has but does not declare) rather
  /// than its WebGL delegate: the only usable path without a GPU (headless Chromium's software
  /// WebGL takes about 1 s a frame and reports ghost hands).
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

let loading: Promise<HandsConstructor> | null = null;

/// Loads hands.js once.
function handsScript(): Promise<HandsConstructor> {
  loading ??= new Promise((resolve, reject) => {
    const script = document.createElement("script");
    script.src = `${VENDOR}hands.js`;
    script.onload = () => {
      const ctor = (window as unknown as { Hands?: HandsConstructor }).Hands;
      if (ctor) resolve(ctor);
      else reject(new Error("hands.js loaded but defines no Hands"));
    };
    script.onerror = () => {
      loading = null;
      reject(new Error(`cannot load ${script.src}`));
    };
    document.head.append(script);
  });
  return loading;
}

/// The 21 landmarks' connections, for drawing (MediaPipe's HAND_CONNECTIONS).
const BONES: [number, number][] = [
  [0, 1], [1, 2], [2, 3], [3, 4], [0, 5], [5, 6], [6, 7], [7, 8], [5, 9], [9, 10], [10, 11], [11, 12],
  [9, 13], [13, 14], [14, 15], [15, 16], [13, 17], [0, 17], [17, 18], [18, 19], [19, 20],
];

export class HandTracker {
  onFrame: (frame: TrackedFrame) => void = () => {};
  private stream: MediaStream | null = null;
  private hands: HandsSolution | null = null;
  private running = false;

  constructor(
    private readonly video: HTMLVideoElement,
    private readonly preview: HTMLCanvasElement,
  ) {}

  get active(): boolean {
    return this.running;
  }

  /// Asks for the camera, loads the model, and tracks every new frame until `stop`.
  async start(options: TrackerOptions) {
    if (this.running) this.stop();
    if (!navigator.mediaDevices?.getUserMedia) throw new Error("this browser gives no camera (getUserMedia; a page not on localhost needs https)");
    const Hands = await handsScript();
    this.stream = await navigator.mediaDevices.getUserMedia({ video: { width: 640, height: 480 }, audio: false });
    this.video.srcObject = this.stream;
    this.video.muted = true;
    await this.video.play();
    const hands = new Hands({ locateFile: (file) => `${VENDOR}${file}` });
    hands.setOptions({
      maxNumHands: 1,
      modelComplexity: options.model === "lite" ? 0 : 1,
      minDetectionConfidence: 0.5,
      minTrackingConfidence: 0.5,
      useCpuInference: options.cpu,
    });
    let latest: HandsResults | null = null;
    hands.onResults((r) => (latest = r));
    await hands.initialize();
    this.hands = hands;
    this.running = true;
    // One frame at a time, the newest: a slow model skips frames rather than queueing them.
    const loop = async () => {
      while (this.running && this.hands === hands) {
        const frameMs = await this.nextFrame();
        if (!this.running) break;
        latest = null;
        const started = performance.now();
        await hands.send({ image: this.video });
        const modelMs = performance.now() - started;
        const landmarks = (latest as HandsResults | null)?.multiHandLandmarks?.[0] ?? null;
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
    void this.hands?.close();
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
