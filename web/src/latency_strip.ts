// A lane's latency at a glance (issue 41): one small bar per lane in the summary, the latest
// target's way from the operator's input to the arm split into its stages, as the server stamps
// them (`Latency` of the lane's tick frame). Its length grows with the total on a log scale (2 ms
// at 500 Hz and a camera's 250 ms both readable), the stages share it in proportion; the total is
// written beside it and every stage's figure is in its title.

import { element } from "./dom";
import type { Latency } from "./protocol";

/// The stages in the order a target goes through them: name, colour, figure.
export const STAGES: { key: string; name: string; colour: string; ms: (w: Latency) => number | null }[] = [
  { key: "input", name: "input → server (page, network)", colour: "#adb5bd", ms: (w) => w.input_to_server_ms },
  { key: "tick", name: "wait for the tick", colour: "#f2c744", ms: (w) => w.target_to_tick_ms },
  { key: "lane", name: "tick → lane", colour: "#74c0fc", ms: (w) => w.tick_to_lane_ms },
  { key: "controller", name: "controller", colour: "#2f9e44", ms: (w) => w.controller_ms },
  { key: "link", name: "to the link", colour: "#7048e8", ms: (w) => w.link_ms },
  { key: "arm", name: "link → arm", colour: "#343a40", ms: (w) => w.link_to_arm_ms },
];

/// The bar's full length (px) and the total it stands for (ms): a second's wait fills it.
const WIDTH_PX = 96;
const FULL_MS = 1000;

/// The bar's length (px) for a total of `ms`.
export function stripLength(ms: number): number {
  return (WIDTH_PX * Math.log1p(Math.max(0, ms))) / Math.log1p(FULL_MS);
}

export class LatencyStrip {
  readonly cell: HTMLElement;
  private readonly bar = element("span", { class: "latency-bar" });
  private readonly total = element("span", { class: "latency-total" });
  private readonly segments = STAGES.map((s) => element("span", { "data-stage": s.key, style: `background:${s.colour}` }));
  /// What the bar shows now (the stamps as JSON, "none"; `null` before the first update).
  private shown: string | null = null;

  constructor(lane: number) {
    this.bar.append(...this.segments);
    this.cell = element("td", { class: "latency", "data-latency": String(lane) }, this.bar, this.total);
  }

  /// The lane's latest stamps; `null` (a session not live, no target yet) clears the bar.
  update(w: Latency | null) {
    const key = w ? JSON.stringify(w) : "none";
    if (key === this.shown) return;
    this.shown = key;
    if (!w) {
      for (const s of this.segments) s.style.width = "0px";
      this.total.textContent = "–";
      this.cell.title = "no operator target yet (a live session's targets are timed; a trace's are not)";
      return;
    }
    const figures = STAGES.map((s) => s.ms(w));
    const sum = figures.reduce<number>((a, v) => a + (v ?? 0), 0);
    const length = stripLength(sum);
    figures.forEach((v, k) => {
      this.segments[k].style.width = `${sum > 0 ? ((v ?? 0) / sum) * length : 0}px`;
    });
    this.total.textContent = `${sum.toFixed(1)} ms`;
    this.cell.title = STAGES.map((s, k) => `${s.name}: ${figures[k] === null ? "not stamped" : `${(figures[k] as number).toFixed(2)} ms`}`).join("\n");
  }
}
