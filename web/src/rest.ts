// The console's REST API as the page calls it: typed replies, the server's error message as the
// thrown Error's, and this page's operator lease on every request that changes the console.

import { json } from "./dom";
import type { Controller, Model, RecordingList, Scene, SessionStatus, TraceInfo, UploadError } from "./protocol";

/// What the page asks a session to be (`POST /api/sessions`).
export interface SessionRequestBody {
  lanes: string[];
  shield: boolean[];
  source: { kind: "live" } | { kind: "trace"; id: string };
  speed: number;
  profile: string;
}

/// An upload's outcome: the stored trace, or where and why the file was refused.
export type UploadOutcome = { ok: true; trace: TraceInfo } | { ok: false; error: UploadError };

export class Rest {
  /// `lease` gives this page's operator lease, when it holds control.
  constructor(private readonly lease: () => string | null) {}

  /// Headers for requests that change the console: this page's lease, when it holds control.
  headers(extra: Record<string, string> = {}): Record<string, string> {
    const lease = this.lease();
    return lease ? { ...extra, "x-operator-lease": lease } : extra;
  }

  private get<T>(path: string): Promise<T> {
    return fetch(path).then((r) => json<T>(r));
  }

  private change<T>(method: "POST" | "PUT", path: string, body?: object): Promise<T> {
    return fetch(path, {
      method,
      headers: this.headers({ "content-type": "application/json" }),
      body: body ? JSON.stringify(body) : "",
    }).then((r) => json<T>(r));
  }

  model = () => this.get<Model>("/api/model");
  scene = () => this.get<Scene>("/api/scene");
  controllers = () => this.get<Controller[]>("/api/controllers");
  traces = () => this.get<TraceInfo[]>("/api/traces");
  recordings = () => this.get<RecordingList>("/api/recordings");
  urdf = () => fetch("/urdf/ur5.urdf").then((r) => r.text());

  startSession = (request: SessionRequestBody) => this.change<SessionStatus>("POST", "/api/sessions", request);
  sessionAction = (id: number, action: string, body?: object) =>
    this.change<SessionStatus>("POST", `/api/sessions/${id}/${action}`, body);
  putScene = (scene: Scene) => this.change<Scene>("PUT", "/api/scene", scene);

  /// The E-STOP for when the websocket is down (open to everyone).
  estop = () => fetch("/api/estop", { method: "POST" });

  async uploadTrace(file: File): Promise<UploadOutcome> {
    const form = new FormData();
    form.append("file", file, file.name);
    const response = await fetch("/api/traces", { method: "POST", body: form, headers: this.headers() });
    const body = await response.json().catch(() => ({ error: { message: `HTTP ${response.status}` } }));
    return response.ok ? { ok: true, trace: body as TraceInfo } : { ok: false, error: body.error as UploadError };
  }
}
