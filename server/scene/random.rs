//! Random scenes: obstacles no controller was made for, to test what keeps the arm out of them
//! (the shield, issue 19). One to three boxes of random size and place stand on the table in
//! the region the test traces sweep, away from the base; a third of them are thin posts. In a
//! [`RandomKind::Moving`] scene the first box goes back and forth across the region at
//! 0.1–0.3 m/s (issue 20). Deterministic for a (seed, index).

use nalgebra::{Point3, Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::{BoxObstacle, BoxPath, PathEnd, Scene, Table, Waypoint, footprint_distance_from_axis};

/// Whether a random scene's boxes stand still.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RandomKind {
    Fixed,
    /// The first box crosses the region back and forth.
    Moving,
}

/// The fastest a random scene's box crosses (m/s): what a policy trained in random scenes knows.
pub const MAX_CROSSING_SPEED_M_S: f64 = 0.30;
/// Speed (m/s) and length (m) of a moving box's crossing.
const CROSSING_SPEED: (f64, f64) = (0.10, MAX_CROSSING_SPEED_M_S);
const CROSSING_LENGTH: (f64, f64) = (0.30, 0.60);

/// Where box centres may stand (m, base frame): the x and y the generated traces sweep.
const X_RANGE: (f64, f64) = (0.25, 0.65);
const Y_RANGE: (f64, f64) = (-0.30, 0.50);
/// No part of a box nearer the base's vertical axis than this (m): the arm's shoulder turns there.
const BASE_CLEARANCE_M: f64 = 0.20;
/// Edge lengths of a box (m), and of a post: a thin footprint, tall.
const BOX_EDGE: (f64, f64) = (0.06, 0.25);
const BOX_HEIGHT: (f64, f64) = (0.05, 0.35);
const POST_EDGE: (f64, f64) = (0.03, 0.06);
const POST_HEIGHT: (f64, f64) = (0.30, 0.60);
/// Candidates tried before giving up on `accept`.
const ATTEMPTS: u64 = 1000;

fn uniform(rng: &mut ChaCha8Rng, (lo, hi): (f64, f64)) -> f64 {
    rng.random_range(lo..hi)
}

/// A back-and-forth path from `start` along the table in a random direction, the far end kept
/// in the region the boxes stand in.
fn crossing(rng: &mut ChaCha8Rng, start: &Point3<f64>) -> BoxPath {
    let heading = uniform(rng, (0.0, std::f64::consts::TAU));
    let direction = Vector2::new(heading.cos(), heading.sin());
    let length = uniform(rng, CROSSING_LENGTH);
    let end = Vector2::new(
        (start.x + direction.x * length).clamp(X_RANGE.0, X_RANGE.1),
        (start.y + direction.y * length).clamp(Y_RANGE.0, Y_RANGE.1),
    );
    let travelled = (end - start.xy().coords).norm().max(0.05);
    let speed = uniform(rng, CROSSING_SPEED);
    BoxPath {
        waypoints: vec![Waypoint {
            t: travelled / speed,
            center: Point3::new(end.x, end.y, start.z),
        }],
        then: PathEnd::BackAndForth,
    }
}

/// One candidate scene: the table at `table_height`, 1–3 boxes standing on it.
fn candidate(rng: &mut ChaCha8Rng, table_height: f64, kind: RandomKind) -> Scene {
    let count = rng.random_range(1..=3);
    let boxes = (0..count)
        .map(|i| {
            let post = rng.random_bool(1.0 / 3.0);
            let (edge, height) = if post {
                (POST_EDGE, POST_HEIGHT)
            } else {
                (BOX_EDGE, BOX_HEIGHT)
            };
            let size = Vector3::new(uniform(rng, edge), uniform(rng, edge), uniform(rng, height));
            let center = Point3::new(
                uniform(rng, X_RANGE),
                uniform(rng, Y_RANGE),
                table_height + size.z / 2.0,
            );
            let mut b = BoxObstacle::fixed(format!("{}{}", if post { "post" } else { "box" }, i + 1), center, size);
            if i == 0 && kind == RandomKind::Moving {
                b.path = Some(crossing(rng, &center));
            }
            b
        })
        .collect();
    Scene {
        table: Some(Table { height: table_height }),
        boxes,
    }
}

/// Whether every box keeps [`BASE_CLEARANCE_M`] from the base's axis, wherever it goes.
fn clear_of_base(scene: &Scene) -> bool {
    scene.boxes.iter().all(|b| {
        let ends = std::iter::once(b.center).chain(b.path.iter().flat_map(|p| p.waypoints.iter().map(|w| w.center)));
        // Distance in the table's plane from the axis (0, 0) to the box's footprint; a path is
        // a straight line, so its ends and the point of it nearest the axis tell.
        let half = b.half_extents();
        let footprint_clear = |c: Point3<f64>| footprint_distance_from_axis(&c, &half) >= BASE_CLEARANCE_M;
        let nearest_on_path = b.path.as_ref().and_then(|p| p.waypoints.first()).map(|w| {
            let (a, d) = (b.center.xy().coords, (w.center - b.center).xy());
            let s = (-a.dot(&d) / d.norm_squared().max(1e-12)).clamp(0.0, 1.0);
            b.center + (w.center - b.center) * s
        });
        ends.chain(nearest_on_path).all(footprint_clear)
    })
}

/// The `index`-th random scene of `seed`, on a table at `table_height`: the first candidate
/// clear of the base that `accept` takes (the caller's test, e.g. that the arm at home keeps
/// clear of it), as `accept` returns it. `None` if none of [`ATTEMPTS`] candidates is accepted.
pub fn random_scene<T>(
    seed: u64,
    index: u64,
    table_height: f64,
    kind: RandomKind,
    accept: impl Fn(Scene) -> Option<T>,
) -> Option<T> {
    (0..ATTEMPTS).find_map(|attempt| {
        let stream = index.wrapping_mul(ATTEMPTS).wrapping_add(attempt);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        let scene = candidate(&mut rng, table_height, kind);
        if clear_of_base(&scene) { accept(scene) } else { None }
    })
}
