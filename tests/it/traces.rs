//! Hand-trace parsing (every error names where and why), resampling, and the synthetic sets.

use nalgebra::Point3;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::reference::{Location, MAX_TRACE_BYTES, Trace, TraceFormat, TraceProblem};

fn csv(text: &str) -> Result<Trace, shared_control::reference::TraceError> {
    Trace::parse(text.as_bytes(), TraceFormat::Csv, "hand.csv")
}

fn line(line: u64, column: Option<usize>) -> Location {
    Location::Line { line, column }
}

#[test]
fn a_valid_csv_trace() {
    let trace = csv("t,x,y,z\n0.0,0.4,0.1,0.3\n0.1, 0.41 ,0.1,0.3\n# a comment\n0.25,0.42,0.1,0.3\n").expect("valid");
    assert_eq!(trace.samples().len(), 3);
    assert!((trace.duration() - 0.25).abs() < 1e-12);
    assert!((trace.largest_gap() - 0.15).abs() < 1e-12);
    assert_eq!(trace.name(), "hand.csv");
}

#[test]
fn missing_or_wrong_header() {
    let err = csv("0.0,0.4,0.1,0.3\n0.1,0.4,0.1,0.3\n").expect_err("no header");
    assert_eq!(err.location, line(1, None));
    assert!(matches!(err.problem, TraceProblem::Header { .. }), "{err}");
    let err = csv("t,x,y\n0,0,0\n").expect_err("three columns");
    assert!(
        err.to_string().starts_with("hand.csv:1: header must be `t,x,y,z`"),
        "{err}"
    );
    let err = csv("time,x,y,z\n0,0,0,0\n").expect_err("renamed column");
    assert!(matches!(err.problem, TraceProblem::Header { .. }), "{err}");
    assert!(csv("").is_err());
}

#[test]
fn non_numbers_name_line_and_column() {
    let err = csv("t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,0.4,abc,0.3\n").expect_err("not a number");
    assert_eq!(err.location, line(3, Some(3)));
    assert_eq!(
        err.problem,
        TraceProblem::NotANumber {
            field: "y",
            text: "abc".into()
        }
    );
    assert_eq!(err.to_string(), "hand.csv:3:3: field `y`: `abc` is not a number");
    let err = csv("t,x,y,z\n0.0,0.4,0.1\n").expect_err("short row");
    assert_eq!(err.location, line(2, None));
    assert!(matches!(err.problem, TraceProblem::FieldCount { found: 3 }));
    let err = csv("t,x,y,z\n0.0,,0.1,0.2\n").expect_err("empty field");
    assert_eq!(err.location, line(2, Some(2)));
}

#[test]
fn nan_and_infinity_are_refused() {
    let err = csv("t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,NaN,0.1,0.3\n").expect_err("NaN");
    assert_eq!(err.location, line(3, Some(2)));
    assert!(
        matches!(err.problem, TraceProblem::NotFinite { field: "x", .. }),
        "{err}"
    );
    let err = csv("t,x,y,z\n0.0,0.4,0.1,inf\n").expect_err("inf");
    assert_eq!(err.location, line(2, Some(4)));
    let err = csv("t,x,y,z\n-inf,0.4,0.1,0.2\n").expect_err("-inf");
    assert!(matches!(err.problem, TraceProblem::NotFinite { field: "t", .. }));
}

#[test]
fn time_must_increase_strictly() {
    let err = csv("t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,0.4,0.1,0.3\n0.1,0.4,0.1,0.3\n").expect_err("repeated time");
    assert_eq!(err.location, line(4, Some(1)));
    assert_eq!(err.problem, TraceProblem::TimeNotIncreasing { previous: 0.1, t: 0.1 });
    let err = csv("t,x,y,z\n1.0,0.4,0.1,0.3\n0.5,0.4,0.1,0.3\n").expect_err("backwards");
    assert!(
        err.to_string()
            .contains("time 0.5 s is not after the previous sample's 1 s"),
        "{err}"
    );
}

#[test]
fn at_least_two_samples() {
    let err = csv("t,x,y,z\n0.0,0.4,0.1,0.3\n").expect_err("one sample");
    assert_eq!(err.problem, TraceProblem::TooFewSamples { found: 1 });
    let err = csv("t,x,y,z\n").expect_err("no sample");
    assert_eq!(err.problem, TraceProblem::TooFewSamples { found: 0 });
}

#[test]
fn points_beyond_reach_are_refused() {
    let err = csv("t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,400,100,300\n").expect_err("millimetres, not metres");
    assert_eq!(err.location, line(3, None));
    assert!(err.to_string().contains("farther than 1.5 m"), "{err}");
}

#[test]
fn oversized_files_are_refused_before_reading() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("huge.csv");
    let file = std::fs::File::create(&path).expect("create");
    file.set_len(MAX_TRACE_BYTES + 1).expect("sparse file");
    let err = Trace::load(&path).expect_err("too large");
    assert_eq!(err.location, Location::File);
    assert!(matches!(err.problem, TraceProblem::TooLarge { size, .. } if size == MAX_TRACE_BYTES + 1));
    let bytes = vec![b' '; MAX_TRACE_BYTES as usize + 1];
    assert!(matches!(
        Trace::parse(&bytes, TraceFormat::Csv, "upload")
            .expect_err("too large")
            .problem,
        TraceProblem::TooLarge { .. }
    ));
    let err = Trace::load(&dir.path().join("missing.csv")).expect_err("missing");
    assert!(matches!(err.problem, TraceProblem::Io(_)), "{err}");
    let binary = dir.path().join("binary.csv");
    std::fs::write(&binary, [0xff, 0xfe, 0x00, 0x01]).expect("write");
    assert_eq!(
        Trace::load(&binary).expect_err("binary").problem,
        TraceProblem::Encoding
    );
}

#[test]
fn json_traces() {
    let bare = r#"[{"t": 0, "x": 0.4, "y": 0.1, "z": 0.3}, {"t": 0.1, "x": 0.4, "y": 0.2, "z": 0.3}]"#;
    let trace = Trace::parse(bare.as_bytes(), TraceFormat::sniff(bare.as_bytes()), "a.json").expect("valid");
    assert_eq!(trace.samples()[1].p, Point3::new(0.4, 0.2, 0.3));
    let wrapped = format!("{{\"samples\": {bare}}}");
    assert_eq!(TraceFormat::sniff(wrapped.as_bytes()), TraceFormat::Json);
    assert!(Trace::parse(wrapped.as_bytes(), TraceFormat::Json, "b.json").is_ok());

    let broken = "[{\"t\": 0, \"x\": 0.4,\n \"y\": oops}]";
    let err = Trace::parse(broken.as_bytes(), TraceFormat::Json, "c.json").expect_err("syntax");
    assert!(
        matches!(
            err.location,
            Location::Line {
                line: 2,
                column: Some(_)
            }
        ),
        "{err}"
    );
    let typo = r#"[{"t": 0, "x": 0.4, "y": 0.1, "zz": 0.3}]"#;
    assert!(Trace::parse(typo.as_bytes(), TraceFormat::Json, "d.json").is_err());
    let backwards = r#"[{"t": 1, "x": 0.4, "y": 0.1, "z": 0.3}, {"t": 0.5, "x": 0.4, "y": 0.1, "z": 0.3}]"#;
    let err = Trace::parse(backwards.as_bytes(), TraceFormat::Json, "e.json").expect_err("backwards");
    assert_eq!(err.location, Location::Sample(1));
    assert!(err.to_string().starts_with("e.json: sample 1: time"), "{err}");
}

#[test]
fn irregular_samples_are_resampled_to_the_control_period() {
    // Samples at 0, 0.03, 0.2 (a gap) and 0.26; x moves linearly with t.
    let trace =
        csv("t,x,y,z\n10.0,0.0,0.1,0.2\n10.03,0.03,0.1,0.2\n10.2,0.2,0.1,0.2\n10.26,0.26,0.1,0.2\n").expect("valid");
    let points = trace.resample(0.05);
    assert_eq!(points.len(), 6, "0, 0.05, …, 0.25");
    for (k, p) in points.iter().enumerate() {
        assert!((p.x - 0.05 * k as f64).abs() < 1e-12, "tick {k}: {p}");
    }
    assert_eq!(trace.position_at(-1.0), trace.samples()[0].p);
    assert_eq!(trace.position_at(100.0), trace.samples()[3].p);
}

#[test]
fn csv_round_trip() {
    let trace = synth::generate(TraceSet::Set2, 3, 1, 12.0);
    let back = Trace::parse(trace.to_csv().as_bytes(), TraceFormat::Csv, trace.name()).expect("reads back");
    assert_eq!(back, trace);
}

fn mean_speed(trace: &Trace) -> f64 {
    let moving: Vec<_> = trace.samples().iter().filter(|s| s.t >= synth::IDLE_S).collect();
    let path: f64 = moving.windows(2).map(|w| (w[1].p - w[0].p).norm()).sum();
    path / (moving[moving.len() - 1].t - moving[0].t)
}

#[test]
fn generated_sets_have_their_shape() {
    for set in TraceSet::GENERATED {
        for index in 0..5 {
            let trace = synth::generate(set, 7, index, 40.0);
            assert_eq!(trace, synth::generate(set, 7, index, 40.0), "deterministic");
            assert!((trace.duration() - 40.0).abs() < 1e-9);
            let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            for s in trace.samples() {
                for a in 0..3 {
                    lo[a] = lo[a].min(s.p[a]);
                    hi[a] = hi[a].max(s.p[a]);
                }
            }
            let tremor = 0.003;
            assert!(
                lo[0] >= 0.30 - tremor && hi[0] <= 0.60 + tremor,
                "{set} x range {lo:?} {hi:?}"
            );
            let (z_lo, z_hi) = if set == TraceSet::Set3 {
                (0.50, 0.80)
            } else {
                (-0.10, 0.50)
            };
            assert!(
                lo[2] >= z_lo - tremor && hi[2] <= z_hi + tremor,
                "{set} z range {lo:?} {hi:?}"
            );
            let sweep = hi[1] - lo[1];
            let (s_lo, s_hi) = if set == TraceSet::Set3 {
                (0.40, 0.90)
            } else {
                (0.75, 1.25)
            };
            assert!(sweep > s_lo && sweep < s_hi, "{set} sweeps {sweep} m along y");
            // The hand idles for 5 s at its first point.
            let first = trace.samples()[0].p;
            for s in trace.samples().iter().take_while(|s| s.t < synth::IDLE_S) {
                assert!(
                    (s.p - first).norm() < 2.0 * tremor,
                    "{set} moved during the idle at {}",
                    s.t
                );
            }
        }
        assert_ne!(synth::generate(set, 7, 0, 20.0), synth::generate(set, 8, 0, 20.0));
    }
    assert_ne!(
        synth::generate(TraceSet::Train, 7, 0, 20.0).samples()[600].p,
        synth::generate(TraceSet::Set1, 7, 0, 20.0).samples()[600].p
    );
}

#[test]
fn set2_is_about_twice_as_fast_and_motion_is_smooth() {
    let speed = |set| {
        (0..10)
            .map(|i| mean_speed(&synth::generate(set, 5, i, 40.0)))
            .sum::<f64>()
            / 10.0
    };
    let ratio = speed(TraceSet::Set2) / speed(TraceSet::Set1);
    assert!(ratio > 1.6 && ratio < 2.5, "set2/set1 speed ratio {ratio}");
    // Minimum-jerk sweeps: hand speed stays below 1 m/s and acceleration is human-scale once the
    // tremor is averaged out (0.1 s windows).
    let trace = synth::generate(TraceSet::Set2, 5, 0, 40.0);
    let smooth: Vec<Point3<f64>> = trace.resample(0.1);
    for w in smooth.windows(3) {
        let v = (w[2] - w[0]).norm() / 0.2;
        let a = (w[2].coords - 2.0 * w[1].coords + w[0].coords).norm() / 0.01;
        assert!(v < 1.0 && a < 3.0, "v {v} m/s, a {a} m/s²");
    }
}

#[test]
fn most_set1_traces_collide_if_followed_exactly() {
    let setup = crate::common::setup();
    let b = &setup.scene.boxes[0];
    let hits = (0..20)
        .filter(|&i| {
            synth::generate(TraceSet::Set1, 11, i, 40.0)
                .resample(0.05)
                .iter()
                .any(|p| {
                    let inside_box = ((p - b.center).abs() - b.half_extents()).iter().all(|d| *d < 0.0);
                    inside_box || p.z < 0.0
                })
        })
        .count();
    assert!(
        hits >= 15,
        "only {hits} of 20 set1 traces pass through the box or the table"
    );
}
