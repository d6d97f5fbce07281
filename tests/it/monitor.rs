//! The out-of-distribution monitor (issue 21): a Gaussian mixture's Mahalanobis distance, its
//! threshold at the quantile of held-out states, groups of features, bad calibration data; and
//! the AUROC and ROC curve it is judged by.

use nalgebra::DVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use shared_control::control::naf::monitor::{CalibrationParams, MonitorError, OodMonitor};

/// States of a correlated 2-D Gaussian: x₁ = z₁, x₂ = 0.9 z₁ + 0.1 z₂, and a third feature
/// that never varies (0: its variance is exactly zero).
fn states(rng: &mut ChaCha8Rng, n: usize) -> Vec<Vec<f32>> {
    (0..n)
        .map(|_| {
            let (a, b): (f32, f32) = (gaussian(rng), gaussian(rng));
            vec![a, 0.9 * a + 0.1 * b, 0.0]
        })
        .collect()
}

fn gaussian(rng: &mut ChaCha8Rng) -> f32 {
    let (u, v): (f32, f32) = (rng.random_range(1e-6..1.0), rng.random_range(0.0..1.0));
    (-2.0 * u.ln()).sqrt() * (std::f32::consts::TAU * v).cos()
}

fn params(components: usize, ridge: f64, quantile: f64) -> CalibrationParams {
    CalibrationParams {
        episodes: 2,
        quantile,
        components,
        ridge,
    }
}

/// A monitor of one group, `all` the features.
fn one_group(fit: &[Vec<f32>], held_out: &[Vec<f32>], params: &CalibrationParams) -> Result<OodMonitor, MonitorError> {
    let width = fit.first().map_or(0, Vec::len);
    OodMonitor::fit(fit, held_out, &[("all", 0..width)], params, 1, serde_json::Value::Null)
}

/// The group's own distance s_g (not divided by its τ_g).
fn raw(monitor: &OodMonitor, x: &[f32]) -> f32 {
    monitor.mixtures()[0].clone().score(x)
}

fn score(monitor: &mut OodMonitor, x: &[f32]) -> f32 {
    monitor.score(&DVector::from_column_slice(x))
}

#[test]
fn one_gaussian_is_the_mahalanobis_distance_and_its_threshold_passes_the_quantile() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let fit = states(&mut rng, 20_000);
    let held_out = states(&mut rng, 20_000);
    let mut monitor = one_group(&fit, &held_out, &params(1, 1e-4, 0.99)).expect("the fit succeeds");
    // In three dimensions, the 99 % quantile of a χ distribution is about 3.37.
    let tau = monitor.config().groups[0].threshold;
    assert!((3.0..3.8).contains(&tau), "τ {tau}");
    let threshold = monitor.threshold() as f32;
    assert!((threshold - 1.0).abs() < 1e-6, "one group: threshold {threshold}");
    let fresh = states(&mut rng, 20_000);
    let above = fresh.iter().filter(|x| score(&mut monitor, x) > threshold).count();
    assert!((100..=300).contains(&above), "{above} of 20 000 fresh states above");
    // At the mean the distance is 0. Along the data (x₂ ≈ 0.9 x₁) a point one unit out is
    // ordinary; across it, or with the constant feature moved by 0.1, it is far out.
    assert!(raw(&monitor, &[0.0, 0.0, 0.0]) < 0.05);
    let along = raw(&monitor, &[1.0, 0.9, 0.0]);
    assert!((0.9..1.2).contains(&along), "along {along}");
    assert!(score(&mut monitor, &[1.0, -0.9, 0.0]) > 5.0);
    assert!(score(&mut monitor, &[0.0, 0.0, 0.1]) > 2.0);
}

/// States on a half ring of radius 1 (and a little noise): curved, as joint and tool
/// positions are.
fn ring(rng: &mut ChaCha8Rng, n: usize) -> Vec<Vec<f32>> {
    (0..n)
        .map(|_| {
            let angle = rng.random_range(0.0..std::f32::consts::PI);
            let radius = 1.0 + 0.02 * gaussian(rng);
            vec![radius * angle.cos(), radius * angle.sin()]
        })
        .collect()
}

#[test]
fn a_mixture_follows_curved_data_where_one_gaussian_takes_in_the_hollow() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let fit = ring(&mut rng, 20_000);
    let held_out = ring(&mut rng, 20_000);
    let mut one = one_group(&fit, &held_out, &params(1, 1e-4, 0.99)).expect("fits");
    let mut eight = one_group(&fit, &held_out, &params(8, 1e-4, 0.99)).expect("fits");
    assert_eq!(eight.mixtures()[0].components().len(), 8);
    // The centre of the ring, where no state ever was: inside one Gaussian's ellipse, far
    // outside the mixture's.
    let hollow = [0.0, 0.3];
    assert!(score(&mut one, &hollow) < 1.0);
    assert!(score(&mut eight, &hollow) > 3.0);
    // Both still pass the ring itself at about the quantile.
    let fresh = ring(&mut rng, 10_000);
    for monitor in [&mut one, &mut eight] {
        let threshold = monitor.threshold() as f32;
        let above = fresh.iter().filter(|x| score(monitor, x) > threshold).count();
        assert!((40..=200).contains(&above), "{above} of 10 000 above");
    }
}

#[test]
fn a_shift_in_one_group_stands_out_in_its_own_mixture_where_all_features_dilute_it() {
    // Eight features of the arm, one of the reference, independent unit Gaussians; states
    // whose reference is 3.5 σ off and whose arm is ordinary.
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let mut draw = |n: usize, shift: f32| -> Vec<Vec<f32>> {
        (0..n)
            .map(|_| {
                (0..9)
                    .map(|j| gaussian(&mut rng) + if j == 8 { shift } else { 0.0 })
                    .collect()
            })
            .collect()
    };
    let (fit, held_out, shifted) = (draw(20_000, 0.0), draw(20_000, 0.0), draw(2_000, 3.5));
    let p = params(1, 1e-4, 0.99);
    let null = serde_json::Value::Null;
    let mut all = OodMonitor::fit(&fit, &held_out, &[("all", 0..9)], &p, 1, null.clone()).expect("fits");
    let mut grouped =
        OodMonitor::fit(&fit, &held_out, &[("all", 0..9), ("reference", 8..9)], &p, 1, null).expect("fits");
    let flagged = |monitor: &mut OodMonitor| {
        let threshold = monitor.threshold() as f32;
        shifted.iter().filter(|x| score(monitor, x) > threshold).count()
    };
    let (by_all, by_groups) = (flagged(&mut all), flagged(&mut grouped));
    assert!(by_all < 1_000, "all features flag {by_all} of 2 000");
    assert!(
        by_groups > 1_300,
        "with the reference's own group: {by_groups} of 2 000"
    );
    // Held-out in-distribution states still pass at about the quantile.
    let fresh = draw(10_000, 0.0);
    let threshold = grouped.threshold() as f32;
    let above = fresh.iter().filter(|x| score(&mut grouped, x) > threshold).count();
    assert!((40..=200).contains(&above), "{above} of 10 000 above");
}

#[test]
fn bad_calibration_data_is_refused_with_what_is_wrong() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let fit = states(&mut rng, 100);
    let mut ragged = fit.clone();
    ragged[7].push(1.0);
    let mut nan = fit.clone();
    nan[3][1] = f32::NAN;
    assert!(matches!(
        one_group(&ragged, &fit, &params(1, 1e-4, 0.99)),
        Err(MonitorError::Width {
            index: 7,
            found: 4,
            expected: 3
        })
    ));
    assert!(matches!(
        one_group(&nan, &fit, &params(1, 1e-4, 0.99)),
        Err(MonitorError::NotFinite(3))
    ));
    assert!(matches!(
        one_group(&fit[..4], &fit, &params(1, 1e-4, 0.99)),
        Err(MonitorError::TooFewStates(4, 6))
    ));
    assert!(matches!(
        one_group(&fit, &fit, &params(1, 0.0, 0.99)),
        Err(MonitorError::Singular(_))
    ));
    assert!(matches!(
        one_group(&fit, &fit, &params(1, 1e-4, 1.0)),
        Err(MonitorError::Quantile(_))
    ));
}

mod roc {
    use shared_control::eval::roc::{at_threshold, auroc, roc_curve};

    #[test]
    fn separated_scores_give_one_interleaved_ones_a_half_and_ties_count_half() {
        assert_eq!(auroc(&[0.0, 1.0, 2.0], &[3.0, 4.0]), 1.0);
        assert_eq!(auroc(&[3.0, 4.0], &[0.0, 1.0, 2.0]), 0.0);
        assert_eq!(auroc(&[0.0, 2.0], &[1.0, 3.0]), 0.75);
        assert_eq!(auroc(&[1.0, 1.0], &[1.0, 1.0]), 0.5);
        assert_eq!(auroc(&[], &[1.0]), 0.5);
    }

    #[test]
    fn the_curve_runs_from_all_flagged_to_none_and_its_area_matches_the_auroc() {
        let negatives: Vec<f64> = (0..1000).map(|i| f64::from(i) / 1000.0).collect();
        let positives: Vec<f64> = (0..1000).map(|i| 0.5 + f64::from(i) / 1000.0).collect();
        let curve = roc_curve(&negatives, &positives, 400);
        assert_eq!((curve[0].false_positive_rate, curve[0].true_positive_rate), (1.0, 1.0));
        let last = curve[curve.len() - 1];
        assert_eq!((last.false_positive_rate, last.true_positive_rate), (0.0, 0.0));
        let area: f64 = curve
            .windows(2)
            .map(|w| {
                (w[0].false_positive_rate - w[1].false_positive_rate)
                    * (w[0].true_positive_rate + w[1].true_positive_rate)
                    / 2.0
            })
            .sum();
        let exact = auroc(&negatives, &positives);
        assert!((exact - 0.875).abs() < 1e-3, "{exact}");
        assert!((area - exact).abs() < 0.01, "area {area} against {exact}");
        let half = at_threshold(&negatives, &positives, 0.9995);
        assert_eq!((half.false_positive_rate, half.true_positive_rate), (0.0, 0.5));
    }
}
