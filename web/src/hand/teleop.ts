// The hand as the live reference, frame by frame, with no DOM: the palm filtered (One Euro), the
// clutch, the anchor taken when it engages, and the target it maps to. A frame without a hand,
// or with the hand open, gives no target: the reference stays where it is, and the console stops
// holding the dead-man for it. Fed by the webcam tracker (`tracker.ts`) and by WebXR hands
// (`xr.ts`) alike.

import type { Vec3 } from "../protocol";
import { Clutch, type Grip, type Palm } from "./gesture";
import { type Anchor, DEFAULT_MAPPING, type MappingSettings, mapMetric, mapPalm, type ScreenAxes } from "./mapping";
import { OneEuroFilter } from "./one_euro";

export interface HandFrame {
  /// The palm and grip of the hand followed, or `null` when the frame has none.
  palm: Palm | null;
  grip: Grip | null;
  /// When the frame was taken (s).
  t: number;
}

export interface HandOutput {
  found: boolean;
  engaged: boolean;
  /// Where the reference goes, only while the clutch is engaged.
  target: Vec3 | null;
  /// The palm as filtered (for drawing), when found.
  palm: Palm | null;
}

export class HandTeleop {
  settings: MappingSettings = { ...DEFAULT_MAPPING };
  private readonly filter = new OneEuroFilter();
  private readonly clutch = new Clutch();
  private anchor: Anchor | null = null;
  /// A headset hand's anchor (`frameXr`).
  private xrAnchor: { position: Vec3; reference: Vec3; axes: ScreenAxes } | null = null;

  /// One frame. `reference` is where the reference is now and `axes` the view's directions:
  /// asked for only when the clutch engages, to anchor the hand there.
  frame(f: HandFrame, reference: () => Vec3 | null, axes: () => ScreenAxes): HandOutput {
    if (!f.palm || !f.grip) {
      this.release();
      this.filter.reset();
      return { found: false, engaged: false, target: null, palm: null };
    }
    const engaged = this.clutch.update(f.grip);
    // A new grip anchors the palm where it is now, not where the filter's past (the hand
    // closing) had it.
    if (engaged && !this.anchor) this.filter.reset();
    const [x, y, size] = this.filter.filter([f.palm.x, f.palm.y, f.palm.size], f.t);
    const palm: Palm = { x, y, size, aspect: f.palm.aspect };
    if (!engaged) {
      this.anchor = null;
      return { found: true, engaged: false, target: null, palm };
    }
    if (!this.anchor) {
      const at = reference();
      if (!at) return { found: true, engaged: true, target: null, palm };
      this.anchor = { palm, reference: [...at], axes: axes() };
    }
    return { found: true, engaged: true, target: mapPalm(this.anchor, palm, this.settings), palm };
  }

  /// One frame of a headset's hand (WebXR joints, metres): the same clutch and anchoring, the
  /// hand's motion one to one. No filter: the headset's joints are already smooth.
  frameXr(
    f: { position: Vec3 | null; grip: Grip | null },
    reference: () => Vec3 | null,
    axes: () => ScreenAxes,
  ): HandOutput {
    if (!f.position || !f.grip) {
      this.release();
      return { found: false, engaged: false, target: null, palm: null };
    }
    if (!this.clutch.update(f.grip)) {
      this.xrAnchor = null;
      return { found: true, engaged: false, target: null, palm: null };
    }
    if (!this.xrAnchor) {
      const at = reference();
      if (!at) return { found: true, engaged: true, target: null, palm: null };
      this.xrAnchor = { position: [...f.position], reference: [...at], axes: axes() };
    }
    return { found: true, engaged: true, target: mapMetric(this.xrAnchor, f.position), palm: null };
  }

  /// Moves where the engaged hand's anchor points by `delta` (m): PageUp/PageDown while gripping.
  /// Returns whether there was an anchor to move.
  nudge(delta: Vec3): boolean {
    const anchor = this.anchor ?? this.xrAnchor;
    if (!anchor) return false;
    anchor.reference = anchor.reference.map((v, i) => v + delta[i]) as Vec3;
    return true;
  }

  /// Lets go: the next grip anchors anew.
  release() {
    this.clutch.update(null);
    this.anchor = null;
    this.xrAnchor = null;
  }

  get engaged(): boolean {
    return this.clutch.engaged;
  }
}
