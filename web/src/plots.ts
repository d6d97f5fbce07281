// Live plots (uPlot): the last 20 s of every lane. Shared charts carry one series per lane
// (tracking error, J_n, Ĵ_n, d_O, compute time); each lane also has its own charts of the
// reward terms and the joint speeds. Redrawn at most once per animation frame.

import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import type { TickFrame } from "./protocol";
import { LANE_COLOURS } from "./view3d";

const WINDOW = 400; // ticks: 20 s at 50 ms
const TERM_COLOURS = ["#e76f51", "#2a9d8f", "#264653"];
const JOINT_COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf"];

interface Chart {
  plot: uPlot;
  columns: number[][]; // [time, ...series]
  pick: (frame: TickFrame) => (number | null)[];
}

export class Plots {
  private charts: Chart[] = [];
  private dirty = false;
  /// Ticks plotted since the session started (for tests and the status line).
  points = 0;
  private period = 0.05;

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

  /// New charts for these lanes' controllers.
  reset(lanes: string[], period: number) {
    this.period = period;
    for (const c of this.charts) c.plot.destroy();
    this.charts = [];
    this.container.replaceChildren();
    this.points = 0;
    const laneSeries = lanes.map((name, i) => ({
      label: `${i + 1}: ${name}`,
      stroke: LANE_COLOURS[i % LANE_COLOURS.length],
      width: 1.5,
    }));
    const shared: [string, (f: TickFrame, lane: number) => number | null][] = [
      ["Tracking error ‖p_e − p_d‖ (m)", (f, l) => {
        const e = f.lanes[l].p_e;
        return Math.hypot(e[0] - f.p_d[0], e[1] - f.p_d[1], e[2] - f.p_d[2]);
      }],
      ["Cumulative J_n (39)", (f, l) => f.lanes[l].J_n],
      ["Cumulative Ĵ_n (40)", (f, l) => f.lanes[l].J_hat_n],
      ["Obstacle distance d_O (m)", (f, l) => f.lanes[l].d_o],
      ["Controller compute time (µs)", (f, l) => f.lanes[l].compute_us],
    ];
    for (const [title, value] of shared) {
      this.add(title, laneSeries, (f) => lanes.map((_, l) => (f.lanes[l] ? value(f, l) : null)));
    }
    lanes.forEach((name, l) => {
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

  private add(title: string, series: uPlot.Series[], pick: Chart["pick"]) {
    const element = document.createElement("div");
    element.className = "plot";
    this.container.appendChild(element);
    const columns: number[][] = [[], ...series.map(() => [])];
    const plot = new uPlot(
      {
        title,
        width: this.width(),
        height: 170,
        scales: { x: { time: false } },
        axes: [{ label: "t (s)" }, { size: 64 }],
        legend: { live: false },
        series: [{ label: "t" }, ...series],
      },
      columns as uPlot.AlignedData,
      element,
    );
    this.charts.push({ plot, columns, pick });
  }

  push(frame: TickFrame) {
    const t = frame.k * this.period;
    for (const c of this.charts) {
      c.columns[0].push(t);
      c.pick(frame).forEach((v, i) => c.columns[i + 1].push(v ?? NaN));
      if (c.columns[0].length > WINDOW) for (const col of c.columns) col.shift();
    }
    this.points += 1;
    this.dirty = true;
  }
}
