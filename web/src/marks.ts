// What the 3D view draws beside the arms themselves: each tool's trail, and each lane's name
// tag, stacked where arms stand close so that the tags do not cover each other.

import * as THREE from "three";

/// A trail keeps this many points, each at least MIN_TRAIL_STEP_M from the last: its length
/// in space, not in frames (which come at up to 60 Hz).
const TRAIL_POINTS = 400;
const MIN_TRAIL_STEP_M = 0.002;

/// Height of a lane's name tag over its tool, and how much higher each later lane's stands, so
/// that the tags of arms in one place stack instead of covering each other (m).
const TAG_HEIGHT_M = 0.12;
const TAG_STEP_M = 0.08;
/// Tools closer than this (horizontally) share one stack of tags (m).
const TAG_NEAR_M = 0.25;

/// A name tag: the lane's label in its colour on a white plate, always facing the camera.
export function nameTag(text: string, colour: string): THREE.Sprite {
  const canvas = document.createElement("canvas");
  const font = "600 28px system-ui, sans-serif";
  const context = canvas.getContext("2d");
  let width = 200;
  if (context) {
    context.font = font;
    width = Math.ceil(context.measureText(text).width) + 20;
  }
  canvas.width = width;
  canvas.height = 40;
  // Resizing the canvas reset the context: the font is set again.
  if (context) {
    context.font = font;
    context.fillStyle = "rgba(255, 255, 255, 0.9)";
    context.fillRect(0, 0, canvas.width, canvas.height);
    context.strokeStyle = colour;
    context.lineWidth = 4;
    context.strokeRect(2, 2, canvas.width - 4, canvas.height - 4);
    context.fillStyle = colour;
    context.textBaseline = "middle";
    context.fillText(text, 10, canvas.height / 2 + 1);
  }
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, sizeAttenuation: false }));
  // About 20 px tall whatever the distance.
  const height = 0.045;
  sprite.scale.set((height * canvas.width) / canvas.height, height, 1);
  sprite.renderOrder = 10;
  return sprite;
}

/// A polyline of the last positions of something.
export class Trail {
  readonly line: THREE.Line;
  private readonly points: THREE.Vector3[] = [];

  constructor(colour: string) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(new Float32Array(TRAIL_POINTS * 3), 3));
    geometry.setDrawRange(0, 0);
    this.line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour }));
  }

  push(p: THREE.Vector3) {
    const last = this.points[this.points.length - 1];
    if (last && last.distanceTo(p) < MIN_TRAIL_STEP_M) return;
    this.points.push(p.clone());
    if (this.points.length > TRAIL_POINTS) this.points.shift();
    this.draw();
  }

  clear() {
    this.points.length = 0;
    this.draw();
  }

  private draw() {
    const position = this.line.geometry.getAttribute("position") as THREE.BufferAttribute;
    this.points.forEach((v, i) => position.setXYZ(i, v.x, v.y, v.z));
    position.needsUpdate = true;
    this.line.geometry.setDrawRange(0, this.points.length);
    this.line.geometry.computeBoundingSphere();
  }
}

/// Where each lane's name tag goes, for its tool at `tools[lane]` (world frame; null: no tool):
/// over the highest tool near it and a step higher for each later lane.
export function stackTags(tools: (THREE.Vector3 | null)[]): (THREE.Vector3 | null)[] {
  const near = (a: THREE.Vector3, b: THREE.Vector3) => Math.hypot(a.x - b.x, a.y - b.y) < TAG_NEAR_M;
  return tools.map((at, lane) => {
    if (!at) return null;
    const top = tools.reduce((z, other) => (other && near(other, at) ? Math.max(z, other.z) : z), at.z);
    return new THREE.Vector3(at.x, at.y, top + TAG_HEIGHT_M + TAG_STEP_M * lane);
  });
}
