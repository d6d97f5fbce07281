// WebXR hands as the tracker, where the browser offers them (an immersive session with the
// `hand-tracking` feature, e.g. a Quest's browser): the joints of the operator's hand, in metres,
// through the same clutch (a pinch of thumb and index tips, or a fist) and the same anchoring as
// the webcam, so a headset is the tracker. One metre of hand is one metre of reference. Only the
// subset of the WebXR API used here is declared (TypeScript's DOM library has none of it).

import type { Grip } from "./gesture";

interface XRJointPose {
  transform: { position: { x: number; y: number; z: number } };
}
interface XRHandLike {
  get(joint: string): unknown;
}
interface XRInputSourceLike {
  hand?: XRHandLike;
  handedness: string;
}
interface XRFrameLike {
  getJointPose(joint: unknown, space: unknown): XRJointPose | null;
}
interface XRSessionLike {
  inputSources: Iterable<XRInputSourceLike>;
  renderState: { baseLayer?: { framebuffer: WebGLFramebuffer | null } };
  updateRenderState(state: { baseLayer: unknown }): Promise<void> | void;
  requestReferenceSpace(kind: string): Promise<unknown>;
  requestAnimationFrame(callback: (t: number, frame: XRFrameLike) => void): number;
  addEventListener(event: string, listener: () => void): void;
  end(): Promise<void>;
}
interface XRSystemLike {
  isSessionSupported(mode: string): Promise<boolean>;
  requestSession(mode: string, options: { requiredFeatures: string[] }): Promise<XRSessionLike>;
}

/// One frame of the headset's hand: its position (m; x right, y up, z towards the operator, in
/// the headset's local space) and its grip, or nothing when no hand is tracked.
export interface XrHandFrame {
  position: [number, number, number] | null;
  grip: Grip | null;
  t: number;
}

const xr = (): XRSystemLike | undefined => (navigator as unknown as { xr?: XRSystemLike }).xr;

/// Whether this browser can run an immersive session (hand tracking is asked for on start).
export async function xrAvailable(): Promise<boolean> {
  try {
    return (await xr()?.isSessionSupported("immersive-vr")) ?? false;
  } catch {
    return false;
  }
}

const TIPS = ["index-finger-tip", "middle-finger-tip", "ring-finger-tip", "pinky-finger-tip"];

export class XrHands {
  onFrame: (frame: XrHandFrame) => void = () => {};
  onEnd: () => void = () => {};
  private session: XRSessionLike | null = null;

  async start() {
    const system = xr();
    if (!system) throw new Error("this browser has no WebXR");
    const session = await system.requestSession("immersive-vr", { requiredFeatures: ["hand-tracking"] });
    const canvas = document.createElement("canvas");
    const gl = canvas.getContext("webgl2", { xrCompatible: true } as WebGLContextAttributes);
    const Layer = (window as unknown as { XRWebGLLayer?: new (s: XRSessionLike, g: WebGL2RenderingContext) => unknown }).XRWebGLLayer;
    if (!gl || !Layer) throw new Error("no WebGL layer for the immersive session");
    await session.updateRenderState({ baseLayer: new Layer(session, gl) });
    const space = await session.requestReferenceSpace("local");
    this.session = session;
    session.addEventListener("end", () => {
      this.session = null;
      this.onEnd();
    });
    const frame = (t: number, xrFrame: XRFrameLike) => {
      if (this.session !== session) return;
      session.requestAnimationFrame(frame);
      // Nothing is drawn in the headset: the operator sees the console through passthrough or
      // after the session; the frame is cleared so the compositor has one.
      gl.bindFramebuffer(gl.FRAMEBUFFER, session.renderState.baseLayer?.framebuffer ?? null);
      gl.clear(gl.COLOR_BUFFER_BIT);
      const sources = [...session.inputSources].filter((s) => s.hand);
      const source = sources.find((s) => s.handedness === "right") ?? sources[0];
      const at = (joint: string) => {
        const pose = source?.hand ? xrFrame.getJointPose(source.hand.get(joint), space) : null;
        return pose ? pose.transform.position : null;
      };
      const wrist = at("wrist");
      const knuckle = at("middle-finger-phalanx-proximal");
      const thumb = at("thumb-tip");
      const tips = TIPS.map(at);
      if (!wrist || !knuckle || !thumb || tips.some((p) => !p)) {
        this.onFrame({ position: null, grip: null, t: t / 1000 });
        return;
      }
      const d = (a: { x: number; y: number; z: number }, b: { x: number; y: number; z: number }) =>
        Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);
      // Grip in palm lengths, as the webcam's (its palm size averages this with the knuckles'
      // width, about 15 % shorter, so the same thresholds grip a little later here).
      const palm = Math.max(1e-3, d(wrist, knuckle));
      const grip: Grip = {
        curl: tips.reduce((s, p) => s + d(p!, wrist), 0) / tips.length / palm,
        pinch: d(thumb, tips[0]!) / palm,
      };
      this.onFrame({ position: [wrist.x, wrist.y, wrist.z], grip, t: t / 1000 });
    };
    session.requestAnimationFrame(frame);
  }

  stop() {
    void this.session?.end();
    this.session = null;
  }
}
