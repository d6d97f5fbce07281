// The console page: connects to the server's websocket, builds the controls, and routes tick
// frames to the 3D view, the plots and the per-lane summary. Every page draws the streamed
// reference p_d; the operator (one client at a time) also gets its gizmo. The live target and
// its inputs are `teleop.ts`'s, the REST calls `rest.ts`'s, the webcam hand `hand/`'s. With a
// token required, open the page as /#token=… or press "Take control"; /#name=… names this page
// to the others.

import "./console.css";
import { button, element, wallClockMs } from "./dom";
import { HandPanel } from "./hand/panel";
import { Messages } from "./messages";
import { Plots } from "./plots";
import type {
  AuthorityMessage,
  ClientMessage,
  Controller,
  Model,
  Scene,
  SceneEvent,
  ServerMessage,
  SessionStatus,
  TickFrame,
} from "./protocol";
import { RecordingsPanel } from "./recordings";
import { Rest } from "./rest";
import { SceneEditor } from "./scene_editor";
import { Summary } from "./summary";
import { Teleop } from "./teleop";
import { type CameraPreset, View3d } from "./view3d";

class Console {
  private socket: WebSocket | null = null;
  private session: SessionStatus | null = null;
  private lanes: string[] = [];
  /// What `/api/controllers` says of each controller: the one source of names and colours.
  private controllers: Controller[] = [];
  private view!: View3d;
  private plots!: Plots;
  private model!: Model;
  private urdf = "";
  private lastFrame: TickFrame | null = null;
  /// The lanes' scene notices last said (see `showSceneNotices`).
  private sceneNotices: (string | null)[] = [];
  private formFilled = false;
  /// This page's operator lease, when it holds control.
  private lease: string | null = null;
  private tokenRequired = false;
  private operatorElsewhere = false;
  private readonly rest = new Rest(() => this.lease);
  private readonly teleop: Teleop = new Teleop({
    view: () => this.view,
    hand: () => this.hand,
    live: () => this.live(),
    mayDrive: () => this.mayDrive(),
    holdsControl: () => this.lease !== null,
    lastFrame: () => this.lastFrame,
    send: (message) => this.send(message),
    say: (text, level) => this.messages.show(text, level),
  });
  private readonly hand: HandPanel = new HandPanel({
    reference: () => this.teleop.moveBase(),
    axes: () => this.view.screenAxes(),
    moveTo: (p, inputAt) => {
      if (!this.live() || !this.mayDrive()) return false;
      if (inputAt === undefined) this.teleop.moveTo(p);
      else this.teleop.moveFromFrame(p, inputAt);
      return true;
    },
    upload: (file) => this.upload(file),
    say: (text, level) => this.messages.show(text, level),
  });
  private readonly messages = new Messages();
  private readonly summary = new Summary();
  private readonly sceneEditor = new SceneEditor();
  private readonly role = element("span", { id: "role", class: "status" }, "viewer");
  private readonly status = element("span", { id: "connection", class: "status" }, "connecting…");
  private readonly sessionLine = element("div", { id: "session-line" }, "");
  private readonly uploadMessage = element("div", { id: "upload-message", role: "status" });
  private readonly traceSelect = element("select", { id: "trace" });
  private readonly liveRadio = element("input", { type: "radio", name: "source", value: "live", id: "source-live" });
  private readonly traceRadio = element("input", { type: "radio", name: "source", value: "trace", id: "source-trace" });
  private readonly seek = element("input", { id: "seek", type: "range", min: "0", max: "40", step: "0.05", value: "0" });
  private readonly speed = element("select", { id: "speed", "aria-label": "speed" });
  private readonly profile = element("select", {
    id: "profile",
    "aria-label": "profile",
    title: "whose cost the controllers optimise: the operator's follows the hand wherever that is safe; the paper's is Table 1's",
  });
  private readonly laneInputs: HTMLSelectElement[] = [];
  /// Per lane: the safety shield under it (on simulated arms; a real arm's is the console's).
  private readonly shieldInputs: HTMLInputElement[] = [];
  private readonly recordings = new RecordingsPanel(this.rest, () => this.session?.recording ?? null);
  private readonly estopButton = button("E-STOP", "estop", () => this.estop());
  /// Across the page under the header's first row while an E-STOP is latched, naming the reset:
  /// on screen wherever the page is scrolled, over none of the view.
  private readonly estopBanner = element(
    "div",
    { id: "estop-banner", role: "alert", hidden: "" },
    element("strong", {}, "E-STOP latched"),
    " — every arm is stopped and stays stopped. ",
    button("Start session", "estop-reset", () => void this.startSession(this.liveRadio.checked)),
    " starts a new one: that is the reset.",
  );
  private startButton: HTMLButtonElement | null = null;

  async start(root: HTMLElement) {
    const [model, scene, controllers, urdf] = await Promise.all([
      this.rest.model(),
      this.rest.scene(),
      this.rest.controllers(),
      this.rest.urdf(),
    ]);
    this.model = model;
    this.urdf = urdf;
    this.controllers = controllers;
    this.summary.setControllers(controllers);
    const viewport = element("div", { id: "viewport" });
    const plotArea = element("div", { id: "plots" });
    const menu = button("☰ Controls", "toggle-controls", () => document.body.classList.toggle("controls-open"));
    root.append(
      element(
        "header",
        {},
        element("h1", {}, "shared-control"),
        this.estopButton,
        this.teleop.hold,
        menu,
        this.status,
        this.role,
        button("Take control", "claim", () => this.claim(true)),
        this.sessionLine,
        this.estopBanner,
      ),
      element("main", {}, this.controls(controllers), viewport),
      this.summary.panel,
      plotArea,
    );
    // Beside the summary, in the page's flow: over nothing (not the plots, not the arms); on a
    // phone it floats beside the hold button (console.css).
    this.summary.panel.append(this.messages.list);
    this.view = new View3d(viewport);
    viewport.append(this.cameraBar());
    this.view.setModel(urdf, model);
    this.view.setScene(scene);
    this.sceneEditor.show(scene);
    this.view.onTargetDragged = (p) => this.teleop.moveTo(p);
    // A dragged box moves in the running session at once (`move_box`); with none running, the
    // edited scene is applied when the box is let go.
    this.view.onSceneEdited = (s) => {
      if (!this.sessionRunning()) void this.applyScene(s);
    };
    this.view.onBoxDragged = (name, center, done) => {
      if (this.sessionRunning()) this.send({ type: "move_box", name, center, done });
    };
    this.sceneEditor.onApply = (s) => void this.applyScene(s);
    this.sceneEditor.onDragging = (on) => this.view.setEditing(on);
    this.summary.onVisibility = (visible) => visible.forEach((v, i) => this.view.setLaneVisible(i, v));
    this.plots = new Plots(plotArea);
    await this.refreshTraces();
    this.connect();
    this.teleop.listen();
    (window as unknown as { consoleState: unknown }).consoleState = this;
  }

  private hashParameter(name: string): string | null {
    return new URLSearchParams(location.hash.slice(1)).get(name);
  }

  /// Asks for control, with the token from the page's address (#token=…) or, when asked to,
  /// from the user, and this page's name (#name=…).
  private claim(ask: boolean) {
    let token = this.hashParameter("token");
    if (!token && ask && this.tokenRequired) token = window.prompt("Operator token");
    if (this.tokenRequired && !token) {
      if (ask) this.messages.show("Take control: an operator token is needed (open the page as /#token=…)", "warning");
      return;
    }
    const name = this.hashParameter("name");
    this.send({ type: "claim", ...(token ? { token } : {}), ...(name ? { name } : {}) });
  }

  private authority(message: AuthorityMessage) {
    const was = this.lease;
    this.lease = message.lease;
    this.tokenRequired = message.token_required;
    this.operatorElsewhere = message.role !== "operator" && message.operator !== null;
    if (message.role === "operator") {
      this.role.textContent = "operator";
      this.role.className = "status ok";
    } else {
      // Nobody drives and no token is asked for: this page may (it takes control as it does).
      this.role.textContent = message.operator
        ? `viewer · ${message.operator} drives`
        : message.token_required
          ? "viewer"
          : "may drive (no token needed)";
      this.role.className = "status";
      if (was) this.messages.show("Control was lost: another client holds it now, or the lease lapsed", "warning");
    }
    this.updateTeleop();
  }

  /// Whether this page may move the target: it holds control, or may take it (no token, nobody else).
  private mayDrive(): boolean {
    return this.lease !== null || (!this.tokenRequired && !this.operatorElsewhere);
  }

  /// A session is running (its arms follow): box drags go to it live.
  private sessionRunning(): boolean {
    const state = this.session?.state;
    return state !== undefined && state !== "finished" && state !== "stopped" && state !== "failed" && !this.session?.estop;
  }

  private live(): boolean {
    return this.session?.source.kind === "live";
  }

  private updateTeleop() {
    this.view?.setTeleop(this.live() && this.mayDrive());
  }

  /// The shield's default as the server states it (`/api/model`), in words under the lanes.
  private shieldNote(): HTMLElement {
    const d = this.model.shield_default;
    const onOff = (on: boolean) => (on ? "on" : "off");
    const text = d.fixed
      ? "The shield is on every lane: on a real arm the console sets it (serve --shield)."
      : `Shield by default: ${onOff(d.live)} for live teleop, ${onOff(d.trace)} for traces (the paper's controllers as they are, as run and eval play them). Choosing the reference resets it.`;
    return element("p", { class: "note", id: "shield-note" }, text);
  }

  /// The lanes' shield boxes at the server's default for the chosen reference; fixed on a real arm.
  private applyShieldDefault() {
    const d = this.model.shield_default;
    const on = this.liveRadio.checked ? d.live : d.trace;
    for (const box of this.shieldInputs) {
      box.checked = on;
      box.disabled = d.fixed;
    }
  }

  private cameraBar(): HTMLElement {
    const follow = element("input", { type: "checkbox", id: "camera-follow" });
    follow.addEventListener("change", () => this.view.setFollow(follow.checked));
    const presets: [string, CameraPreset][] = [["Iso", "iso"], ["Front", "front"], ["Side", "side"], ["Top", "top"]];
    return element(
      "div",
      { id: "camera-bar" },
      ...presets.map(([label, preset]) => button(label, `camera-${preset}`, () => this.view.setCamera(preset), { class: "small" })),
      element("label", {}, follow, " follow tool"),
    );
  }

  private controls(controllers: Controller[]): HTMLElement {
    const lanes = element("fieldset", {}, element("legend", {}, "Lanes (side by side on one reference)"));
    // Which controller each lane starts with is the running session's (`fillForm`): the names
    // and colours are the registry's, from `/api/controllers`.
    [0, 1, 2, 3].forEach((i) => {
      const select = element("select", { id: `lane-${i}`, "aria-label": `lane ${i + 1}` });
      select.append(element("option", { value: "" }, i === 0 ? "(choose)" : "—"));
      for (const c of controllers) {
        select.append(element("option", { value: c.name, title: c.description }, c.name.toUpperCase()));
      }
      // The swatch shows the colour the chosen controller is drawn in.
      const swatch = element("span", { class: "swatch" });
      const paint = () => (swatch.style.background = controllers.find((c) => c.name === select.value)?.colour ?? "transparent");
      select.addEventListener("change", paint);
      paint();
      const shield = element("input", {
        type: "checkbox",
        id: `lane-${i}-shield`,
        title: "the safety shield under this lane: no command takes the arm into the scene",
      });
      lanes.append(element("label", {}, swatch, `Lane ${i + 1} `, select, element("label", { class: "inline" }, shield, " shield")));
      this.laneInputs.push(select);
      this.shieldInputs.push(shield);
    });

    const source = element("fieldset", {}, element("legend", {}, "Reference"));
    this.traceRadio.checked = true;
    const file = element("input", { type: "file", id: "upload", accept: ".csv,.json,text/csv,application/json" });
    file.addEventListener("change", () => {
      const f = file.files?.[0];
      if (f) void this.upload(f);
    });
    const drop = element("div", { id: "drop", class: "drop" }, "Drop a trace file here (CSV t,x,y,z or JSON), or ", file);
    drop.addEventListener("dragover", (e) => {
      e.preventDefault();
      drop.classList.add("over");
    });
    drop.addEventListener("dragleave", () => drop.classList.remove("over"));
    drop.addEventListener("drop", (e) => {
      e.preventDefault();
      drop.classList.remove("over");
      const f = e.dataTransfer?.files?.[0];
      if (f) void this.upload(f);
    });
    for (const [value, label] of [
      ["teleop", "follow the hand (operator)"],
      ["paper", "the paper's cost (Table 1)"],
    ]) {
      this.profile.append(element("option", { value }, label));
    }
    lanes.append(element("label", {}, "Profile ", this.profile), this.shieldNote());
    for (const radio of [this.liveRadio, this.traceRadio]) radio.addEventListener("change", () => this.applyShieldDefault());
    this.applyShieldDefault();
    source.append(
      element("label", {}, this.liveRadio, " Live teleop (gizmo, arrows/PgUp/PgDn, typed target, gamepad)"),
      element("label", {}, this.traceRadio, " Trace ", this.traceSelect),
      drop,
      this.uploadMessage,
    );

    const startButton = button("Start session", "start", () => void this.startSession(this.liveRadio.checked));
    this.startButton = startButton;
    const playback = element(
      "fieldset",
      {},
      element("legend", {}, "Playback"),
      button("Play", "play", () => void this.action("play")),
      button("Pause", "pause", () => void this.action("pause")),
      button("Stop", "stop", () => void this.action("stop")),
    );
    for (const s of ["0.25", "0.5", "1", "2", "4"]) {
      const o = element("option", { value: s }, `${s}×`);
      if (s === "1") o.selected = true;
      this.speed.append(o);
    }
    this.speed.addEventListener("change", () => void this.action("speed", { speed: Number(this.speed.value) }));
    this.seek.addEventListener("change", () => void this.action("seek", { t: Number(this.seek.value) }));
    playback.append(element("label", {}, " speed ", this.speed), element("label", { class: "wide" }, "seek ", this.seek));

    const teleop = this.teleop.panel();

    const view = element("fieldset", {}, element("legend", {}, "Show"));
    const toggle = (label: string, id: string, on: (v: boolean) => void) => {
      const box = element("input", { type: "checkbox", id });
      box.addEventListener("change", () => on(box.checked));
      view.append(element("label", {}, box, ` ${label}`));
    };
    toggle("MPC ellipsoid", "show-ellipsoid", (v) => this.view.showEllipsoids(v));
    toggle("sphere cover", "show-spheres", (v) => this.view.showSphereCover(v));
    toggle("primitives (collision geometry)", "show-primitives", (v) => this.view.showPrimitiveGeometry(v));

    return element("aside", {}, lanes, source, startButton, playback, teleop, this.hand.panel, this.sceneEditor.panel, view, this.recordings.panel);
  }


  private async refreshTraces(select?: string) {
    const traces = await this.rest.traces();
    const chosen = select ?? this.traceSelect.value;
    this.traceSelect.replaceChildren(
      ...traces.map((t) =>
        element(
          "option",
          { value: t.id, title: t.description },
          `${t.name} — ${t.duration_s.toFixed(1)} s — ${t.description}`,
        ),
      ),
    );
    if (chosen && traces.some((t) => t.id === chosen)) this.traceSelect.value = chosen;
  }

  private async upload(file: File) {
    this.uploadMessage.className = "";
    this.uploadMessage.textContent = `uploading ${file.name}…`;
    const outcome = await this.rest.uploadTrace(file);
    if (outcome.ok) {
      const info = outcome.trace;
      this.uploadMessage.className = "ok";
      this.uploadMessage.textContent = `${info.name}: ${info.samples} samples, ${info.duration_s.toFixed(1)} s`;
      await this.refreshTraces(info.id);
    } else {
      const e = outcome.error;
      const where = e.line ? `line ${e.line}${e.column ? `, column ${e.column}` : ""}` : e.sample !== null && e.sample !== undefined ? `sample ${e.sample}` : "";
      const text = `${file.name}${where ? ` (${where})` : ""}: ${e.reason ?? e.message}`;
      this.uploadMessage.className = "error";
      this.uploadMessage.textContent = text;
      this.messages.show(`Upload refused: ${text}. Fix the file and drop it again.`);
    }
  }

  private async startSession(live: boolean) {
    const chosen = this.laneInputs.map((s, i) => ({ name: s.value, shield: this.shieldInputs[i].checked }));
    const picked = chosen.filter((l) => l.name !== "");
    const lanes = picked.map((l) => l.name);
    const shield = picked.map((l) => l.shield);
    if (lanes.length === 0) {
      this.messages.show("Cannot start: choose at least one controller for a lane", "warning");
      return;
    }
    const source = live ? { kind: "live" as const } : { kind: "trace" as const, id: this.traceSelect.value };
    try {
      const status = await this.rest.startSession({
        lanes,
        shield,
        source,
        speed: Number(this.speed.value),
        profile: this.profile.value,
      });
      this.adopt(status);
    } catch (e) {
      const message = (e as Error).message;
      this.messages.show(`Cannot start the session: ${message}`);
      if (/trace/.test(message)) void this.refreshTraces();
    }
  }

  private async action(name: string, body?: object) {
    if (!this.session) return;
    try {
      const status = await this.rest.sessionAction(this.session.id, name, body);
      this.session = status;
    } catch (e) {
      const hint = this.session.estop ? " (after an E-STOP, start a new session)" : "";
      this.messages.show(`${name[0].toUpperCase()}${name.slice(1)} refused: ${(e as Error).message}${hint}`);
    }
  }

  private async applyScene(scene: Scene) {
    try {
      await this.rest.putScene(scene);
    } catch (e) {
      this.messages.show(`Scene refused: ${(e as Error).message}`);
      // Back to the scene the server runs.
      const current = await this.rest.scene().catch(() => null);
      if (current) this.showScene(current);
    }
  }

  private showScene(scene: Scene) {
    this.view.setScene(scene);
    this.sceneEditor.show(scene);
  }

  /// Every page redraws a replaced scene (and the MPC's ellipsoids of it) and says what happened.
  private async sceneChanged(event: SceneEvent) {
    this.showScene(event.scene);
    const model = await this.rest.model().catch(() => null);
    if (model) {
      this.model = model;
      this.view.setModel(this.urdf, model);
    }
    if (event.placed) {
      const placed = event.scene.box.find((b) => b.name === event.placed);
      const at = placed ? ` at (${placed.center.map((c) => c.toFixed(2)).join(", ")}) m` : "";
      this.messages.show(`Box “${event.placed}” placed${at}: the session goes on, and the next one starts with it there`, "info");
      return;
    }
    const what = event.restarted
      ? `session ${event.restarted.id} restarted in it from home`
      : "the stopped session stays stopped; the next session runs in it";
    this.messages.show(`Scene changed (${event.scene.box.length} boxes): ${what}`, "info");
  }

  /// The form shows the running session, as found on first load.
  private fillForm(status: SessionStatus) {
    this.laneInputs.forEach((select, i) => {
      select.value = status.lanes[i] ?? "";
      // Repaints its swatch.
      select.dispatchEvent(new Event("change"));
    });
    if (status.source.kind === "live") this.liveRadio.checked = true;
    else {
      this.traceRadio.checked = true;
      this.traceSelect.value = status.source.id;
    }
    this.applyShieldDefault();
    this.speed.value = String(status.speed);
    if (status.profile) this.profile.value = status.profile;
  }

  /// A new session: arms, plots and trails for its lanes; the target starts at its reference.
  private adopt(status: SessionStatus) {
    if (!this.formFilled) {
      this.fillForm(status);
      this.formFilled = true;
    }
    // The session's first frames may come before the reply that created it: it is adopted
    // once, not drawn afresh (arms, trails, plots) when the reply arrives.
    if (this.session?.id === status.id && this.lanes.length === status.lanes.length) {
      this.session = status;
      return;
    }
    this.session = status;
    this.lanes = status.lanes;
    this.sceneNotices = [];
    this.showEstop(status.estop);
    this.teleop.reset();
    this.view.setLanes(status.lane_colours, status.lanes.map((name, i) => `${i + 1}: ${name}`));
    this.view.clearTrails();
    const lanes = status.lanes.map((name, i) => this.describe(name, status.lane_colours[i]));
    this.summary.reset(lanes, status.lane_colours);
    this.plots.reset(lanes, status.lane_colours);
    this.seek.max = String(status.duration_s ?? 40);
    this.updateTeleop();
    void this.recordings.refresh();
  }

  private connect() {
    const socket = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`);
    this.socket = socket;
    socket.onopen = () => {
      this.status.textContent = "connected";
      this.status.className = "status ok";
      if (location.hash.includes("token=") || location.hash.includes("name=")) this.claim(false);
      // A restarted server has lost its uploads: list what it has.
      void this.refreshTraces();
    };
    socket.onclose = () => {
      this.status.textContent = "disconnected — retrying";
      this.status.className = "status error";
      setTimeout(() => this.connect(), 1000);
    };
    socket.onmessage = (event) => {
      const message = JSON.parse(event.data as string) as ServerMessage;
      if (message.type === "tick") this.tick(message);
      else if (message.type === "session") void this.recordings.refresh();
      else if (message.type === "authority") this.authority(message);
      else if (message.type === "scene") void this.sceneChanged(message);
      else if (message.type === "error") this.messages.show(`Server: ${message.message}`);
      else if (message.type === "clock") this.send({ type: "clock", server_ms: message.server_ms, client_ms: wallClockMs() });
      else if (message.type === "estop") {
        this.showEstop(true);
        this.messages.show("E-STOP latched: every arm holds; start a new session to move again", "warning");
      }
    };
  }

  /// The registry's entry for controller `name` (a name the server did not list is drawn in
  /// its lane's colour, with nothing to plot beyond the common charts).
  private describe(name: string, colour: string): Controller {
    return (
      this.controllers.find((c) => c.name === name) ?? {
        name,
        label: name,
        description: "",
        colour,
        watched: false,
        hands_over: false,
      }
    );
  }

  private send(message: ClientMessage) {
    if (this.socket?.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify(message));
  }

  /// The latched E-STOP as the operator must see it: a red banner across the view that names the
  /// reset, the E-STOP button marked latched, and *Start session* saying that it resets.
  private showEstop(latched: boolean) {
    if (this.estopBanner.hidden !== !latched) this.estopBanner.hidden = !latched;
    this.estopButton.classList.toggle("latched", latched);
    const label = latched ? "E-STOP latched" : "E-STOP";
    if (this.estopButton.textContent !== label) this.estopButton.textContent = label;
    const start = latched ? "Start session (resets the E-STOP)" : "Start session";
    if (this.startButton && this.startButton.textContent !== start) this.startButton.textContent = start;
  }

  /// A learned lane whose scene is not the one its policy was trained in: said once, when the
  /// session starts so or a dragged box makes it so (the lane's badge says it while it lasts).
  private showSceneNotices(status: SessionStatus) {
    const notices = status.lane_notices ?? [];
    notices.forEach((notice, i) => {
      if (notice && notice !== this.sceneNotices[i]) {
        this.messages.show(`Lane ${i + 1} (${status.lanes[i]}): ${notice}.`, "warning");
      }
    });
    this.sceneNotices = [...notices];
  }

  private estop() {
    if (this.socket?.readyState === WebSocket.OPEN) this.send({ type: "estop" });
    else
      void this.rest.estop().catch((e) =>
        this.messages.show(`E-STOP could not reach the server: ${(e as Error).message}`),
      );
  }

  private tick(frame: TickFrame) {
    if (!this.session || frame.session.id !== this.session.id || this.lanes.length !== frame.lanes.length) {
      this.adopt(frame.session);
    }
    this.session = frame.session;
    this.lastFrame = frame;
    this.showEstop(frame.session.estop);
    this.showSceneNotices(frame.session);
    const playing = frame.session.state === "playing" && frame.lanes.some((l) => !l.held);
    // Every page draws the streamed reference; the operator's own move shows until it streams.
    if (!this.teleop.moving()) this.view.setTarget(frame.p_d, playing);
    frame.lanes.forEach((l, i) => {
      this.view.setArm(i, l.q, l.d_o, l.collision, playing);
      this.view.setConstraining(i, l.shield_spheres);
      // An arm exactly where an earlier lane's stands (a hybrid whose policy drives, beside its
      // DRL) would hide it: drawn as a wireframe over it.
      const same = frame.lanes.slice(0, i).some((o) => o.q.every((v, k) => Math.abs(v - l.q[k]) < 1e-6));
      this.view.setOverlaid(i, same);
    });
    this.view.placeTags();
    // Every lane runs in the same scene at the same tick: the first lane's boxes are the scene's.
    if (frame.lanes[0]) this.view.setBoxCenters(frame.lanes[0].box_centers);
    if (playing) this.plots.push(frame);
    this.summary.update(frame);
    const s = frame.session;
    const clock = s.duration_s ? `${s.ref_t.toFixed(1)} / ${s.duration_s.toFixed(1)} s` : `${s.ref_t.toFixed(1)} s`;
    const live = s.source.kind === "live";
    const who = live ? (frame.operator_active ? " · operator active" : " · arms held (no operator holding the dead-man)") : "";
    const recording = s.recording_error
      ? ` · recording failed: ${s.recording_error}`
      : s.recording
        ? ` · recording ${s.recording}`
        : "";
    const phase = s.approaching && s.state === "playing" ? (s.ref_t === 0 ? " · moving to the start" : " · moving to the seek point") : "";
    const profile = s.profile === "paper" ? " · paper's cost" : "";
    this.sessionLine.textContent = `session ${s.id} · ${s.state}${phase}${s.estop ? " (E-STOP)" : ""} · ${clock}${profile}${who}${recording}`;
    if (document.activeElement !== this.seek && s.duration_s) this.seek.value = String(s.ref_t);
    this.teleop.showReference(frame.p_d);
  }

  /// For tests: the headers a request that changes the console goes with (this page's lease).
  headers(extra: Record<string, string> = {}): Record<string, string> {
    return this.rest.headers(extra);
  }

  /// Meshes that could not be loaded, with why.
  meshErrors() {
    return [...this.view.meshErrors];
  }

  /// For tests and the curious: the latest frame, how many ticks were plotted, and what is drawn.
  snapshot() {
    return {
      frame: this.lastFrame,
      plotted: this.plots.points,
      session: this.session,
      drawn: this.view.drawn(),
      renderMs: [...this.view.renderTimes],
      hand: this.hand.last,
    };
  }
}

const root = document.getElementById("app");
if (root) {
  new Console().start(root).catch((e) => {
    root.textContent = `The console could not start: ${(e as Error).message}`;
  });
}
