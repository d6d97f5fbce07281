// The console's "Hand (webcam)" panel: start and stop the camera, the model and inference path,
// mirror and scale, a preview with the landmarks drawn, the clutch state, the measured latency,
// and the hand's path saved as a trace (`t,x,y,z`, uploaded with POST /api/traces) to replay
// through any controller — the paper's record-and-replay, from a webcam.

import { button, element, webglIsAccelerated } from "../dom";
import type { Vec3 } from "../protocol";
import type { ScreenAxes } from "./mapping";
import { type HandOutput, HandTeleop } from "./teleop";
import { type TrackedFrame, HandTracker } from "./tracker";
import { XrHands, xrAvailable } from "./xr";

/// Frames the latency figures are the median of.
const LATENCY_WINDOW = 30;
/// The saved path's sample period (s): 100 Hz, the built-in traces' rate.
const PATH_STEP_S = 0.01;

export interface HandHost {
  /// Where the reference is now (to anchor a grip there), `null` before the first frame.
  reference(): Vec3 | null;
  axes(): ScreenAxes;
  /// Sends the live target, from an input at `inputAt` (`performance.now()` ms: the camera
  /// frame's capture); returns whether this page may drive a live session now.
  moveTo(p: Vec3, inputAt?: number): boolean;
  upload(file: File): Promise<void>;
  say(text: string, level?: "info" | "warning" | "error"): void;
}

function median(values: number[]): number {
  const s = [...values].sort((a, b) => a - b);
  return s.length ? s[s.length >> 1] : NaN;
}

export class HandPanel {
  readonly teleop = new HandTeleop();
  readonly panel: HTMLElement;
  private readonly tracker: HandTracker;
  private readonly state = element("p", { id: "hand-state", class: "hint" }, "camera off");
  private readonly latency = element("p", { id: "hand-latency", class: "hint" });
  private readonly model = element("select", { id: "hand-model", "aria-label": "hand model" });
  private readonly cpu = element("input", { type: "checkbox", id: "hand-cpu" });
  private readonly mirror = element("input", { type: "checkbox", id: "hand-mirror" });
  private readonly scale = element("input", { type: "number", id: "hand-scale", step: "0.05", min: "0.05", max: "3" });
  private readonly startButton: HTMLButtonElement;
  private readonly xr = new XrHands();
  private xrActive = false;
  private readonly xrButton: HTMLButtonElement;
  private modelTimes: number[] = [];
  private frameToTarget: number[] = [];
  /// The reference the hand gave, sampled for the saved trace: (t in s, position).
  private path: { t: number; p: Vec3 }[] = [];
  private pathStart = 0;
  /// For tests and the curious: the last frame's figures.
  last: {
    found: boolean;
    engaged: boolean;
    /// The filtered palm's raw image position (0..1), when found.
    palm: [number, number] | null;
    target: Vec3 | null;
    modelMs: number;
    frameToTargetMs: number | null;
    /// From the camera frame to the hand's decision on it (a target sent, or frozen), ms.
    frameToDecisionMs: number | null;
    frames: number;
    /// Grips begun so far: one grip's targets share its anchor.
    grips: number;
  } | null = null;

  constructor(private readonly host: HandHost) {
    const video = element("video", { id: "hand-video", playsinline: "", muted: "" }) as HTMLVideoElement;
    video.hidden = true;
    const preview = element("canvas", { id: "hand-preview", width: "192", height: "144" }) as HTMLCanvasElement;
    this.tracker = new HandTracker(video, preview);
    this.tracker.onFrame = (f) => this.frame(f);
    for (const [value, label] of [["lite", "lite model (faster)"], ["full", "full model (steadier)"]]) {
      this.model.append(element("option", { value }, label));
    }
    // On the GPU where there is one; without one (a software rasteriser) the CPU is faster.
    this.cpu.checked = !webglIsAccelerated();
    this.mirror.checked = this.teleop.settings.mirror;
    this.scale.value = String(this.teleop.settings.scaleM);
    this.mirror.addEventListener("change", () => (this.teleop.settings.mirror = this.mirror.checked));
    this.scale.addEventListener("change", () => {
      const v = Number(this.scale.value);
      if (Number.isFinite(v) && v > 0 && v <= 3) this.teleop.settings.scaleM = v;
      else this.scale.value = String(this.teleop.settings.scaleM);
    });
    this.startButton = button("Start camera", "hand-start", () => void this.toggle());
    this.xrButton = button("Headset hands (WebXR)", "hand-xr", () => void this.toggleXr());
    this.xrButton.disabled = true;
    this.xrButton.title = "needs a browser with an immersive WebXR session and hand tracking";
    void xrAvailable().then((yes) => (this.xrButton.disabled = !yes));
    this.xr.onFrame = (f) => {
      const out = this.teleop.frameXr(f, () => this.host.reference(), () => this.host.axes());
      if (out.target) this.host.moveTo(out.target);
      this.show(out, null, null, null);
    };
    this.xr.onEnd = () => {
      this.xrActive = false;
      this.teleop.release();
      this.xrButton.textContent = "Headset hands (WebXR)";
    };
    this.panel = element(
      "fieldset",
      { id: "hand" },
      element("legend", {}, "Hand (webcam)"),
      element(
        "p",
        { class: "hint" },
        "Grip — a closed fist or a pinch — to move the target with your hand; open it, or leave the picture, to freeze it. Each grip starts from where the reference is.",
      ),
      element("div", { class: "row" }, this.startButton, this.model),
      this.xrButton,
      element("label", {}, this.cpu, " CPU inference (no GPU needed; unchecked: the GPU)"),
      element("label", {}, this.mirror, " mirror (selfie view)"),
      element("label", {}, " metres per image width ", this.scale),
      preview,
      video,
      this.state,
      this.latency,
      button("Save hand path as trace", "hand-save", () => void this.save()),
    );
  }

  /// The hand grips while the camera runs: it holds the dead-man.
  get gripping(): boolean {
    return (this.tracker.active || this.xrActive) && this.teleop.engaged;
  }

  private async toggleXr() {
    if (this.xrActive) {
      this.xr.stop();
      return;
    }
    try {
      if (this.tracker.active) await this.toggle();
      await this.xr.start();
      this.xrActive = true;
      this.xrButton.textContent = "End headset session";
    } catch (e) {
      this.host.say(`Headset hands could not start: ${(e as Error).message}`);
    }
  }

  private async toggle() {
    if (this.tracker.active) {
      this.tracker.stop();
      this.teleop.release();
      this.startButton.textContent = "Start camera";
      this.state.textContent = "camera off";
      return;
    }
    this.state.textContent = "starting the camera and loading the model…";
    try {
      await this.tracker.start({ model: this.model.value === "full" ? "full" : "lite", cpu: this.cpu.checked }, (text) => this.host.say(text, "warning"));
      this.startButton.textContent = "Stop camera";
      this.path = [];
      this.pathStart = performance.now();
    } catch (e) {
      const text = `Hand tracking could not start: ${(e as Error).message}`;
      this.state.textContent = text;
      this.host.say(text);
    }
  }

  private frame(f: TrackedFrame) {
    const out = this.teleop.frame(
      { palm: f.palm, grip: f.grip, t: f.frameMs / 1000 },
      () => this.host.reference(),
      () => this.host.axes(),
    );
    let sentAfter: number | null = null;
    if (out.target && this.host.moveTo(out.target, f.frameMs)) sentAfter = performance.now() - f.frameMs;
    this.show(out, f.modelMs, sentAfter, performance.now() - f.frameMs);
  }

  /// The clutch state, the figures, and the path, after a frame of either tracker.
  private show(out: HandOutput, modelMs: number | null, sentAfter: number | null, decidedAfter: number | null) {
    if (modelMs !== null) this.modelTimes = [...this.modelTimes.slice(1 - LATENCY_WINDOW), modelMs];
    if (sentAfter !== null) this.frameToTarget = [...this.frameToTarget.slice(1 - LATENCY_WINDOW), sentAfter];
    this.last = {
      found: out.found,
      engaged: out.engaged,
      palm: out.palm ? [out.palm.x, out.palm.y] : null,
      target: out.target,
      modelMs: modelMs ?? 0,
      frameToTargetMs: sentAfter,
      frameToDecisionMs: decidedAfter,
      frames: (this.last?.frames ?? 0) + 1,
      grips: (this.last?.grips ?? 0) + (out.engaged && !this.last?.engaged ? 1 : 0),
    };
    this.state.textContent = !out.found
      ? "no hand in view: the target is frozen"
      : out.engaged
        ? "gripping: the target follows your hand"
        : "hand open: the target is frozen (grip to move it)";
    this.state.dataset.clutch = out.engaged ? "engaged" : out.found ? "open" : "lost";
    const model = median(this.modelTimes);
    const target = median(this.frameToTarget);
    this.latency.textContent = [
      Number.isFinite(model) ? `model ${model.toFixed(0)} ms/frame` : "",
      Number.isFinite(target) ? `camera frame → target sent ${target.toFixed(0)} ms (median of ${this.frameToTarget.length})` : "",
    ]
      .filter((t) => t)
      .join(" · ");
    const p = this.host.reference();
    const reference = out.target ?? p;
    if (reference) this.record((performance.now() - this.pathStart) / 1000, reference);
  }

  /// Keeps the path at PATH_STEP_S: the position held between frames.
  private record(t: number, p: Vec3) {
    const last = this.path[this.path.length - 1];
    if (last && t - last.t < PATH_STEP_S) return;
    this.path.push({ t, p: [...p] });
  }

  private async save() {
    if (this.path.length < 2) {
      this.host.say("No hand path yet: start the camera and move your hand in a live session", "warning");
      return;
    }
    const t0 = this.path[0].t;
    const lines = this.path.map(({ t, p }) => `${(t - t0).toFixed(3)},${p.map((v) => v.toFixed(5)).join(",")}`);
    const stamp = new Date().toISOString().replace(/[:.]/g, "-").slice(0, 19);
    await this.host.upload(new File([`t,x,y,z\n${lines.join("\n")}\n`], `hand-${stamp}.csv`, { type: "text/csv" }));
  }
}
