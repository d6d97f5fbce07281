// The per-lane summary over the 3D view: each lane's figures so far, its latency strip, its
// show/solo switches, the live readout of the reference and the tools, and the table as CSV or JSON.

import { button, download, element } from "./dom";
import { LatencyStrip, STAGES } from "./latency_strip";
import type { Controller, LaneFrame, TickFrame, Vec3 } from "./protocol";

const HEADERS = ["lane", "show", "J_n", "Ĵ_n", "contacts", "min d_O", "RMSE", "lag median / p90", "stalled", "compute mean / max", "latency"];

function mm(v: number | null): string {
  return v === null ? "–" : `${(v * 1000).toFixed(0)} mm`;
}

function position(p: Vec3): string {
  return p.map((v) => v.toFixed(3)).join(", ");
}

/// What a lane's arm does this tick, as its status chip says it: failed, stopped (held: no
/// operator on the dead-man, an E-STOP, a session not playing), held back by the shield (no
/// motion towards the reference was safe), the shield acting (it changed a command), or driving
/// (the controller's commands reach the arm as they are).
function laneStatus(l: LaneFrame): { key: string; text: string; title: string } {
  if (l.error) return { key: "failed", text: "failed", title: l.error };
  if (l.held) return { key: "stopped", text: "stopped", title: "the arm holds: no operator on the dead-man, an E-STOP, or the session is not playing" };
  const shield = l.intervention;
  if (shield?.held_back) {
    return { key: "held-back", text: "held back by the shield", title: "no motion towards the reference was safe during this tick" };
  }
  if (shield && shield.modified > 0) {
    const title = `${shield.modified} of ${shield.checks} commands changed this tick, the largest by ${shield.correction_max.toFixed(2)} rad/s`;
    return { key: "shield", text: "shield acting", title };
  }
  return { key: "driving", text: "driving", title: "the controller's commands reach the arm as they are" };
}

/// A learned lane's badges: a scene its policy was not trained in (`notice` says how it differs),
/// out of distribution (the policy's score above its monitor's threshold), and for a hybrid who
/// commands, in the colour of the controller that does, and the share of ticks the MPC had.
function watchBadges(
  l: LaneFrame,
  i: number,
  controller: Controller | undefined,
  palette: Map<string, string>,
  notice: string | null,
): HTMLElement[] {
  const badges: HTMLElement[] = [];
  if (notice) {
    badges.push(element("span", { class: "badge untrained-scene", "data-scene-notice": String(i), title: notice }, "untrained scene"));
  }
  const w = l.watch;
  if (!w) return badges;
  if (w.ood_score !== null && w.threshold !== null && w.ood_score > w.threshold) {
    badges.push(
      element(
        "span",
        { class: "badge ood", "data-ood": String(i), title: `score ${w.ood_score.toFixed(2)} > ${w.threshold.toFixed(2)}` },
        "out of distribution",
      ),
    );
  }
  if (w.failure_score !== null && w.failure_threshold !== null && w.failure_score > w.failure_threshold) {
    badges.push(
      element(
        "span",
        {
          class: "badge failure",
          "data-failure": String(i),
          title: `failure score ${w.failure_score.toFixed(2)} > ${w.failure_threshold.toFixed(2)}: the policy is predicted to fail within 0.5 s`,
        },
        "failure predicted",
      ),
    );
  }
  if (controller?.hands_over) {
    const share = l.steps > 0 ? (100 * l.handed_over_steps) / l.steps : 0;
    const colour = palette.get(w.in_charge === "mpc" ? "mpc" : "drl") ?? "#6c757d";
    badges.push(
      element(
        "span",
        {
          class: `badge in-charge ${w.in_charge}`,
          "data-in-charge": String(i),
          style: `background:${colour}`,
          title: `${share.toFixed(0)} % of ticks by the MPC`,
        },
        w.in_charge === "mpc" ? "MPC in charge" : "policy in charge",
      ),
    );
  }
  return badges;
}

/// One lane's row of the summary, kept across ticks.
interface LaneRow {
  tr: HTMLElement;
  label: HTMLElement;
  status: HTMLElement;
  badges: HTMLElement;
  show: HTMLInputElement;
  cells: Record<"j_n" | "j_hat_n" | "contacts" | "min_d_o" | "rmse" | "lag" | "stalled" | "compute", HTMLElement>;
  latency: LatencyStrip;
}

/// Sets `node`'s text only when it changes (a tick that changes nothing touches nothing).
function setText(node: HTMLElement, text: string) {
  if (node.textContent !== text) node.textContent = text;
}

export class Summary {
  readonly panel: HTMLElement;
  private readonly body = element("tbody", { id: "summary" });
  private readonly readout = element("div", { id: "readout" });
  private visible: boolean[] = [];
  private colours: string[] = [];
  private lanes: Controller[] = [];
  /// Every controller's colour, by name: a hybrid's badge is drawn in the colour of who drives.
  private palette = new Map<string, string>();
  private last: TickFrame | null = null;
  /// Called when a lane is shown or hidden.
  onVisibility: (visible: boolean[]) => void = () => {};

  constructor() {
    const table = element(
      "table",
      { id: "summary-table" },
      element("thead", {}, element("tr", {}, ...HEADERS.map((h) => element("th", {}, h)))),
      this.body,
    );
    // The latency strips' colours, once for every lane.
    const legend = element(
      "div",
      { id: "latency-legend" },
      "latency: ",
      ...STAGES.map((s) => element("span", { class: "stage" }, element("i", { style: `background:${s.colour}` }), s.name)),
    );
    // Folded on a phone, where its columns are wider than the screen; open elsewhere.
    const fold = element("details", { id: "hud-fold" }, element("summary", {}, "Summary"), table, legend);
    fold.open = !window.matchMedia("(max-width: 700px)").matches;
    this.panel = element(
      "section",
      { id: "hud", "aria-label": "summary" },
      fold,
      element(
        "div",
        { class: "side" },
        this.readout,
        element(
          "div",
          { class: "row" },
          button("CSV", "summary-csv", () => this.export("csv")),
          button("JSON", "summary-json", () => this.export("json")),
        ),
      ),
    );
  }

  /// The controllers the server offers (`/api/controllers`), for their colours.
  setControllers(controllers: Controller[]) {
    this.palette = new Map(controllers.map((c) => [c.name, c.colour]));
  }

  /// A new session whose lanes run these controllers (as `/api/controllers` describes them) in
  /// these colours.
  reset(lanes: Controller[], colours: string[]) {
    this.lanes = lanes;
    this.colours = colours;
    this.visible = colours.map(() => true);
    this.last = null;
    this.rows_ = [];
    this.body.replaceChildren();
  }

  private setVisible(visible: boolean[]) {
    this.visible = visible;
    this.onVisibility(visible);
    if (this.last) this.update(this.last);
  }

  /// The lanes' rows: built once per session, then only their values change, so that *show*,
  /// *solo* and everything else in the table stay the same elements under the pointer.
  private rows_: LaneRow[] = [];
  private readoutLines: HTMLElement[] = [];

  private buildRows(count: number) {
    this.rows_ = Array.from({ length: count }, (_, i) => {
      const show = element("input", { type: "checkbox", "aria-label": `show lane ${i + 1}`, "data-show": String(i) });
      show.addEventListener("change", () => this.setVisible(this.visible.map((v, j) => (j === i ? show.checked : v))));
      const solo = button("solo", `solo-${i}`, () => this.setVisible(this.visible.map((_, j) => j === i)), {
        class: "small",
      });
      const label = element("span", {});
      const status = element("span", { class: "chip", "data-status": String(i) });
      const badges = element("span", { class: "badges" });
      const cell = (attributes: Record<string, string> = {}) => element("td", attributes);
      const cells = {
        j_n: cell(),
        j_hat_n: cell(),
        contacts: cell(),
        min_d_o: cell(),
        rmse: cell(),
        lag: cell({ "data-lag": String(i), title: "‖p_e − p_d‖ once the reference has been 10 cm from every obstacle for 1 s" }),
        stalled: cell({ "data-stalled": String(i), title: "time the tool stood still more than 5 cm from a reference in free space" }),
        compute: cell(),
      };
      const latency = new LatencyStrip(i);
      const tr = element(
        "tr",
        { "data-lane": String(i) },
        element("td", { style: `color:${this.colours[i] ?? "inherit"}` }, label, status, badges),
        element("td", {}, show, solo),
        ...Object.values(cells),
        latency.cell,
      );
      return { tr, label, status, badges, show, cells, latency };
    });
    this.body.replaceChildren(...this.rows_.map((r) => r.tr));
  }

  update(frame: TickFrame) {
    this.last = frame;
    if (this.rows_.length !== frame.lanes.length || this.body.children.length !== frame.lanes.length) {
      this.buildRows(frame.lanes.length);
    }
    frame.lanes.forEach((l, i) => {
      const r = this.rows_[i];
      r.tr.dataset.q = l.q.map((v) => v.toFixed(4)).join(",");
      setText(r.label, `${i + 1}: ${l.controller}${l.shielded ? " +shield" : ""}${l.error ? ` (${l.error})` : ""}`);
      const status = laneStatus(l);
      if (r.status.dataset.state !== status.key) {
        r.status.dataset.state = status.key;
        r.status.className = `chip ${status.key}`;
        r.status.textContent = status.text;
      }
      if (r.status.title !== status.title) r.status.title = status.title;
      // The badges carry the score of the tick in their titles: drawn afresh, nothing to click.
      const notice = frame.session.lane_notices?.[i] ?? null;
      r.badges.replaceChildren(...watchBadges(l, i, this.lanes[i], this.palette, notice));
      r.show.checked = this.visible[i] ?? true;
      const c = r.cells;
      setText(c.j_n, l.J_n.toFixed(0));
      setText(c.j_hat_n, l.J_hat_n.toFixed(0));
      setText(c.contacts, String(l.contact_events));
      c.contacts.title = `${l.collision_steps} ticks in contact`;
      setText(c.min_d_o, mm(l.min_distance_m));
      setText(c.rmse, mm(l.tracking_rmse_m));
      setText(
        c.lag,
        l.free_space_lag_median_m === null ? "–" : `${mm(l.free_space_lag_median_m)} / ${mm(l.free_space_lag_p90_m)}`,
      );
      setText(c.stalled, `${l.stalled_s.toFixed(1)} s`);
      setText(c.compute, `${l.compute_mean_us.toFixed(0)} / ${l.compute_max_us.toFixed(0)} µs`);
      r.latency.update(l.latency ?? null);
    });
    if (this.readoutLines.length !== frame.lanes.length + 1) {
      this.readoutLines = [
        element("div", { id: "readout-reference" }),
        ...frame.lanes.map((_, i) => element("div", { "data-tool": String(i) })),
      ];
      this.readout.replaceChildren(...this.readoutLines);
    }
    setText(this.readoutLines[0], `p_d: ${position(frame.p_d)} m`);
    frame.lanes.forEach((l, i) => {
      const e = Math.hypot(l.p_e[0] - frame.p_d[0], l.p_e[1] - frame.p_d[1], l.p_e[2] - frame.p_d[2]);
      // Live: how long the latest target took from the page's input (where it stamped it) and
      // from the server to the arm's link, by stage.
      const w = l.latency;
      const input = w?.input_to_server_ms;
      const from = w && input !== null && input !== undefined ? ` · input→link ${(input + w.total_ms).toFixed(1)} ms (input→server ${input.toFixed(1)})` : "";
      const way = w
        ? `${from} · target→link ${w.total_ms.toFixed(1)} ms (tick ${w.target_to_tick_ms.toFixed(1)}, lane ${w.tick_to_lane_ms.toFixed(1)}, controller ${w.controller_ms.toFixed(1)}, link ${w.link_ms.toFixed(1)}) · link→arm ${w.link_to_arm_ms.toFixed(1)} ms`
        : "";
      setText(this.readoutLines[i + 1], `tool ${i + 1}: ${position(l.p_e)} m · |e| ${mm(e)}${way}`);
    });
  }

  private rows(): Record<string, unknown>[] {
    return (this.last?.lanes ?? []).map((l: LaneFrame, i) => ({
      lane: i + 1,
      controller: l.controller,
      J_n: l.J_n,
      J_hat_n: l.J_hat_n,
      steps: l.steps,
      contact_events: l.contact_events,
      collision_steps: l.collision_steps,
      handed_over_steps: l.handed_over_steps,
      min_distance_m: l.min_distance_m,
      tracking_rmse_m: l.tracking_rmse_m,
      free_space_lag_median_m: l.free_space_lag_median_m,
      free_space_lag_p90_m: l.free_space_lag_p90_m,
      stalled_s: l.stalled_s,
      compute_mean_us: l.compute_mean_us,
      compute_max_us: l.compute_max_us,
      overruns: l.overruns,
      missed_ticks: l.missed_ticks,
    }));
  }

  private export(format: "csv" | "json") {
    const rows = this.rows();
    const name = `session-${this.last?.session.id ?? 0}-summary.${format}`;
    if (format === "json") {
      download(name, "application/json", JSON.stringify(rows, null, 2));
      return;
    }
    const keys = Object.keys(rows[0] ?? { lane: 0 });
    const lines = [keys.join(","), ...rows.map((r) => keys.map((k) => String(r[k] ?? "")).join(","))];
    download(name, "text/csv", lines.join("\n") + "\n");
  }
}
