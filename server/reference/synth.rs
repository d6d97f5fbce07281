//! Synthetic, human-like hand traces: left–right sweeps of the hand along y, over and through
//! the box, at depths x and heights z that drift between sweeps, each coordinate moving along
//! minimum-jerk segments (the profile of human point-to-point reaching, Flash & Hogan 1985) with
//! a small physiological tremor (6–11 Hz, about a millimetre) on top. Every trace opens with
//! 5 s of idling at its first point, as the paper's training episodes do.
//!
//! Named sets mirror the paper's data: `train` for training, `set1` new traces of the same
//! distribution, `set2` the same paths about twice as fast, `set3` heights above the training
//! range with shorter sweeps. Generation is deterministic for a (set, seed, index). One more set,
//! `real`, is not generated: real recorded human motion mapped into the training ranges
//! ([`super::real`]).

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::{Trace, TraceSample};

/// Sampling rate of generated traces (Hz), like an arm-motion tracker's.
pub const SAMPLE_RATE_HZ: f64 = 100.0;

/// Idle time at the first point before the hand moves (s).
pub const IDLE_S: f64 = 5.0;

/// The named trace distributions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TraceSet {
    Train,
    Set1,
    Set2,
    Set3,
    /// Real human motion (the LASA handwriting demonstrations), not generated.
    Real,
}

impl TraceSet {
    /// Every set, in order.
    pub const ALL: [TraceSet; 5] = [
        TraceSet::Train,
        TraceSet::Set1,
        TraceSet::Set2,
        TraceSet::Set3,
        TraceSet::Real,
    ];
    /// The generated ones (a seed and a duration make each trace).
    pub const GENERATED: [TraceSet; 4] = [TraceSet::Train, TraceSet::Set1, TraceSet::Set2, TraceSet::Set3];

    /// The set's name as used on the command line and in file names.
    pub fn name(self) -> &'static str {
        match self {
            TraceSet::Train => "train",
            TraceSet::Set1 => "set1",
            TraceSet::Set2 => "set2",
            TraceSet::Set3 => "set3",
            TraceSet::Real => "real",
        }
    }

    /// What the set is, in a line (the console lists it with each built-in trace).
    pub fn description(self) -> &'static str {
        match self {
            TraceSet::Train => "training distribution: sweeps in front of the box",
            TraceSet::Set1 => "test set 1: like training (in distribution)",
            TraceSet::Set2 => "test set 2: like set 1, about twice as fast",
            TraceSet::Set3 => "test set 3: higher above the table (out of distribution)",
            TraceSet::Real => "real human motion: LASA handwriting demonstrations in the training ranges",
        }
    }

    /// The ranges that define the set; the `real` set's traces are mapped into the training ones.
    pub(crate) fn ranges(self) -> SetRanges {
        let train = SetRanges {
            salt: 0x7472_6169_6e00_0000,
            x: (0.30, 0.60),
            z: (-0.10, 0.50),
            y_center: (0.10, 0.20),
            sweep_length: (0.80, 1.00),
            sweep_time: (5.0, 8.0),
            dwell: (0.0, 1.0),
            drift_time: (3.0, 7.0),
        };
        match self {
            TraceSet::Train | TraceSet::Real => train,
            // Same distribution, different random stream.
            TraceSet::Set1 => SetRanges {
                salt: 0x7365_7431_0000_0000,
                ..train
            },
            TraceSet::Set2 => SetRanges {
                salt: 0x7365_7432_0000_0000,
                sweep_time: (2.5, 4.0),
                dwell: (0.0, 0.5),
                drift_time: (1.5, 3.5),
                ..train
            },
            TraceSet::Set3 => SetRanges {
                salt: 0x7365_7433_0000_0000,
                z: (0.50, 0.80),
                sweep_length: (0.45, 0.65),
                ..train
            },
        }
    }
}

impl fmt::Display for TraceSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TraceSet {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        TraceSet::ALL
            .into_iter()
            .find(|set| set.name() == s)
            .ok_or_else(|| format!("unknown trace set `{s}` (expected train, set1, set2, set3 or real)"))
    }
}

/// The ranges that define a set (m, s).
#[derive(Debug, Clone, Copy)]
pub(crate) struct SetRanges {
    salt: u64,
    pub(crate) x: (f64, f64),
    pub(crate) z: (f64, f64),
    pub(crate) y_center: (f64, f64),
    sweep_length: (f64, f64),
    sweep_time: (f64, f64),
    dwell: (f64, f64),
    /// Duration of each drift of x and z to a new level.
    drift_time: (f64, f64),
}

impl SetRanges {
    /// The mean length of a sweep in y (m).
    pub(crate) fn mean_sweep_length(&self) -> f64 {
        (self.sweep_length.0 + self.sweep_length.1) / 2.0
    }

    /// The mean speed of a sweep (m/s): mean length over mean time.
    pub(crate) fn mean_sweep_speed(&self) -> f64 {
        self.mean_sweep_length() / ((self.sweep_time.0 + self.sweep_time.1) / 2.0)
    }
}

/// Minimum-jerk interpolation parameter: s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ ∈ [0, 1].
fn minimum_jerk(tau: f64) -> f64 {
    let tau = tau.clamp(0.0, 1.0);
    tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau))
}

/// One coordinate as a sequence of minimum-jerk moves between levels.
struct Profile {
    /// (start time, duration, from, to), in time order.
    moves: Vec<(f64, f64, f64, f64)>,
    start: f64,
}

impl Profile {
    fn at(&self, t: f64) -> f64 {
        let i = self.moves.partition_point(|m| m.0 <= t);
        if i == 0 {
            return self.start;
        }
        let (t0, duration, from, to) = self.moves[i - 1];
        from + (to - from) * minimum_jerk((t - t0) / duration)
    }
}

fn uniform(rng: &mut ChaCha8Rng, (lo, hi): (f64, f64)) -> f64 {
    if hi > lo { rng.random_range(lo..hi) } else { lo }
}

/// Generates trace `index` of `set` for `seed`, `duration_s` long in total (idle included). The
/// `real` set's trace `index` is its recorded motion, as long as it lasts: seed and duration do
/// not apply.
pub fn generate(set: TraceSet, seed: u64, index: u32, duration_s: f64) -> Trace {
    if set == TraceSet::Real {
        return super::real::trace(index);
    }
    let shape = set.ranges();
    let mut rng = ChaCha8Rng::seed_from_u64(shape.salt ^ seed.rotate_left(20) ^ u64::from(index));
    let duration_s = duration_s.max(IDLE_S + 1.0);

    // y: sweeps from side to side around a centre line, with a short dwell at each end.
    let mut direction = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    let y0 = uniform(&mut rng, shape.y_center) - direction * uniform(&mut rng, shape.sweep_length) / 2.0;
    let mut y = Profile {
        moves: Vec::new(),
        start: y0,
    };
    let (mut t, mut current) = (IDLE_S, y0);
    while t < duration_s {
        let target = uniform(&mut rng, shape.y_center) + direction * uniform(&mut rng, shape.sweep_length) / 2.0;
        let time = uniform(&mut rng, shape.sweep_time);
        y.moves.push((t, time, current, target));
        t += time + uniform(&mut rng, shape.dwell);
        current = target;
        direction = -direction;
    }

    // x and z drift between random levels on their own schedules.
    let mut drift = |range: (f64, f64)| {
        let start = uniform(&mut rng, range);
        let mut profile = Profile {
            moves: Vec::new(),
            start,
        };
        let (mut t, mut current) = (IDLE_S, start);
        while t < duration_s {
            let target = uniform(&mut rng, range);
            let time = uniform(&mut rng, shape.drift_time);
            profile.moves.push((t, time, current, target));
            t += time;
            current = target;
        }
        profile
    };
    let x = drift(shape.x);
    let z = drift(shape.z);

    // Tremor: three sinusoids per axis, 6–11 Hz, 0.3–0.8 mm each.
    let tremor: Vec<[(f64, f64, f64); 3]> = (0..3)
        .map(|_| {
            std::array::from_fn(|_| {
                (
                    rng.random_range(0.0003..0.0008),
                    rng.random_range(6.0..11.0),
                    rng.random_range(0.0..2.0 * PI),
                )
            })
        })
        .collect();
    let shake = |axis: usize, t: f64| -> f64 {
        tremor[axis]
            .iter()
            .map(|(a, f, phase)| a * (2.0 * PI * f * t + phase).sin())
            .sum()
    };

    let n = (duration_s * SAMPLE_RATE_HZ).round() as usize;
    let samples = (0..=n)
        .map(|k| {
            let t = k as f64 / SAMPLE_RATE_HZ;
            TraceSample {
                t,
                p: Point3::new(x.at(t) + shake(0, t), y.at(t) + shake(1, t), z.at(t) + shake(2, t)),
            }
        })
        .collect();
    let name = format!("{}-seed{}-{:03}", set.name(), seed, index);
    // Every point is within 0.6 m in x, 0.8 m in y and z: far inside the reach limit.
    Trace::new(name, samples).unwrap_or_else(|e| unreachable!("generated trace failed validation: {e}"))
}

/// A trace that drives the hand straight through the middle of the box `name` (centre and
/// edge lengths) along y, 0.05 m above its centre: 5 s idle 0.3 m to one side of it, a 6 s
/// minimum-jerk move to 0.3 m beyond it, then 2 s still. Followed exactly, the arm would pass
/// through the box. Fails only for a box too far from the base for its trace to be valid.
pub fn through_box(name: &str, center: Point3<f64>, size: nalgebra::Vector3<f64>) -> Result<Trace, super::TraceError> {
    let offset = nalgebra::Vector3::new(0.0, 0.3 + size.y / 2.0, 0.0);
    let middle = center + nalgebra::Vector3::new(0.0, 0.0, 0.05);
    let (from, to) = (middle - offset, middle + offset);
    let samples = (0..=1300)
        .map(|k| {
            let t = k as f64 / SAMPLE_RATE_HZ;
            TraceSample {
                t,
                p: from + (to - from) * minimum_jerk((t - IDLE_S) / 6.0),
            }
        })
        .collect();
    Trace::new(format!("through-{name}"), samples)
}
