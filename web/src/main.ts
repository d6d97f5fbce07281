// The console page: connects to the server, builds the controls, and routes tick frames to the
// 3D view, the plots and the per-lane summary. Teleoperation: drag the orange target's gizmo,
// use the arrow keys (x, y) and PageUp/PageDown (z), or a gamepad; heartbeats go out every
// 100 ms while a live session runs, so closing the tab stops the arm. One client at a time is
// the operator: with a token required, open the page as /#token=… or press "Take control".

import "./console.css";
import { Plots } from "./plots";
import type {
  Controller,
  AuthorityMessage,
  Model,
  RecordingList,
  Scene,
  ServerMessage,
  SessionStatus,
  TickFrame,
  TraceInfo,
  UploadError,
} from "./protocol";
import { LANE_COLOURS, View3d } from "./view3d";

const KEY_STEP_M = 0.01;
const GAMEPAD_SPEED_M_S = 0.25;
const HEARTBEAT_MS = 100;

function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

async function json<T>(response: Response): Promise<T> {
  const body = await response.json();
  if (!response.ok) throw new Error(body?.error?.message ?? `HTTP ${response.status}`);
  return body as T;
}

class Console {
  private socket: WebSocket | null = null;
  private session: SessionStatus | null = null;
  private lanes: string[] = [];
  private view!: View3d;
  private plots!: Plots;
  private model!: Model;
  private lastFrame: TickFrame | null = null;
  /// This page's operator lease, when it holds control.
  private lease: string | null = null;
  private tokenRequired = false;
  private readonly role = element("span", { id: "role", class: "status" }, "viewer");
  private readonly status = element("span", { id: "connection", class: "status" }, "connecting…");
  private readonly sessionLine = element("div", { id: "session-line" }, "");
  private readonly summary = element("tbody", { id: "summary" });
  private readonly uploadMessage = element("div", { id: "upload-message", role: "status" });
  private readonly traceSelect = element("select", { id: "trace" });
  private readonly seek = element("input", { id: "seek", type: "range", min: "0", max: "40", step: "0.05", value: "0" });
  private readonly laneInputs: HTMLSelectElement[] = [];
  private readonly recordings = element("ul", { id: "recordings" });
  private readonly recordingHint = element("p", { id: "recording-hint", class: "hint" });

  async start(root: HTMLElement) {
    const [model, scene, controllers, urdf] = await Promise.all([
      fetch("/api/model").then((r) => json<Model>(r)),
      fetch("/api/scene").then((r) => json<Scene>(r)),
      fetch("/api/controllers").then((r) => json<Controller[]>(r)),
      fetch("/urdf/ur5.urdf").then((r) => r.text()),
    ]);
    this.model = model;
    const viewport = element("div", { id: "viewport" });
    const plotArea = element("div", { id: "plots" });
    root.append(
      element(
        "header",
        {},
        element("h1", {}, "shared-control"),
        this.status,
        this.role,
        this.button("Take control", "claim", () => this.claim(true)),
        this.sessionLine,
        this.button("E-STOP", "estop", () => this.send({ type: "estop" })),
      ),
      element("main", {}, this.controls(controllers), viewport),
      plotArea,
    );
    this.view = new View3d(viewport);
    this.view.setModel(urdf, model);
    this.view.setScene(scene);
    this.view.onTargetDragged = (p) => this.sendTarget(p);
    this.plots = new Plots(plotArea);
    await this.refreshTraces();
    this.connect();
    this.teleopInputs();
    (window as unknown as { consoleState: unknown }).consoleState = this;
  }

  /// Headers for requests that change the console: this page's lease, when it holds control.
  private headers(extra: Record<string, string> = {}): Record<string, string> {
    return this.lease ? { ...extra, "x-operator-lease": this.lease } : extra;
  }

  /// Asks for control, with the token from the page's address (#token=…) or, when asked to,
  /// from the user.
  private claim(ask: boolean) {
    let token = new URLSearchParams(location.hash.slice(1)).get("token");
    if (!token && ask && this.tokenRequired) token = window.prompt("Operator token");
    if (this.tokenRequired && !token) return;
    this.send(token ? { type: "claim", token } : { type: "claim" });
  }

  private authority(message: AuthorityMessage) {
    this.lease = message.lease;
    this.tokenRequired = message.token_required;
    if (message.role === "operator") {
      this.role.textContent = "operator";
      this.role.className = "status ok";
    } else {
      this.role.textContent = message.operator ? `viewer · ${message.operator} drives` : "viewer";
      this.role.className = "status";
    }
  }

  private button(label: string, id: string, onClick: () => void): HTMLButtonElement {
    const b = element("button", { id, type: "button" }, label);
    b.addEventListener("click", onClick);
    return b;
  }

  private controls(controllers: Controller[]): HTMLElement {
    const lanes = element("fieldset", {}, element("legend", {}, "Lanes (side by side on one reference)"));
    ["drl", "mpc", "", ""].forEach((initial, i) => {
      const select = element("select", { id: `lane-${i}`, "aria-label": `lane ${i + 1}` });
      select.append(element("option", { value: "" }, i === 0 ? "(choose)" : "—"));
      for (const c of controllers) {
        const option = element("option", { value: c.name, title: c.description }, c.name.toUpperCase());
        if (c.name === initial) option.selected = true;
        select.append(option);
      }
      const swatch = element("span", { class: "swatch" });
      swatch.style.background = LANE_COLOURS[i];
      lanes.append(element("label", {}, swatch, `Lane ${i + 1} `, select));
      this.laneInputs.push(select);
    });

    const source = element("fieldset", {}, element("legend", {}, "Reference"));
    const liveRadio = element("input", { type: "radio", name: "source", value: "live", id: "source-live" });
    const traceRadio = element("input", { type: "radio", name: "source", value: "trace", id: "source-trace" });
    traceRadio.checked = true;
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
    source.append(
      element("label", {}, liveRadio, " Live teleop (drag the orange target, arrows/PgUp/PgDn, gamepad)"),
      element("label", {}, traceRadio, " Trace ", this.traceSelect),
      drop,
      this.uploadMessage,
    );

    const startButton = this.button("Start session", "start", () => void this.startSession(liveRadio.checked));
    const playback = element(
      "fieldset",
      {},
      element("legend", {}, "Playback"),
      this.button("Play", "play", () => void this.action("play")),
      this.button("Pause", "pause", () => void this.action("pause")),
      this.button("Stop", "stop", () => void this.action("stop")),
    );
    const speed = element("select", { id: "speed", "aria-label": "speed" });
    for (const s of ["0.25", "0.5", "1", "2", "4"]) {
      const o = element("option", { value: s }, `${s}×`);
      if (s === "1") o.selected = true;
      speed.append(o);
    }
    speed.addEventListener("change", () => void this.action("speed", { speed: Number(speed.value) }));
    this.seek.addEventListener("change", () => void this.action("seek", { t: Number(this.seek.value) }));
    playback.append(element("label", {}, " speed ", speed), element("label", { class: "wide" }, "seek ", this.seek));

    const view = element("fieldset", {}, element("legend", {}, "Show"));
    const toggle = (label: string, id: string, on: (v: boolean) => void) => {
      const box = element("input", { type: "checkbox", id });
      box.addEventListener("change", () => on(box.checked));
      view.append(element("label", {}, box, ` ${label}`));
    };
    toggle("MPC ellipsoid", "show-ellipsoid", (v) => this.view.showEllipsoids(v));
    toggle("sphere cover", "show-spheres", (v) => this.view.showSphereCover(v));

    const table = element(
      "table",
      { id: "summary-table" },
      element(
        "thead",
        {},
        element(
          "tr",
          {},
          ...["lane", "J_n", "Ĵ_n", "collisions", "min d_O", "RMSE", "compute mean/max"].map((h) =>
            element("th", {}, h),
          ),
        ),
      ),
      this.summary,
    );
    const recordings = element(
      "section",
      { id: "recordings-panel" },
      element("h2", {}, "Recordings ", this.button("refresh", "refresh-recordings", () => void this.refreshRecordings())),
      this.recordingHint,
      this.recordings,
    );
    return element(
      "aside",
      {},
      lanes,
      source,
      startButton,
      playback,
      view,
      element("h2", {}, "Summary"),
      table,
      recordings,
    );
  }

  /// The server's session recordings: a download link and the command that opens each one in
  /// the Rerun viewer.
  private async refreshRecordings() {
    let list: RecordingList;
    try {
      list = await fetch("/api/recordings").then((r) => json<RecordingList>(r));
    } catch (e) {
      this.recordingHint.textContent = `cannot list recordings: ${(e as Error).message}`;
      return;
    }
    if (!list.enabled) {
      this.recordingHint.textContent = list.message ?? "sessions are not recorded";
      this.recordings.replaceChildren();
      return;
    }
    this.recordingHint.textContent = `Every session is recorded in ${list.dir}/. Open one in ${list.viewer}:`;
    const current = this.session?.recording;
    this.recordings.replaceChildren(
      ...list.recordings.slice(0, 10).map((r) =>
        element(
          "li",
          { "data-name": r.name },
          element("a", { href: r.url, download: r.name }, r.name),
          ` ${(r.bytes / 1024).toFixed(0)} KiB${r.name === current ? " (this session, still recording)" : ""}`,
          element("code", {}, r.open_command),
        ),
      ),
    );
  }

  private async refreshTraces(select?: string) {
    const traces = await fetch("/api/traces").then((r) => json<TraceInfo[]>(r));
    this.traceSelect.replaceChildren(
      ...traces.map((t) => element("option", { value: t.id }, `${t.name} — ${t.duration_s.toFixed(1)} s`)),
    );
    if (select) this.traceSelect.value = select;
  }

  private async upload(file: File) {
    this.uploadMessage.className = "";
    this.uploadMessage.textContent = `uploading ${file.name}…`;
    const form = new FormData();
    form.append("file", file, file.name);
    const response = await fetch("/api/traces", { method: "POST", body: form, headers: this.headers() });
    const body = await response.json();
    if (response.ok) {
      const info = body as TraceInfo;
      this.uploadMessage.className = "ok";
      this.uploadMessage.textContent = `${info.name}: ${info.samples} samples, ${info.duration_s.toFixed(1)} s`;
      await this.refreshTraces(info.id);
    } else {
      const e = body.error as UploadError;
      const where = e.line ? `line ${e.line}${e.column ? `, column ${e.column}` : ""}` : e.sample !== null && e.sample !== undefined ? `sample ${e.sample}` : "";
      this.uploadMessage.className = "error";
      this.uploadMessage.textContent = `${file.name}${where ? ` (${where})` : ""}: ${e.reason ?? e.message}`;
    }
  }

  private async startSession(live: boolean) {
    const lanes = this.laneInputs.map((s) => s.value).filter((v) => v !== "");
    if (lanes.length === 0) {
      this.sessionLine.textContent = "choose at least one controller";
      return;
    }
    const source = live ? { kind: "live" } : { kind: "trace", id: this.traceSelect.value };
    try {
      const status = await fetch("/api/sessions", {
        method: "POST",
        headers: this.headers({ "content-type": "application/json" }),
        body: JSON.stringify({ lanes, source, speed: 1 }),
      }).then((r) => json<SessionStatus>(r));
      this.adopt(status);
    } catch (e) {
      this.sessionLine.textContent = `cannot start: ${(e as Error).message}`;
    }
  }

  private async action(name: string, body?: object) {
    if (!this.session) return;
    try {
      const status = await fetch(`/api/sessions/${this.session.id}/${name}`, {
        method: "POST",
        headers: this.headers({ "content-type": "application/json" }),
        body: body ? JSON.stringify(body) : "",
      }).then((r) => json<SessionStatus>(r));
      this.session = status;
    } catch (e) {
      this.sessionLine.textContent = (e as Error).message;
    }
  }

  /// A new session: arms, plots and trail for its lanes.
  private adopt(status: SessionStatus) {
    this.session = status;
    this.lanes = status.lanes;
    this.view.setLanes(status.lanes.length);
    this.view.setTeleop(status.source.kind === "live");
    this.view.clearTrail();
    this.plots.reset(status.lanes, this.model.period_s);
    this.seek.max = String(status.duration_s ?? 40);
    void this.refreshRecordings();
  }

  private connect() {
    const socket = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`);
    this.socket = socket;
    socket.onopen = () => {
      this.status.textContent = "connected";
      this.status.className = "status ok";
      if (location.hash.includes("token=")) this.claim(false);
    };
    socket.onclose = () => {
      this.status.textContent = "disconnected — retrying";
      this.status.className = "status error";
      setTimeout(() => this.connect(), 1000);
    };
    socket.onmessage = (event) => {
      const message = JSON.parse(event.data as string) as ServerMessage;
      if (message.type === "tick") this.tick(message);
      else if (message.type === "session") void this.refreshRecordings();
      else if (message.type === "authority") this.authority(message);
      else if (message.type === "error") this.sessionLine.textContent = `server: ${message.message}`;
      else if (message.type === "estop") this.sessionLine.textContent = "E-STOP latched: every arm holds; start a new session to move again";
    };
  }

  private send(message: object) {
    if (this.socket?.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify(message));
  }

  private sendTarget(p: [number, number, number]) {
    this.send({ type: "target", p });
  }

  private tick(frame: TickFrame) {
    if (!this.session || frame.session.id !== this.session.id || this.lanes.length !== frame.lanes.length) {
      this.adopt(frame.session);
    }
    this.session = frame.session;
    this.lastFrame = frame;
    const live = frame.session.source.kind === "live";
    // While teleoperating, the view's target is the truth; otherwise the server's reference.
    if (!live) this.view.setTarget(frame.p_d, frame.session.state === "playing");
    else if (frame.lanes.some((l) => !l.held)) this.view.setTarget(this.view.target(), true);
    frame.lanes.forEach((l, i) => this.view.setArm(i, l.q, l.d_o, l.collision));
    if (frame.session.state === "playing" && frame.lanes.some((l) => !l.held)) this.plots.push(frame);
    const s = frame.session;
    const clock = s.duration_s ? `${s.ref_t.toFixed(1)} / ${s.duration_s.toFixed(1)} s` : `${s.ref_t.toFixed(1)} s`;
    const who = live ? (frame.operator_active ? " · operator active" : " · operator away: arms held") : "";
    const recording = s.recording_error
      ? ` · recording failed: ${s.recording_error}`
      : s.recording
        ? ` · recording ${s.recording}`
        : "";
    this.sessionLine.textContent = `session ${s.id} · ${s.state}${s.estop ? " (E-STOP)" : ""} · ${clock}${who}${recording}`;
    if (document.activeElement !== this.seek && s.duration_s) this.seek.value = String(s.ref_t);
    this.summary.replaceChildren(
      ...frame.lanes.map((l, i) =>
        element(
          "tr",
          { "data-lane": String(i), "data-q": l.q.map((v) => v.toFixed(4)).join(",") },
          element("td", { style: `color:${LANE_COLOURS[i]}` }, `${i + 1}: ${l.controller}${l.error ? ` (${l.error})` : ""}`),
          element("td", {}, l.J_n.toFixed(0)),
          element("td", {}, l.J_hat_n.toFixed(0)),
          element("td", {}, String(l.collision_steps)),
          element("td", {}, l.min_distance_m === null ? "–" : `${(l.min_distance_m * 1000).toFixed(0)} mm`),
          element("td", {}, `${(l.tracking_rmse_m * 1000).toFixed(0)} mm`),
          element("td", {}, `${l.compute_us.toFixed(0)} / ${l.compute_max_us.toFixed(0)} µs`),
        ),
      ),
    );
  }

  /// Keys, gamepad and heartbeats for live sessions.
  private teleopInputs() {
    const live = () => this.session?.source.kind === "live";
    window.addEventListener("keydown", (e) => {
      if (!live() || (e.target as HTMLElement)?.tagName === "INPUT") return;
      const d: Record<string, [number, number, number]> = {
        ArrowUp: [KEY_STEP_M, 0, 0],
        ArrowDown: [-KEY_STEP_M, 0, 0],
        ArrowLeft: [0, KEY_STEP_M, 0],
        ArrowRight: [0, -KEY_STEP_M, 0],
        PageUp: [0, 0, KEY_STEP_M],
        PageDown: [0, 0, -KEY_STEP_M],
      };
      const delta = d[e.key];
      if (!delta) return;
      e.preventDefault();
      this.view.moveTarget(delta);
      this.sendTarget(this.view.target());
    });
    let last = performance.now();
    setInterval(() => {
      const now = performance.now();
      const dt = (now - last) / 1000;
      last = now;
      // Heartbeats keep this page's lease (and a live session's arms) alive. A viewer's would
      // only be refused; without a token, a live session's take control.
      const beat = this.lease !== null || (live() && !this.tokenRequired);
      if (beat && document.visibilityState === "visible") this.send({ type: "heartbeat" });
      if (!live()) return;
      const pad = navigator.getGamepads?.().find((g) => g);
      if (!pad) return;
      const dead = (v: number) => (Math.abs(v) < 0.15 ? 0 : v);
      const [lx, ly, , ry] = pad.axes.map(dead);
      if (lx || ly || ry) {
        const v = GAMEPAD_SPEED_M_S * dt;
        this.view.moveTarget([-ly * v, -lx * v, -ry * v]);
        this.sendTarget(this.view.target());
      }
    }, HEARTBEAT_MS);
  }

  /// For tests and the curious: the latest frame and how many ticks were plotted.
  snapshot() {
    return { frame: this.lastFrame, plotted: this.plots.points, session: this.session };
  }
}

const root = document.getElementById("app");
if (root) {
  new Console().start(root).catch((e) => {
    root.textContent = `The console could not start: ${(e as Error).message}`;
  });
}
