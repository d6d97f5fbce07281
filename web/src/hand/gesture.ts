// What the operator's hand shows, from MediaPipe Hands' 21 landmarks (0 the wrist, 4 the thumb
// tip, 5/9/13/17 the knuckles, 8/12/16/20 the finger tips; x and y normalised to the image's
// width and height): where the palm is, how large it looks (its depth), and whether the hand
// grips — a closed fist or a pinch — which is the clutch: the reference follows the hand only
// while it grips, as a dead-man switch is held.

export type Landmark = { x: number; y: number; z?: number };

/// The palm in the raw (unmirrored) camera image.
export interface Palm {
  /// Centre of the wrist and the four knuckles, normalised (0..1 of width, of height).
  x: number;
  y: number;
  /// Its size in image widths: the mean of wrist→middle knuckle and index→little knuckle.
  size: number;
  /// The image's height / width: y × aspect is in image widths, as x is.
  aspect: number;
}

export interface Grip {
  /// Mean finger-tip distance from the wrist, in palm sizes (open ≈ 2.2, a fist ≈ 0.8).
  curl: number;
  /// Thumb tip to index tip, in palm sizes (open ≈ 1.2, a pinch ≲ 0.3).
  pinch: number;
}

const KNUCKLES = [5, 9, 13, 17];
const TIPS = [8, 12, 16, 20];

/// `aspect` is the image's height / width (to measure in one unit).
export function palmOf(landmarks: Landmark[], aspect: number): Palm | null {
  if (landmarks.length < 21 || landmarks.some((l) => !Number.isFinite(l.x) || !Number.isFinite(l.y))) return null;
  const ids = [0, ...KNUCKLES];
  const x = ids.reduce((s, i) => s + landmarks[i].x, 0) / ids.length;
  const y = ids.reduce((s, i) => s + landmarks[i].y, 0) / ids.length;
  const d = (a: number, b: number) => Math.hypot(landmarks[a].x - landmarks[b].x, (landmarks[a].y - landmarks[b].y) * aspect);
  const size = (d(0, 9) + d(5, 17)) / 2;
  return size > 0 ? { x, y, size, aspect } : null;
}

export function gripOf(landmarks: Landmark[], aspect: number): Grip | null {
  const palm = palmOf(landmarks, aspect);
  if (!palm) return null;
  const d = (a: number, b: number) => Math.hypot(landmarks[a].x - landmarks[b].x, (landmarks[a].y - landmarks[b].y) * aspect);
  return {
    curl: TIPS.reduce((s, i) => s + d(i, 0), 0) / TIPS.length / palm.size,
    pinch: d(4, 8) / palm.size,
  };
}

/// Engage and release thresholds (palm sizes): apart, so that a hand near one does not chatter.
export const FIST_ENGAGE = 1.2;
export const FIST_RELEASE = 1.5;
export const PINCH_ENGAGE = 0.3;
export const PINCH_RELEASE = 0.45;

/// The clutch: engaged from the frame the hand grips (a fist or a pinch) until it opens, or is
/// lost. In between the thresholds it keeps its state.
export class Clutch {
  engaged = false;

  /// The next frame's grip (`null`: no hand in it).
  update(grip: Grip | null): boolean {
    if (!grip) {
      this.engaged = false;
    } else if (this.engaged) {
      this.engaged = grip.curl < FIST_RELEASE || grip.pinch < PINCH_RELEASE;
    } else {
      this.engaged = grip.curl < FIST_ENGAGE || grip.pinch < PINCH_ENGAGE;
    }
    return this.engaged;
  }
}
