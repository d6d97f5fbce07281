// The 3D view: table, boxes, one UR5 per lane (drawn from the server's URDF with the streamed
// joint angles), the streamed reference p_d with its trail, each lane's tool trail, a metric
// grid and frame triads (x red, y green, z blue, as in RViz), the MPC's ellipsoids and sphere
// cover, a gizmo on the reference for the operator, and one on a box for editing the scene.
//
// Frames: every position the server streams is in the arm's world link (UR's `base`, which
// `base_link` holds turned by π about z). `world` is that frame; each robot model, whose root
// is `base_link`, hangs in it through the inverse of its root→world transform, so that a drawn
// `tool0` is where the server says the tool is. three.js is y-up; `world` is turned −90° about x.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { TransformControls } from "three/examples/jsm/controls/TransformControls.js";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import URDFLoader, { URDFRobot } from "urdf-loader";
import type { Model, Scene, Vec3 } from "./protocol";
import { webglIsAccelerated } from "./dom";
import { Trail, nameTag, stackTags } from "./marks";

/// Lanes are drawn in their controllers' colours, which the server gives (`lane_colours` of a
/// session's status): none of them red or orange, the contact and near-contact glows.
const CONTACT_GLOW = "#ff0000";
const NEAR_GLOW = "#ff8c00";
const JOINTS = [
  "shoulder_pan_joint",
  "shoulder_lift_joint",
  "elbow_joint",
  "wrist_1_joint",
  "wrist_2_joint",
  "wrist_3_joint",
];
/// Below this distance to an obstacle an arm glows (m).
const NEAR_M = 0.05;
/// The sphere cover, when shown; and a sphere whose barrier the shield is acting on, in the
/// shield's cyan (the summary's "shield acting" chip): apart from the proximity glow's orange.
const COVER_MATERIAL = new THREE.MeshBasicMaterial({ color: "#444444", wireframe: true, transparent: true, opacity: 0.35 });
export const SHIELD_COLOUR = "#15aabf";
const CONSTRAINING_MATERIAL = new THREE.MeshBasicMaterial({ color: SHIELD_COLOUR, transparent: true, opacity: 0.6 });
/// One geometry for every constraining sphere, scaled to its radius (none to dispose).
const UNIT_SPHERE = new THREE.SphereGeometry(1, 20, 12);

/// Size of the table drawn under the scene's table plane (m).
const TABLE_SIZE: Vec3 = [1.8, 1.4, 0.04];
const TABLE_CENTRE_XY = [0.3, 0.1];

export type CameraPreset = "iso" | "front" | "side" | "top";

interface Arm {
  holder: THREE.Group;
  robot: URDFRobot;
  materials: THREE.MeshStandardMaterial[];
  /** Its meshes that have loaded, of the URDF's visuals. */
  meshes: number;
  spheres: THREE.Object3D[];
  /** The spheres the shield is acting on this tick, as streamed (world frame). */
  constraining: THREE.Group;
  trail: Trail;
  tool: THREE.Object3D | null;
  /** Its name tag over the tool ("2: mpc"), a sprite of constant size on screen. */
  tag: THREE.Sprite;
  /** It stands exactly where an earlier lane's arm stands: drawn as a wireframe over it. */
  overlaid: boolean;
  /** Where its tool is this tick (world frame), for its tag. */
  toolAt: THREE.Vector3 | null;
}

/// What the view draws, in the world frame: for tests and the readout.
export interface Drawn {
  tools: (Vec3 | null)[];
  /** Per lane, where its name tag is on the page (null when hidden), and whether its arm is
   *  drawn as a wireframe over an earlier lane's in the same place. */
  tags: ([number, number] | null)[];
  overlaid: boolean[];
  /** The box gizmo's handles: which axes a box can be dragged along ("XY": the table's plane). */
  boxHandles: string;
  /** Per lane, the centres of the spheres drawn as constraining the shield's command. */
  constraining: Vec3[][];
  reference: Vec3;
  table: number | null;
  boxes: { name: string; center: Vec3; size: Vec3 }[];
  visible: boolean[];
  /** Per lane, the colour its arm is drawn in (`#rrggbb`). */
  colours: string[];
  /** Per lane, how many of its meshes have loaded. */
  meshes: number[];
  /** The arms are drawn as their primitives, not their meshes. */
  primitives: boolean;
  /** Per visible lane, where points on its arm (its link frames and sphere-cover centres) are
   * drawn on the page, in CSS pixels as `document.elementFromPoint` takes them: what the user
   * sees of the arm, and whether anything covers it. */
  onPage: [number, number][][];
  /** Where the reference's marker (the gizmo's centre) is drawn on the page, in CSS pixels. */
  referenceOnPage: [number, number];
}

function triple(v: THREE.Vector3): Vec3 {
  return [v.x, v.y, v.z];
}

/// How often the view is drawn at most without a GPU (Hz): the rate of the paper's ticks (τs =
/// 50 ms), which the frames came at before the loop ran at the arm's rate.
const SOFTWARE_MAX_FPS = 10;

export class View3d {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera: THREE.PerspectiveCamera;
  /// Something changed since the last frame was drawn.
  private dirty = true;
  /// The least time between two frames drawn (ms), and when the last was.
  private readonly minFrameMs: number;
  private lastDrawnMs = -Infinity;
  /// How long the last frames took to draw (ms), for the page's frame-time figures.
  readonly renderTimes: number[] = [];
  private readonly world = new THREE.Group();
  private readonly obstacles = new THREE.Group();
  private readonly ellipsoids = new THREE.Group();
  private readonly grid: THREE.GridHelper;
  private readonly arms: Arm[] = [];
  /** Draw the URDF's primitives (its collision geometry, what the distance queries check)
   * instead of its meshes. */
  private showPrimitives = false;
  /** Meshes that could not be loaded, with why (the arm is then drawn as its primitives). */
  readonly meshErrors: string[] = [];
  private readonly marker: THREE.Mesh;
  private readonly referenceTrail = new Trail("#ff9f1c");
  private readonly gizmo: TransformControls;
  private readonly boxGizmo: TransformControls;
  private readonly orbit: OrbitControls;
  private urdfText = "";
  private model: Model | null = null;
  private sceneData: Scene = { table: null, box: [] };
  private boxMeshes: THREE.Mesh[] = [];
  private showCover = false;
  private follow = false;
  private editing = false;
  /// Called with the new target (world frame) while the operator drags the reference's gizmo.
  onTargetDragged: (p: Vec3) => void = () => {};
  /// Called with the edited scene when a dragged box is let go.
  onSceneEdited: (scene: Scene) => void = () => {};
  /// Called while a box is dragged, with its centre; `done` when it is let go.
  onBoxDragged: (name: string, center: Vec3, done: boolean) => void = () => {};

  constructor(private readonly container: HTMLElement) {
    // Multisampling only on a GPU: software WebGL (SwiftShader, llvmpipe: a machine without a GPU,
    // a headless browser) pays for it on the CPU — measured here, it alone added 17 ms to each
    // frame of the webcam hand tracker, which shares that CPU (issue 22).
    const accelerated = webglIsAccelerated();
    this.minFrameMs = accelerated ? 0 : 1000 / SOFTWARE_MAX_FPS;
    this.renderer = new THREE.WebGLRenderer({ antialias: accelerated, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    container.appendChild(this.renderer.domElement);
    this.scene.background = new THREE.Color("#f4f5f7");
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
    this.scene.add(new THREE.HemisphereLight("#ffffff", "#888888", 2.0));
    const sun = new THREE.DirectionalLight("#ffffff", 1.5);
    sun.position.set(2, 4, 3);
    this.scene.add(sun);
    this.world.rotation.x = -Math.PI / 2;
    this.scene.add(this.world);
    this.world.add(this.obstacles, this.ellipsoids);
    this.ellipsoids.visible = false;

    // A 2 m grid of 10 cm cells in the table plane, and the world frame's triad.
    this.grid = new THREE.GridHelper(2, 20, "#868e96", "#ced4da");
    this.grid.rotation.x = Math.PI / 2;
    this.grid.position.set(TABLE_CENTRE_XY[0], TABLE_CENTRE_XY[1], 0.001);
    this.world.add(this.grid, new THREE.AxesHelper(0.2));

    this.marker = new THREE.Mesh(
      new THREE.SphereGeometry(0.03, 24, 16),
      new THREE.MeshStandardMaterial({ color: "#ff9f1c", emissive: "#ff9f1c", emissiveIntensity: 0.4 }),
    );
    this.world.add(this.marker, this.referenceTrail.line);

    this.orbit = new OrbitControls(this.camera, this.renderer.domElement);
    this.setCamera("iso");
    this.gizmo = this.transformControls(() => {});
    this.gizmo.addEventListener("objectChange", () => this.onTargetDragged(triple(this.marker.position)));
    this.boxGizmo = this.transformControls((dragging) => {
      if (!dragging) this.boxEdited();
    });
    this.boxGizmo.addEventListener("objectChange", () => this.boxMoved(false));
    // A box is dragged along the table: its x and y handles and the plane between them, no free
    // handle in the camera's plane that would sink it into the table (its height is the scene
    // editor's to set).
    this.boxGizmo.showZ = false;
    this.renderer.domElement.addEventListener("pointerdown", (e) => this.pick(e));

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    // Drawn when something changed (a tick, the camera, a gizmo, a resize), not at the display's
    // rate, and with software WebGL at SOFTWARE_MAX_FPS at most: frames come at up to 60 Hz, and
    // a software rasteriser drawing each would take all of the page's time (and the CPU the hand
    // tracker needs).
    this.orbit.addEventListener("change", () => (this.dirty = true));
    this.renderer.setAnimationLoop((now: number) => {
      if (!this.dirty || now - this.lastDrawnMs < this.minFrameMs) return;
      this.dirty = false;
      this.lastDrawnMs = now;
      if (this.follow) this.followTool();
      const started = performance.now();
      this.renderer.render(this.scene, this.camera);
      this.renderTimes.push(performance.now() - started);
      if (this.renderTimes.length > 600) this.renderTimes.shift();
    });
  }

  private transformControls(onDragging: (dragging: boolean) => void): TransformControls {
    const controls = new TransformControls(this.camera, this.renderer.domElement);
    controls.setSize(0.7);
    // In the world frame's axes, so that red, green and blue are x, y and z as in RViz.
    controls.setSpace("local");
    // Hovering over a handle highlights it: redraw.
    controls.addEventListener("change", () => (this.dirty = true));
    controls.addEventListener("dragging-changed", (e) => {
      const dragging = (e as unknown as { value: boolean }).value;
      this.orbit.enabled = !dragging;
      onDragging(dragging);
    });
    this.scene.add(controls.getHelper());
    return controls;
  }

  private resize() {
    this.dirty = true;
    const { clientWidth: w, clientHeight: h } = this.container;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  /// A world-frame point (z up) in three.js's frame (y up).
  private toThree(p: Vec3): THREE.Vector3 {
    return new THREE.Vector3(p[0], p[2], -p[1]);
  }

  setCamera(preset: CameraPreset) {
    this.dirty = true;
    const target: Vec3 = [0.35, 0.1, 0.15];
    const from: Record<CameraPreset, Vec3> = {
      iso: [1.7, -1.3, 1.2],
      front: [2.0, 0.1, 0.4],
      side: [0.35, -2.0, 0.4],
      top: [0.35, 0.1001, 2.4],
    };
    this.camera.position.copy(this.toThree(from[preset]));
    this.orbit.target.copy(this.toThree(target));
    this.orbit.update();
  }

  /// Keeps the camera's target on lane 0's tool.
  setFollow(on: boolean) {
    this.dirty = true;
    this.follow = on;
  }

  private followTool() {
    const tool = this.arms.find((a) => a.holder.visible)?.tool;
    if (!tool) return;
    const p = tool.getWorldPosition(new THREE.Vector3());
    const shift = p.clone().sub(this.orbit.target);
    this.orbit.target.copy(p);
    this.camera.position.add(shift);
    this.orbit.update();
  }

  /// The camera's forward and right directions, projected on the world's xy plane (unit).
  screenAxes(): { forward: [number, number]; right: [number, number] } {
    const look = this.orbit.target.clone().sub(this.camera.position);
    // three (x, y, z) → world (x, −z, y)
    let fx = look.x;
    let fy = -look.z;
    const n = Math.hypot(fx, fy) || 1;
    fx /= n;
    fy /= n;
    return { forward: [fx, fy], right: [fy, -fx] };
  }

  setModel(urdf: string, model: Model) {
    this.dirty = true;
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
    this.dirty = true;
    this.sceneData = structuredClone(scene);
    this.boxGizmo.detach();
    this.obstacles.clear();
    this.boxMeshes = [];
    if (scene.table) {
      const table = new THREE.Mesh(
        new THREE.BoxGeometry(...TABLE_SIZE),
        new THREE.MeshStandardMaterial({ color: "#c8b89a" }),
      );
      table.position.set(TABLE_CENTRE_XY[0], TABLE_CENTRE_XY[1], scene.table.height - TABLE_SIZE[2] / 2);
      this.obstacles.add(table);
      this.grid.position.z = scene.table.height + 0.001;
    }
    scene.box.forEach((b, i) => {
      const mesh = new THREE.Mesh(
        new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]),
        new THREE.MeshStandardMaterial({ color: "#8d99ae" }),
      );
      mesh.position.set(b.center[0], b.center[1], b.center[2]);
      mesh.userData.box = i;
      this.obstacles.add(mesh);
      this.boxMeshes.push(mesh);
    });
  }

  /// Boxes can be picked and dragged (then the edited scene goes to `onSceneEdited`).
  setEditing(on: boolean) {
    this.dirty = true;
    this.editing = on;
    if (!on) this.boxGizmo.detach();
  }

  private pick(event: PointerEvent) {
    this.dirty = true;
    if (!this.editing || this.boxGizmo.dragging) return;
    const rect = this.renderer.domElement.getBoundingClientRect();
    const pointer = new THREE.Vector2(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
    const ray = new THREE.Raycaster();
    ray.setFromCamera(pointer, this.camera);
    const hit = ray.intersectObjects(this.boxMeshes, false)[0];
    if (hit) this.boxGizmo.attach(hit.object);
  }

  /// The box on the gizmo: its name and drawn centre (mm-rounded).
  private draggedBox(): { index: number; name: string; center: Vec3 } | null {
    const mesh = this.boxGizmo.object as THREE.Mesh | undefined;
    if (!mesh || mesh.userData.box === undefined) return null;
    const index = mesh.userData.box as number;
    const name = this.sceneData.box[index]?.name;
    if (name === undefined) return null;
    const center = [mesh.position.x, mesh.position.y, mesh.position.z].map((v) => Math.round(v * 1000) / 1000) as Vec3;
    return { index, name, center };
  }

  private boxMoved(done: boolean) {
    const dragged = this.draggedBox();
    if (dragged) this.onBoxDragged(dragged.name, dragged.center, done);
  }

  /// Moves the drawn boxes to where the stream has them this tick (all but the one the
  /// operator is dragging, which stays under the pointer).
  setBoxCenters(centers: Vec3[]) {
    this.dirty = true;
    centers.forEach((c, i) => {
      const mesh = this.boxMeshes[i];
      if (!mesh || (this.boxGizmo.dragging && this.boxGizmo.object === mesh)) return;
      mesh.position.set(c[0], c[1], c[2]);
    });
  }

  private boxEdited() {
    this.boxMoved(true);
    const mesh = this.boxGizmo.object as THREE.Mesh | undefined;
    if (!mesh || mesh.userData.box === undefined) return;
    const scene = structuredClone(this.sceneData);
    const box = scene.box[mesh.userData.box as number];
    if (!box) return;
    box.center = [mesh.position.x, mesh.position.y, mesh.position.z].map((v) => Math.round(v * 1000) / 1000) as Vec3;
    this.onSceneEdited(scene);
  }

  /// One arm per lane, each in its lane's colour (its controller's).
  /// One arm per lane, each in its lane's colour (its controller's) and with its name tag
  /// (`labels`, "1: drl").
  setLanes(colours: string[], labels: string[] = []) {
    const count = colours.length;
    this.dirty = true;
    for (const arm of this.arms) {
      this.world.remove(arm.holder, arm.trail.line, arm.constraining, arm.tag);
      // The tag's canvas texture is the arm's own: freed with it.
      arm.tag.material.map?.dispose();
      arm.tag.material.dispose();
    }
    this.arms.length = 0;
    const loader = new URDFLoader();
    loader.parseCollision = true;
    // The shipped URDF's meshes are `meshes/ur5/*.glb`, served under /urdf/.
    loader.workingPath = "/urdf/";
    for (let lane = 0; lane < count; lane++) {
      const colour = colours[lane];
      // One material per arm, its lane's colour, on its meshes and its primitives alike.
      const material = new THREE.MeshStandardMaterial({
        color: colour,
        transparent: count > 1,
        opacity: count > 1 ? 0.75 : 1,
      });
      const materials = [material];
      let arm: Arm | null = null;
      loader.loadMeshCb = (path, _manager, _material, done) => {
        loadMesh(path).then(
          (loaded) => {
            const copy = loaded.clone(true);
            copy.traverse((o) => {
              if ((o as THREE.Mesh).isMesh) (o as THREE.Mesh).material = material;
            });
            done(copy);
            if (arm) arm.meshes += 1;
            this.dirty = true;
          },
          (e: unknown) => {
            this.meshErrors.push(`${path}: ${(e as Error)?.message ?? e}`);
            // The arm stays whole, as its primitives.
            this.showPrimitives = true;
            this.applyPrimitives();
          },
        );
      };
      const robot = loader.parse(this.urdfText);
      robot.traverse((o) => {
        const mesh = o as THREE.Mesh;
        if (mesh.isMesh) mesh.material = material;
      });
      const spheres: THREE.Object3D[] = [];
      for (const s of this.model?.cover.spheres ?? []) {
        const link = robot.links[s.link];
        if (!link) continue;
        const ball = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 20, 12), COVER_MATERIAL);
        ball.position.set(s.center[0], s.center[1], s.center[2]);
        ball.visible = this.showCover;
        link.add(ball);
        spheres.push(ball);
      }
      const constraining = new THREE.Group();
      // The model hangs from its root; the world frame is its `world_link`.
      const holder = new THREE.Group();
      robot.updateMatrixWorld(true);
      const worldLink = this.model ? robot.links[this.model.world_link] : undefined;
      if (worldLink) holder.applyMatrix4(worldLink.matrixWorld.clone().invert());
      holder.add(robot);
      const tool = this.model ? (robot.links[this.model.tool_link] ?? null) : null;
      if (tool) tool.add(new THREE.AxesHelper(0.08));
      const trail = new Trail(colour);
      const tag = nameTag(labels[lane] ?? `${lane + 1}`, colour);
      this.world.add(holder, trail.line, constraining, tag);
      arm = { holder, robot, materials, meshes: 0, spheres, constraining, trail, tool, tag, overlaid: false, toolAt: null };
      this.arms.push(arm);
    }
    this.applyPrimitives();
  }

  /// Shows every arm as its meshes, or as its primitives (the collision geometry).
  showPrimitiveGeometry(on: boolean) {
    this.showPrimitives = on;
    this.applyPrimitives();
  }

  private applyPrimitives() {
    this.dirty = true;
    for (const arm of this.arms) {
      for (const c of Object.values(arm.robot.colliders)) c.visible = this.showPrimitives;
      for (const v of Object.values(arm.robot.visual)) v.visible = !this.showPrimitives;
    }
  }

  setLaneVisible(lane: number, visible: boolean) {
    this.dirty = true;
    const arm = this.arms[lane];
    if (!arm) return;
    arm.holder.visible = visible;
    arm.trail.line.visible = visible;
    arm.constraining.visible = visible;
    arm.tag.visible = visible;
  }

  /// Puts each lane's name tag over its tool, above the highest tool near it and a step higher
  /// for each later lane, so that the tags of arms close together stack instead of covering
  /// each other.
  placeTags() {
    stackTags(this.arms.map((a) => a.toolAt)).forEach((p, lane) => {
      if (p) this.arms[lane].tag.position.copy(p);
    });
  }

  /// Lane `lane`'s arm stands exactly where an earlier lane's does (`over`): drawn as a
  /// wireframe, so that both colours show where one arm would hide the other.
  setOverlaid(lane: number, over: boolean) {
    const arm = this.arms[lane];
    if (!arm || arm.overlaid === over) return;
    this.dirty = true;
    arm.overlaid = over;
    for (const m of arm.materials) m.wireframe = over;
  }

  setArm(lane: number, q: number[], distance: number | null, collision: boolean, trail: boolean) {
    this.dirty = true;
    const arm = this.arms[lane];
    if (!arm) return;
    JOINTS.forEach((name, i) => arm.robot.setJointValue(name, q[i]));
    const glow = collision ? CONTACT_GLOW : distance !== null && distance < NEAR_M ? NEAR_GLOW : "#000000";
    for (const m of arm.materials) m.emissive.set(glow);
    if (arm.tool) {
      this.world.updateMatrixWorld(true);
      const tool = this.world.worldToLocal(arm.tool.getWorldPosition(new THREE.Vector3()));
      arm.toolAt = tool;
      if (trail) arm.trail.push(tool);
    }
  }

  /// The spheres whose barriers bind the lane's command this tick ([x, y, z, r], world frame,
  /// of the shield's own cover), drawn solid in the shield's colour.
  setConstraining(lane: number, spheres: number[][]) {
    this.dirty = true;
    const arm = this.arms[lane];
    if (!arm) return;
    const group = arm.constraining;
    while (group.children.length > spheres.length) group.remove(group.children[group.children.length - 1]);
    while (group.children.length < spheres.length) {
      group.add(new THREE.Mesh(UNIT_SPHERE, CONSTRAINING_MATERIAL));
    }
    spheres.forEach(([x, y, z, r], i) => {
      const ball = group.children[i];
      ball.position.set(x, y, z);
      ball.scale.setScalar(r);
    });
    group.visible = arm.holder.visible;
  }

  /// The reference p_d (world frame), unless the operator is dragging it.
  setTarget(p: Vec3, recordTrail: boolean) {
    this.dirty = true;
    if (!this.gizmo.dragging) this.marker.position.set(p[0], p[1], p[2]);
    if (recordTrail) this.referenceTrail.push(new THREE.Vector3(p[0], p[1], p[2]));
  }

  clearTrails() {
    this.dirty = true;
    this.referenceTrail.clear();
    for (const arm of this.arms) arm.trail.clear();
  }

  /// The reference's gizmo for the operator of a live session (or not).
  setTeleop(on: boolean) {
    this.dirty = true;
    if (on) this.gizmo.attach(this.marker);
    else this.gizmo.detach();
  }

  dragging(): boolean {
    return this.gizmo.dragging;
  }

  /// What is drawn, in the world frame.
  drawn(): Drawn {
    this.world.updateMatrixWorld(true);
    const local = (o: THREE.Object3D) => triple(this.world.worldToLocal(o.getWorldPosition(new THREE.Vector3())));
    const table = this.sceneData.table ? this.obstacles.children[0] : null;
    return {
      tools: this.arms.map((a) => (a.tool ? local(a.tool) : null)),
      constraining: this.arms.map((a) => (a.constraining.visible ? a.constraining.children.map(local) : [])),
      reference: triple(this.marker.position),
      table: table ? table.position.z + TABLE_SIZE[2] / 2 : null,
      boxes: this.boxMeshes.map((m, i) => {
        const size = (m.geometry as THREE.BoxGeometry).parameters;
        return {
          name: this.sceneData.box[i]?.name ?? "",
          center: triple(m.position),
          size: [size.width, size.height, size.depth],
        };
      }),
      visible: this.arms.map((a) => a.holder.visible),
      meshes: this.arms.map((a) => a.meshes),
      primitives: this.showPrimitives,
      colours: this.arms.map((a) => `#${a.materials[0]?.color.getHexString() ?? ""}`),
      onPage: this.arms.map((a) => (a.holder.visible ? this.onPage([...Object.values(a.robot.links), ...a.spheres]) : [])),
      referenceOnPage: this.onPage([this.marker])[0],
      tags: this.arms.map((a) => (a.tag.visible ? this.onPage([a.tag])[0] : null)),
      overlaid: this.arms.map((a) => a.overlaid),
      boxHandles: `${this.boxGizmo.showX ? "X" : ""}${this.boxGizmo.showY ? "Y" : ""}${this.boxGizmo.showZ ? "Z" : ""}`,
    };
  }

  /// Page coordinates (CSS px) of these objects' origins, as drawn by the current camera.
  private onPage(objects: THREE.Object3D[]): [number, number][] {
    const canvas = this.renderer.domElement.getBoundingClientRect();
    this.camera.updateMatrixWorld();
    return objects.map((o) => {
      const ndc = o.getWorldPosition(new THREE.Vector3()).project(this.camera);
      return [canvas.left + ((ndc.x + 1) / 2) * canvas.width, canvas.top + ((1 - ndc.y) / 2) * canvas.height];
    });
  }

  showEllipsoids(on: boolean) {
    this.dirty = true;
    this.ellipsoids.visible = on;
  }

  showSphereCover(on: boolean) {
    this.dirty = true;
    this.showCover = on;
    for (const arm of this.arms) for (const s of arm.spheres) s.visible = on;
  }
}

/// Each mesh file is fetched and parsed once per page; every arm draws a copy.
const meshCache = new Map<string, Promise<THREE.Object3D>>();

function loadMesh(url: string): Promise<THREE.Object3D> {
  let loading = meshCache.get(url);
  if (!loading) {
    loading = new GLTFLoader().loadAsync(url).then((gltf) => gltf.scene);
    meshCache.set(url, loading);
  }
  return loading;
}
