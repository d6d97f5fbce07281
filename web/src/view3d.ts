// The 3D view: table, boxes, one UR5 per lane (drawn from the server's URDF with the streamed
// joint angles), the reference marker with its trail, the MPC's ellipsoids and sphere cover,
// and a gizmo to drag the live target. The robot's base frame is z-up; three.js is y-up, so
// everything robot-side lives in a group turned -90° about x.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { TransformControls } from "three/examples/jsm/controls/TransformControls.js";
import URDFLoader, { URDFRobot } from "urdf-loader";
import type { Model, Scene } from "./protocol";

export const LANE_COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"];
const JOINTS = [
  "shoulder_pan_joint",
  "shoulder_lift_joint",
  "elbow_joint",
  "wrist_1_joint",
  "wrist_2_joint",
  "wrist_3_joint",
];
const TRAIL_POINTS = 200;
/// Below this distance to an obstacle an arm glows (m).
const NEAR_M = 0.05;

interface Arm {
  robot: URDFRobot;
  materials: THREE.MeshStandardMaterial[];
  spheres: THREE.Object3D[];
}

export class View3d {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera: THREE.PerspectiveCamera;
  private readonly world = new THREE.Group();
  private readonly obstacles = new THREE.Group();
  private readonly ellipsoids = new THREE.Group();
  private readonly arms: Arm[] = [];
  private readonly marker: THREE.Mesh;
  private readonly trail: THREE.Line;
  private readonly trailPoints: THREE.Vector3[] = [];
  private readonly gizmo: TransformControls;
  private readonly orbit: OrbitControls;
  private urdfText = "";
  private model: Model | null = null;
  private showCover = false;
  /// Called with the new target (robot frame) while the operator drags the gizmo.
  onTargetDragged: (p: [number, number, number]) => void = () => {};

  constructor(private readonly container: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    container.appendChild(this.renderer.domElement);
    this.scene.background = new THREE.Color("#f4f5f7");
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
    this.camera.position.set(1.6, 1.2, 1.4);
    this.scene.add(new THREE.HemisphereLight("#ffffff", "#888888", 2.0));
    const sun = new THREE.DirectionalLight("#ffffff", 1.5);
    sun.position.set(2, 4, 3);
    this.scene.add(sun);
    this.world.rotation.x = -Math.PI / 2;
    this.scene.add(this.world);
    this.world.add(this.obstacles, this.ellipsoids);
    this.ellipsoids.visible = false;

    this.marker = new THREE.Mesh(
      new THREE.SphereGeometry(0.03, 24, 16),
      new THREE.MeshStandardMaterial({ color: "#ff9f1c", emissive: "#ff9f1c", emissiveIntensity: 0.4 }),
    );
    this.world.add(this.marker);
    const trail = new THREE.BufferGeometry();
    trail.setAttribute("position", new THREE.BufferAttribute(new Float32Array(TRAIL_POINTS * 3), 3));
    trail.setDrawRange(0, 0);
    this.trail = new THREE.Line(trail, new THREE.LineBasicMaterial({ color: "#ff9f1c" }));
    this.world.add(this.trail);

    this.orbit = new OrbitControls(this.camera, this.renderer.domElement);
    this.orbit.target.set(0.3, 0.2, -0.1);
    this.orbit.update();
    this.gizmo = new TransformControls(this.camera, this.renderer.domElement);
    this.gizmo.setSize(0.7);
    this.gizmo.addEventListener("dragging-changed", (e) => {
      this.orbit.enabled = !(e as unknown as { value: boolean }).value;
    });
    this.gizmo.addEventListener("objectChange", () => {
      const p = this.marker.position;
      this.onTargetDragged([p.x, p.y, p.z]);
    });
    this.scene.add(this.gizmo.getHelper());

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.renderer.setAnimationLoop(() => this.renderer.render(this.scene, this.camera));
  }

  private resize() {
    const { clientWidth: w, clientHeight: h } = this.container;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  setModel(urdf: string, model: Model) {
    this.urdfText = urdf;
    this.model = model;
    this.ellipsoids.clear();
    for (const e of model.ellipsoids) {
      const mesh = new THREE.Mesh(
        new THREE.SphereGeometry(1, 32, 16),
        new THREE.MeshStandardMaterial({ color: "#6a4c93", transparent: true, opacity: 0.18, depthWrite: false }),
      );
      mesh.scale.set(e.semi_axes[0], e.semi_axes[1], e.semi_axes[2]);
      mesh.position.set(e.center[0], e.center[1], e.center[2]);
      this.ellipsoids.add(mesh);
    }
  }

  setScene(scene: Scene) {
    this.obstacles.clear();
    if (scene.table) {
      const table = new THREE.Mesh(
        new THREE.BoxGeometry(1.8, 1.4, 0.04),
        new THREE.MeshStandardMaterial({ color: "#c8b89a" }),
      );
      table.position.set(0.3, 0.1, scene.table.height - 0.02);
      this.obstacles.add(table);
    }
    for (const b of scene.box) {
      const mesh = new THREE.Mesh(
        new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]),
        new THREE.MeshStandardMaterial({ color: "#8d99ae" }),
      );
      mesh.position.set(b.center[0], b.center[1], b.center[2]);
      this.obstacles.add(mesh);
    }
  }

  /// One arm per lane, coloured by lane.
  setLanes(count: number) {
    for (const arm of this.arms) this.world.remove(arm.robot);
    this.arms.length = 0;
    const loader = new URDFLoader();
    for (let lane = 0; lane < count; lane++) {
      const robot = loader.parse(this.urdfText);
      const materials: THREE.MeshStandardMaterial[] = [];
      robot.traverse((o) => {
        const mesh = o as THREE.Mesh;
        if (!mesh.isMesh) return;
        const material = new THREE.MeshStandardMaterial({
          color: LANE_COLOURS[lane % LANE_COLOURS.length],
          transparent: count > 1,
          opacity: count > 1 ? 0.75 : 1,
        });
        mesh.material = material;
        materials.push(material);
      });
      const spheres: THREE.Object3D[] = [];
      for (const s of this.model?.cover.spheres ?? []) {
        const link = robot.links[s.link];
        if (!link) continue;
        const ball = new THREE.Mesh(
          new THREE.SphereGeometry(s.radius, 20, 12),
          new THREE.MeshBasicMaterial({ color: "#444444", wireframe: true, transparent: true, opacity: 0.35 }),
        );
        ball.position.set(s.center[0], s.center[1], s.center[2]);
        ball.visible = this.showCover;
        link.add(ball);
        spheres.push(ball);
      }
      this.world.add(robot);
      this.arms.push({ robot, materials, spheres });
    }
  }

  setArm(lane: number, q: number[], distance: number | null, collision: boolean) {
    const arm = this.arms[lane];
    if (!arm) return;
    JOINTS.forEach((name, i) => arm.robot.setJointValue(name, q[i]));
    const glow = collision ? "#ff0000" : distance !== null && distance < NEAR_M ? "#ff8c00" : "#000000";
    for (const m of arm.materials) m.emissive.set(glow);
  }

  setTarget(p: number[], recordTrail: boolean) {
    if (!this.gizmoActive()) this.marker.position.set(p[0], p[1], p[2]);
    if (!recordTrail) return;
    this.trailPoints.push(new THREE.Vector3(p[0], p[1], p[2]));
    if (this.trailPoints.length > TRAIL_POINTS) this.trailPoints.shift();
    this.drawTrail();
  }

  clearTrail() {
    this.trailPoints.length = 0;
    this.drawTrail();
  }

  private drawTrail() {
    const position = this.trail.geometry.getAttribute("position") as THREE.BufferAttribute;
    this.trailPoints.forEach((v, i) => position.setXYZ(i, v.x, v.y, v.z));
    position.needsUpdate = true;
    this.trail.geometry.setDrawRange(0, this.trailPoints.length);
    this.trail.geometry.computeBoundingSphere();
  }

  /// The marker as a draggable live target (or not).
  setTeleop(on: boolean) {
    if (on) this.gizmo.attach(this.marker);
    else this.gizmo.detach();
  }

  private gizmoActive(): boolean {
    return this.gizmo.dragging;
  }

  /// The target as it stands in the view (robot frame).
  target(): [number, number, number] {
    const p = this.marker.position;
    return [p.x, p.y, p.z];
  }

  moveTarget(delta: [number, number, number]) {
    this.marker.position.add(new THREE.Vector3(...delta));
  }

  showEllipsoids(on: boolean) {
    this.ellipsoids.visible = on;
  }

  showSphereCover(on: boolean) {
    this.showCover = on;
    for (const arm of this.arms) for (const s of arm.spheres) s.visible = on;
  }
}
