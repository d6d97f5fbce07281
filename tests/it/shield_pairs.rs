//! The shield's screen of sphere–box pairs (four boxes at a time, no division) against the exact
//! distance taken a pair at a time: the same least clearance, the same watched pairs and nominal
//! breaks, and every row that may bind within the speed box among the candidates, formed exactly;
//! and the AVX2 build of the screen bit for bit the portable one.

use nalgebra::{Matrix3x6, Point3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use shared_control::robot::JointVector;
use shared_control::scene::{BoxObstacle, box_distance_and_direction};
use shared_control::shield::pairs::{self, BoxLanes, PairsSummary, RowRule, Screen, SpeedBox, SphereNow};

const RULE: RowRule = RowRule {
    margin_m: 0.02,
    alpha: 4.0,
    activation_m: 0.15,
    lead_s: 0.3,
    approach_watch: 0.5,
    min_gradient: 1e-6,
};

struct Case {
    boxes: Vec<BoxObstacle>,
    age: f64,
    sphere: SphereNow,
    speeds: SpeedBox,
}

fn random_case(rng: &mut ChaCha8Rng) -> Case {
    let count = rng.random_range(1..=16);
    let boxes = (0..count)
        .map(|i| BoxObstacle {
            name: format!("b{i}"),
            center: Point3::new(
                rng.random_range(-0.6..0.6),
                rng.random_range(-0.6..0.6),
                rng.random_range(0.0..0.8),
            ),
            size: Vector3::new(
                rng.random_range(0.02..0.4),
                rng.random_range(0.02..0.4),
                rng.random_range(0.02..0.4),
            ),
            velocity: if rng.random_bool(0.5) {
                Vector3::new(
                    rng.random_range(-0.5..0.5),
                    rng.random_range(-0.5..0.5),
                    rng.random_range(-0.5..0.5),
                )
            } else {
                Vector3::zeros()
            },
            path: None,
        })
        .collect();
    // A Jacobian with a column the joints cannot move now and then (a sphere near an axis).
    let mut jacobian = Matrix3x6::from_fn(|_, _| rng.random_range(-0.8..0.8));
    if rng.random_bool(0.2) {
        jacobian.fill(0.0);
    }
    let command = |rng: &mut ChaCha8Rng| JointVector::from_fn(|_, _| rng.random_range(-3.0..3.0));
    let (u_nom, u_prev) = (command(rng), command(rng));
    // Wide boxes, and narrow ones (one acceleration step at the arm's rate).
    let widest = if rng.random_bool(0.5) { 0.5 } else { 0.02 };
    let bounds: [(f64, f64); 6] = std::array::from_fn(|j| {
        let reach = rng.random_range(0.0..widest);
        (u_prev[j] - reach, u_prev[j] + reach)
    });
    Case {
        boxes,
        age: rng.random_range(0.0..0.05),
        sphere: SphereNow {
            center: Point3::new(
                rng.random_range(-0.8..0.8),
                rng.random_range(-0.8..0.8),
                rng.random_range(-0.1..0.9),
            ),
            radius: rng.random_range(0.03..0.1),
            jacobian,
            moved_nominal: jacobian * u_nom,
            moved_last: jacobian * u_prev,
        },
        speeds: SpeedBox::new(&bounds).expect("a box"),
    }
}

/// The pairs one at a time, by the exact distance: the summary and the rows that may bind.
fn reference(case: &Case) -> (PairsSummary, Vec<(usize, JointVector, f64)>) {
    let mut summary = PairsSummary::NONE;
    let mut binding = Vec::new();
    for (index, b) in case.boxes.iter().enumerate() {
        let center = b.center + b.velocity * case.age;
        let (distance, n) = box_distance_and_direction(&center, &b.half_extents(), &case.sphere.center);
        let h = distance - case.sphere.radius;
        let gradient = case.sphere.jacobian.tr_mul(&n);
        let approach = n.dot(&case.sphere.moved_nominal).min(n.dot(&case.sphere.moved_last));
        let row = RULE.row(h, gradient.norm_squared(), approach, b.velocity.norm());
        summary = summary.and(PairsSummary {
            min_h: if row.changeable { h } else { f64::INFINITY },
            watched: usize::from(row.watched),
            nominal_breaks: row.watched && n.dot(&case.sphere.moved_nominal) < row.bound,
        });
        if row.watched && case.speeds.least(&gradient) <= row.bound {
            binding.push((index, gradient, row.bound));
        }
    }
    (summary, binding)
}

#[test]
fn the_screen_finds_every_row_that_may_bind_and_the_exact_least_clearance() {
    let mut rng = ChaCha8Rng::seed_from_u64(43);
    let (mut rows, mut candidates_total, mut watched_total) = (0, 0, 0);
    for trial in 0..3000 {
        let case = random_case(&mut rng);
        let mut lanes = BoxLanes::default();
        lanes.fill(&case.boxes, case.age);
        let mut candidates = Vec::new();
        let screen = Screen {
            boxes: &lanes,
            rule: &RULE,
            speeds: Some(&case.speeds),
        };
        let summary = screen.sphere(&case.sphere, &mut candidates);
        let (expected, binding) = reference(&case);
        let close = |a: f64, b: f64| a == b || (a - b).abs() <= 1e-12 * (1.0 + a.abs());
        assert!(
            close(summary.min_h, expected.min_h),
            "trial {trial}: {summary:?} vs {expected:?}"
        );
        assert_eq!(summary.watched, expected.watched, "trial {trial}");
        assert_eq!(summary.nominal_breaks, expected.nominal_breaks, "trial {trial}");
        for (index, gradient, bound) in &binding {
            assert!(
                candidates.contains(index),
                "trial {trial}: box {index} may bind but was screened out"
            );
            let ((row_gradient, row_bound), _) =
                pairs::box_row(&lanes, *index, &case.sphere, &RULE, &case.speeds).expect("the row");
            assert_eq!(
                (row_gradient, row_bound),
                (*gradient, *bound),
                "trial {trial}: box {index}"
            );
        }
        rows += binding.len();
        candidates_total += candidates.len();
        watched_total += summary.watched;
        // Without a speed box no row is asked for.
        let alone = Screen { speeds: None, ..screen }.sphere(&case.sphere, &mut candidates);
        assert!(candidates.is_empty());
        assert_eq!(alone.min_h.to_bits(), summary.min_h.to_bits());
    }
    // The cases exercise both kinds: rows that may bind, and watched rows screened out.
    assert!(
        rows > 1000 && watched_total > candidates_total + 1000,
        "{rows} {candidates_total} {watched_total}"
    );
}

#[test]
fn the_vector_build_of_the_screen_gives_the_portable_ones_bits() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..500 {
        let case = random_case(&mut rng);
        let mut lanes = BoxLanes::default();
        lanes.fill(&case.boxes, case.age);
        let (mut dispatched, mut portable) = (Vec::new(), Vec::new());
        let screen = Screen {
            boxes: &lanes,
            rule: &RULE,
            speeds: Some(&case.speeds),
        };
        let a = screen.sphere(&case.sphere, &mut dispatched);
        let b = screen.sphere_portable(&case.sphere, &mut portable);
        assert_eq!(a.min_h.to_bits(), b.min_h.to_bits());
        assert_eq!((a.watched, a.nominal_breaks), (b.watched, b.nominal_breaks));
        assert_eq!(dispatched, portable);
    }
}
