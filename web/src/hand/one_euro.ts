// The One Euro filter (Casiez, Roussel & Vogel, CHI 2012) on 3-vectors: a low-pass filter whose
// cut-off rises with the speed of the signal, so a still hand is steady (landmark jitter is
// removed) and a moving one is followed with little lag. Used on the palm's image position and
// size before they are mapped to the robot's workspace.

export interface OneEuroParams {
  /// Cut-off (Hz) at rest: lower is steadier, laggier.
  minCutoffHz: number;
  /// How fast the cut-off rises with speed (per unit/s): higher follows quick motions more tightly.
  beta: number;
  /// Cut-off (Hz) of the speed estimate itself.
  derivativeCutoffHz: number;
}

/// For normalised image coordinates at camera rates (10–30 Hz): MediaPipe's landmark jitter of
/// ±3 px in 640 is cut to a third, and a hand sweeping half the image in a second lags 2 % of
/// the image behind (`web/test/hand.test.ts` checks both).
export const HAND_FILTER: OneEuroParams = { minCutoffHz: 0.3, beta: 4.0, derivativeCutoffHz: 1.0 };

type Vec = number[];

/// The smoothing factor of a first-order low-pass at `cutoffHz` for a step of `dt` s.
function alpha(cutoffHz: number, dt: number): number {
  const tau = 1 / (2 * Math.PI * cutoffHz);
  return 1 / (1 + tau / dt);
}

export class OneEuroFilter {
  private last: { t: number; x: Vec; dx: Vec } | null = null;

  constructor(private readonly params: OneEuroParams = HAND_FILTER) {}

  /// Forgets the past: the next sample passes unchanged (a hand found again, a new clutch).
  reset() {
    this.last = null;
  }

  /// The filtered value of `x` sampled at `t` (s). A sample not after the last one is returned
  /// as the last filtered value.
  filter(x: Vec, t: number): Vec {
    const last = this.last;
    if (!last) {
      this.last = { t, x: [...x], dx: x.map(() => 0) };
      return [...x];
    }
    const dt = t - last.t;
    if (!(dt > 0)) return [...last.x];
    const p = this.params;
    const aD = alpha(p.derivativeCutoffHz, dt);
    const dx = x.map((v, i) => aD * ((v - last.x[i]) / dt) + (1 - aD) * last.dx[i]);
    const speed = Math.hypot(...dx);
    const a = alpha(p.minCutoffHz + p.beta * speed, dt);
    const filtered = x.map((v, i) => a * v + (1 - a) * last.x[i]);
    this.last = { t, x: filtered, dx };
    return [...filtered];
  }
}
