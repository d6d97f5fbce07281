// From the palm in the camera image to p_d in the robot's base frame. Relative, as a clutch in
// teleoperation is: when the clutch engages, the palm's place is anchored to the reference where
// it is then (the calibration: the operator's pose, whatever it is, ↦ the current reference);
// while it stays engaged the reference moves as the palm moves from there, scaled, along the 3D
// view's own directions as the camera was then — the hand to the operator's right moves the
// target right on screen, up moves it up, towards the camera (the palm looks larger) moves it
// towards the viewer. The server still clamps it to the workspace and limits its speed.

import type { Vec3 } from "../protocol";
import type { Palm } from "./gesture";

export interface MappingSettings {
  /// Metres of reference per image width the palm moves across.
  scaleM: number;
  /// Metres of reference per doubling of the palm's apparent size (depth).
  depthScaleM: number;
  /// The image is shown mirrored (a selfie view): the hand to the operator's right moves right.
  mirror: boolean;
}

export const DEFAULT_MAPPING: MappingSettings = { scaleM: 0.6, depthScaleM: 0.3, mirror: true };

/// The view's directions on the table plane (world x, y; unit), as `View3d.screenAxes` gives.
export interface ScreenAxes {
  forward: [number, number];
  right: [number, number];
}

export interface Anchor {
  palm: Palm;
  reference: Vec3;
  axes: ScreenAxes;
}

/// Where `palm` puts the reference, from `anchor`.
export function mapPalm(anchor: Anchor, palm: Palm, s: MappingSettings): Vec3 {
  const right = (s.mirror ? -1 : 1) * (palm.x - anchor.palm.x) * s.scaleM;
  const up = -(palm.y - anchor.palm.y) * palm.aspect * s.scaleM;
  // Larger means nearer the camera, i.e. towards the viewer: against the view's forward.
  const towards = Math.log2(palm.size / anchor.palm.size) * s.depthScaleM;
  const { forward, right: r } = anchor.axes;
  const p = anchor.reference;
  return [p[0] + r[0] * right - forward[0] * towards, p[1] + r[1] * right - forward[1] * towards, p[2] + up];
}

/// Where a hand tracked in metres (x right, y up, z towards the operator, as WebXR gives its
/// joints) puts the reference, from where it was when the clutch engaged: one to one, along the
/// view's directions as for the webcam.
export function mapMetric(
  anchor: { position: Vec3; reference: Vec3; axes: ScreenAxes },
  position: Vec3,
): Vec3 {
  const [right, up, towards] = position.map((v, i) => v - anchor.position[i]);
  const { forward, right: r } = anchor.axes;
  const p = anchor.reference;
  return [p[0] + r[0] * right - forward[0] * towards, p[1] + r[1] * right - forward[1] * towards, p[2] + up];
}
