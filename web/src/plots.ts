// Live plots (uPlot): the last 20 s of every lane, on the session's reference time (the trace
// time, which pause, seek and speed change; a jump back starts the window afresh). Shared
// charts carry one series per lane (tracking error, J_n, Ĵ_n, d_O, compute time on a log axis,
// the safety shield's correction on shielded lanes, the out-of-distribution score of learned
// lanes);
// each lane also has its own charts of the reward terms and the joint speeds. The cursor is
// shared between charts, dragging zooms (double-click resets), and each chart exports as CSV
// or PNG. Redrawn at most once per animation frame.

import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { button, download, element } from "./dom";
import type { Controller, TickFrame } from "./protocol";

/// Axis labels that keep their sign and stay short: 1.2k, −35k, 0.004.
export function axisLabel(v: number): string {
  if (v === 0) return "0";
  const a = Math.abs(v);
  const sign = v < 0 ? "−" : "";
  if (a >= 1e6) return `${sign}${+(a / 1e6).toPrecision(3)}M`;
  if (a >= 1e3) return `${sign}${+(a / 1e3).toPrecision(3)}k`;
  return `${sign}${+a.toPrecision(3)}`;
}

/// The plots show the last this many seconds of the session, a point every τs at most: frames
/// come at up to 60 Hz, the figures are scored every τs, and the charts' drawing costs grow
/// with their points.
const WINDOW_S = 20;
const PLOT_STEP_S = 0.05;
/// A jump in session time longer than this between plotted ticks is a stretch not plotted (s).
const RESUME_GAP_S = 0.2;

/// A lane's score in units of its threshold; null where it has none.
function oodRatio(f: TickFrame, lane: number): number | null {
  const w = f.lanes[lane]?.watch;
  return w && w.ood_score !== null && w.threshold ? w.ood_score / w.threshold : null;
}

function failureRatio(f: TickFrame, lane: number): number | null {
  const w = f.lanes[lane]?.watch;
  return w && w.failure_score !== null && w.failure_threshold ? w.failure_score / w.failure_threshold : null;
}
const TERM_COLOURS = ["#e76f51", "#2a9d8f", "#264653"];
const JOINT_COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf"];

interface Chart {
  title: string;
  plot: uPlot;
  /// [time, ...series]; a series without a value at a tick holds null there: uPlot leaves a gap
  /// and ranges its axis over the values that exist (a NaN would collapse the range).
  columns: (number | null)[][];
  pick: (frame: TickFrame) => (number | null)[];
}

export class Plots {
  private charts: Chart[] = [];
  private dirty = false;
  /// Ticks plotted since the session started (for tests and the status line).
  points = 0;
  private lastT = -Infinity;

  constructor(private readonly container: HTMLElement) {
    new ResizeObserver(() => this.resize()).observe(container);
    const redraw = () => {
      if (this.dirty) {
        for (const c of this.charts) c.plot.setData(c.columns as uPlot.AlignedData);
        this.dirty = false;
      }
      requestAnimationFrame(redraw);
    };
    requestAnimationFrame(redraw);
  }

  private width(): number {
    return Math.max(260, Math.floor(this.container.clientWidth / 2) - 16);
  }

  private resize() {
    for (const c of this.charts) c.plot.setSize({ width: this.width(), height: 170 });
  }

  /// New charts for these lanes' controllers (as `/api/controllers` describes them).
  reset(lanes: Controller[], colours: string[]) {
    this.lastT = -Infinity;
    for (const c of this.charts) c.plot.destroy();
    this.charts = [];
    this.container.replaceChildren();
    this.points = 0;
    const laneSeries = lanes.map((controller, i) => ({
      label: `${i + 1}: ${controller.name}`,
      stroke: colours[i],
      width: 1.5,
    }));
    const shared: [string, (f: TickFrame, lane: number) => number | null, boolean?][] = [
      ["Tracking error ‖p_e − p_d‖ (m)", (f, l) => {
        const e = f.lanes[l].p_e;
        return Math.hypot(e[0] - f.p_d[0], e[1] - f.p_d[1], e[2] - f.p_d[2]);
      }],
      ["Cumulative J_n (39)", (f, l) => f.lanes[l].J_n],
      ["Cumulative Ĵ_n (40)", (f, l) => f.lanes[l].J_hat_n],
      ["Obstacle distance d_O (m)", (f, l) => f.lanes[l].d_o],
      ["Controller compute time (µs, log)", (f, l) => Math.max(f.lanes[l].compute_us, 0.1), true],
      ["Shield intervention: largest ‖u − u_nom‖ per tick (rad/s)", (f, l) => f.lanes[l].intervention?.correction_max ?? null],
    ];
    // A lane held this tick (no operator on the dead-man, an E-STOP) has no value there: its line
    // breaks instead of running straight across the stretch.
    const perLane = (value: (f: TickFrame, lane: number) => number | null) => (f: TickFrame) =>
      lanes.map((_, l) => (f.lanes[l] && !f.lanes[l].held ? value(f, l) : null));
    for (const [title, value, log] of shared) this.add(title, laneSeries, perLane(value), log ?? false);
    // Learned lanes: how far the state is from the policy's training data, in units of the
    // monitor's threshold, with the threshold drawn (above it: out of distribution; a second
    // signal beside the failure score, on which a hybrid hands over — or on this one, for a
    // policy without a failure predictor).
    if (lanes.some((controller) => controller.watched)) {
      const threshold = { label: "threshold", stroke: "#c92a2a", width: 1, dash: [6, 4] };
      const ratios = perLane(oodRatio);
      this.add("Out-of-distribution score ÷ threshold (> 1: out of distribution)", [...laneSeries, threshold], (f) => [
        ...ratios(f),
        1,
      ]);
      // The failure predictor's score, in units of its calibrated threshold: above 1 the policy
      // is predicted to fail within half a second, and a hybrid hands over to the MPC.
      const failures = perLane(failureRatio);
      this.add("Failure score ÷ threshold (> 1: failure predicted)", [...laneSeries, threshold], (f) => [
        ...failures(f),
        1,
      ]);
    }
    lanes.forEach(({ name }, l) => {
      this.add(
        `Lane ${l + 1} (${name}): reward terms r_T, r_U, r_O`,
        ["r_T", "r_U", "r_O"].map((label, i) => ({ label, stroke: TERM_COLOURS[i], width: 1.5 })),
        (f) => {
          const r = f.lanes[l]?.reward;
          return r ? [r.r_t, r.r_u, r.r_o] : [null, null, null];
        },
      );
      this.add(
        `Lane ${l + 1} (${name}): joint speeds q̇_d (rad/s)`,
        JOINT_COLOURS.map((stroke, j) => ({ label: `q̇${j + 1}`, stroke, width: 1.2 })),
        (f) => (f.lanes[l] ? f.lanes[l].qd : [null, null, null, null, null, null]),
      );
    });
  }

  private add(title: string, series: uPlot.Series[], pick: Chart["pick"], log = false) {
    const box = element("div", { class: "plot" });
    this.container.appendChild(box);
    const columns: (number | null)[][] = [[], ...series.map(() => [])];
    const labels = (_: uPlot, values: number[]) => values.map(axisLabel);
    // On a log axis only the decades are labelled: the ticks between them would overlap.
    const decades = (_: uPlot, values: number[]) =>
      values.map((v) => (Math.abs(Math.log10(v) - Math.round(Math.log10(v))) < 1e-9 ? axisLabel(v) : ""));
    const plot = new uPlot(
      {
        title,
        width: this.width(),
        height: 170,
        scales: { x: { time: false }, y: log ? { distr: 3 } : {} },
        axes: [
          { label: "session time (s)", values: labels },
          { size: 56, values: log ? decades : labels, space: 24 },
        ],
        cursor: { sync: { key: "console-plots" } },
        legend: { live: false },
        series: [{ label: "t" }, ...series],
      },
      columns as uPlot.AlignedData,
      box,
    );
    const chart: Chart = { title, plot, columns, pick };
    box.append(
      element(
        "div",
        { class: "plot-export" },
        button("CSV", "", () => this.exportCsv(chart), { class: "small" }),
        button("PNG", "", () => this.exportPng(chart), { class: "small" }),
      ),
    );
    this.charts.push(chart);
  }

  private fileName(chart: Chart, extension: string): string {
    return `${chart.title.replace(/[^A-Za-z0-9]+/g, "-").replace(/^-|-$/g, "").toLowerCase()}.${extension}`;
  }

  private exportCsv(chart: Chart) {
    const header = chart.plot.series.map((s) => String(s.label ?? ""));
    const lines = [header.join(",")];
    for (let i = 0; i < chart.columns[0].length; i++) {
      lines.push(chart.columns.map((c) => (c[i] !== null && Number.isFinite(c[i]) ? String(c[i]) : "")).join(","));
    }
    download(this.fileName(chart, "csv"), "text/csv", lines.join("\n") + "\n");
  }

  private exportPng(chart: Chart) {
    const canvas = chart.plot.root.querySelector("canvas");
    if (!canvas) return;
    const a = element("a", { href: canvas.toDataURL("image/png"), download: this.fileName(chart, "png") });
    document.body.append(a);
    a.click();
    a.remove();
  }

  /// Adds a tick at its session time; a jump back in time (a seek) starts the window afresh.
  push(frame: TickFrame) {
    const t = frame.session.ref_t;
    if (t >= this.lastT && t < this.lastT + PLOT_STEP_S - 1e-6) return;
    if (t < this.lastT) for (const c of this.charts) for (const col of c.columns) col.length = 0;
    // Ticks resume after a stretch that was not plotted (every lane held, the session paused):
    // a row without values just after the last one breaks every line there.
    const resumed = Number.isFinite(this.lastT) && t - this.lastT > RESUME_GAP_S;
    for (const c of this.charts) {
      if (!resumed) continue;
      c.columns[0].push(this.lastT + 1e-6);
      for (const col of c.columns.slice(1)) col.push(null);
    }
    this.lastT = t;
    for (const c of this.charts) {
      c.columns[0].push(t);
      c.pick(frame).forEach((v, i) => c.columns[i + 1].push(v !== null && Number.isFinite(v) ? v : null));
      const times = c.columns[0];
      while (times.length > 0 && (times[0] ?? t) < t - WINDOW_S) for (const col of c.columns) col.shift();
    }
    this.points += 1;
    this.dirty = true;
  }
}
