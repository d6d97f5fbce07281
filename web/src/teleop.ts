// The operator's live target and the inputs that move it: the gizmo (its drags arrive through
// `moveTo`), the arrow keys in the camera's directions and PageUp/PageDown (z), a typed target,
// a gamepad, and the hand panel (which calls `moveTo` while the hand grips). Moves start from
// where the server's reference is, by small steps; the dead-man decides whether heartbeats go
// out (every 100 ms, only while it is held: the "Hold to move" button, "Hold to go" of a typed
// target, the space bar, a key, the gizmo being dragged, or the hand gripping), and the server
// holds the arms 0.5 s after the last.

import { button, element, wallClockMs } from "./dom";
import type { HandPanel } from "./hand/panel";
import type { Level } from "./messages";
import type { ClientMessage, TickFrame, Vec3 } from "./protocol";
import type { View3d } from "./view3d";

const KEY_STEP_M = 0.01;
const GAMEPAD_SPEED_M_S = 0.25;
const HEARTBEAT_MS = 100;
/// A key press holds the dead-man this long (longer than the keyboard's repeat interval).
const KEY_HOLD_MS = 300;
/// After this long without a local move, the next one starts from the streamed reference again.
const RESYNC_MS = 1000;

/// What the target needs of the page around it.
export interface TeleopHost {
  view(): View3d;
  hand(): HandPanel;
  /// The running session follows the live operator.
  live(): boolean;
  /// This page may move the target (it holds control, or may take it).
  mayDrive(): boolean;
  /// This page holds control (its lease is renewed while it is open).
  holdsControl(): boolean;
  lastFrame(): TickFrame | null;
  send(message: ClientMessage): void;
  say(text: string, level?: Level): void;
}

export class Teleop {
  /// The operator's target (world frame) and when this page last moved it.
  private target: Vec3 | null = null;
  private lastMove = 0;
  /// The latest move, waiting for the next animation frame to be sent.
  private pending: { p: Vec3; input_ms: number } | null = null;
  private lastKey = 0;
  private deadmanButton = false;
  private deadmanKey = false;
  private readonly deadmanSwitch = element("input", { type: "checkbox", id: "deadman" });
  private readonly typed = [0, 1, 2].map((k) =>
    element("input", { type: "number", step: "0.01", id: `target-${"xyz"[k]}`, "aria-label": `target ${"xyz"[k]} (m)` }),
  );

  /// The dead-man button: the page puts it beside the E-STOP, where it is on screen at every size.
  readonly hold = element("button", { type: "button", id: "hold", title: "the arms follow the target only while this is held (or the space bar, a key, the gizmo)" }, "Hold to move");

  constructor(private readonly host: TeleopHost) {
    const press = (on: boolean) => (e: Event) => {
      e.preventDefault();
      this.setHeld(on);
    };
    this.hold.addEventListener("pointerdown", press(true));
    for (const end of ["pointerup", "pointerleave", "pointercancel"]) this.hold.addEventListener(end, press(false));
  }

  /// The dead-man's button held or let go (by itself or by *Hold to go*), and shown so.
  private setHeld(on: boolean) {
    this.deadmanButton = on;
    this.hold.classList.toggle("held", on);
  }

  /// The "Live teleop" fieldset: the dead-man switch and the typed target.
  panel(): HTMLElement {
    this.deadmanSwitch.checked = true;
    return element(
      "fieldset",
      { id: "teleop" },
      element("legend", {}, "Live teleop"),
      element("label", {}, this.deadmanSwitch, " dead-man: the arms move only while held (Hold to move, space, a key, the gizmo)"),
      element("div", { class: "row" }, "target ", ...this.typed, this.goButton()),
    );
  }

  /// *Hold to go*: sets the typed target and holds the dead-man while pressed, so that the arms
  /// go to it while it is held and stop where they are when it is let go (a click alone moved
  /// them for the heartbeat's 0.5 s and left them part-way).
  private goButton(): HTMLElement {
    const go = element("button", { type: "button", id: "target-go", title: "the arms go to the typed target while this is held" }, "Hold to go");
    go.addEventListener("pointerdown", (e) => {
      e.preventDefault();
      if (this.goToTyped()) this.setHeld(true);
    });
    for (const end of ["pointerup", "pointerleave", "pointercancel"]) go.addEventListener(end, () => this.setHeld(false));
    return go;
  }

  /// A new session: the next move starts from its reference.
  reset() {
    this.target = null;
  }

  /// Whether this page moved the target lately (its own move shows until it streams).
  moving(): boolean {
    return this.target !== null && performance.now() - this.lastMove < RESYNC_MS;
  }

  /// The typed target's fields show the streamed reference until typed into.
  showReference(p_d: Vec3) {
    for (const [k, input] of this.typed.entries()) {
      if (document.activeElement !== input && input.value === "") input.placeholder = p_d[k].toFixed(3);
    }
  }

  /// Where a move starts: the target this page moved lately, else the server's reference.
  moveBase(): Vec3 | null {
    if (this.moving()) return this.target;
    const frame = this.host.lastFrame();
    return frame ? [...frame.p_d] : null;
  }

  /// Sets the live target (world frame), when this page may drive, sent at the next animation
  /// frame (the latest move only: a pointer reports faster than the display draws).
  moveTo(p: Vec3) {
    this.move(p, performance.now(), true);
  }

  /// Sets the live target from a camera frame captured at `inputAt` (`performance.now()` ms),
  /// sent at once: frames come at the camera's rate, slower than the display's, and waiting
  /// for an animation frame would only add to the hand's way to the arm.
  moveFromFrame(p: Vec3, inputAt: number) {
    this.move(p, inputAt, false);
  }

  private move(p: Vec3, inputAt: number, coalesce: boolean) {
    if (!this.host.live()) return;
    if (!this.host.mayDrive()) {
      this.host.say("Take control to move the target: another client drives", "warning");
      return;
    }
    this.target = p;
    this.lastMove = performance.now();
    this.host.view().setTarget(p, false);
    // Stamped with when the input came and when it is sent.
    const first = this.pending === null;
    this.pending = { p, input_ms: performance.timeOrigin + inputAt };
    if (!coalesce) this.flush();
    else if (first) requestAnimationFrame(() => this.flush());
  }

  /// Sends the latest move not sent yet.
  private flush() {
    const pending = this.pending;
    this.pending = null;
    if (pending) this.host.send({ type: "target", ...pending, sent_ms: wallClockMs() });
  }

  private moveBy(delta: Vec3) {
    const base = this.moveBase();
    if (base) this.moveTo([base[0] + delta[0], base[1] + delta[1], base[2] + delta[2]]);
  }

  /// Moves the target to the typed one; false (and why, on screen) when there is none to go to.
  private goToTyped(): boolean {
    const p = this.typed.map((i) => Number(i.value));
    if (!this.host.live()) {
      this.host.say("Typed targets are for live sessions: start one with the live reference", "warning");
      return false;
    }
    if (p.some((v, k) => !Number.isFinite(v) || this.typed[k].value === "")) {
      this.host.say("Target: type x, y and z in metres", "warning");
      return false;
    }
    this.moveTo(p as Vec3);
    return true;
  }

  /// Whether the operator holds the dead-man now (or it is switched off).
  private deadmanHeld(): boolean {
    if (!this.deadmanSwitch.checked) return true;
    return (
      this.deadmanButton ||
      this.deadmanKey ||
      performance.now() - this.lastKey < KEY_HOLD_MS ||
      this.host.view().dragging() ||
      this.host.hand().gripping
    );
  }

  /// Keys, gamepad, the dead-man and heartbeats for live sessions.
  listen() {
    const typing = (e: KeyboardEvent) => ["INPUT", "SELECT", "TEXTAREA"].includes((e.target as HTMLElement)?.tagName ?? "");
    window.addEventListener("keydown", (e) => {
      if (!this.host.live() || typing(e)) return;
      if (e.key === " ") {
        e.preventDefault();
        this.deadmanKey = true;
        return;
      }
      // Arrows move in the camera's directions on the table plane; PageUp/PageDown in z.
      const { forward, right } = this.host.view().screenAxes();
      const s = KEY_STEP_M;
      const d: Record<string, Vec3> = {
        ArrowUp: [forward[0] * s, forward[1] * s, 0],
        ArrowDown: [-forward[0] * s, -forward[1] * s, 0],
        ArrowRight: [right[0] * s, right[1] * s, 0],
        ArrowLeft: [-right[0] * s, -right[1] * s, 0],
        PageUp: [0, 0, s],
        PageDown: [0, 0, -s],
      };
      const delta = d[e.key];
      if (!delta) return;
      e.preventDefault();
      this.lastKey = performance.now();
      // While the hand grips, keys move where it points (PageUp/PageDown: its depth).
      const hand = this.host.hand();
      if (hand.gripping && hand.teleop.nudge(delta)) return;
      this.moveBy(delta);
    });
    window.addEventListener("keyup", (e) => {
      if (e.key === " ") this.deadmanKey = false;
    });
    window.addEventListener("blur", () => {
      this.deadmanKey = false;
      this.setHeld(false);
    });
    // A hidden tab (another tab chosen, the window minimised, a phone locked) lets the
    // dead-man go: the release that ends a press may never come to it.
    document.addEventListener("visibilitychange", () => {
      if (document.visibilityState === "visible") return;
      this.deadmanKey = false;
      this.setHeld(false);
      this.pending = null;
    });
    let last = performance.now();
    setInterval(() => {
      const now = performance.now();
      const dt = (now - last) / 1000;
      last = now;
      const pad = this.host.live() ? navigator.getGamepads?.().find((g) => g) : undefined;
      if (pad) {
        const dead = (v: number) => (Math.abs(v) < 0.15 ? 0 : v);
        const [lx, ly, , ry] = pad.axes.map(dead);
        if (lx || ly || ry) {
          const v = GAMEPAD_SPEED_M_S * dt;
          this.lastKey = now;
          // The left stick in the camera's directions on the table plane, as the arrows are;
          // the right stick up and down in z.
          const { forward, right } = this.host.view().screenAxes();
          this.moveBy([
            (-ly * forward[0] + lx * right[0]) * v,
            (-ly * forward[1] + lx * right[1]) * v,
            -ry * v,
          ]);
        }
      }
      // A heartbeat says "the operator is here": sent only while the dead-man is held in a live
      // session. Otherwise a page holding control only renews its lease.
      const visible = document.visibilityState === "visible";
      if (this.host.live() && this.host.mayDrive() && this.deadmanHeld() && visible) this.host.send({ type: "heartbeat" });
      else if (this.host.holdsControl() && visible) this.host.send({ type: "claim" });
    }, HEARTBEAT_MS);
  }
}
