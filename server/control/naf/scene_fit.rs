//! Whether a scene is one a learned policy was trained for: the notice the console shows on a
//! learned lane when it is not (issue 39). A policy learns only the scenes it was trained in; in
//! another its commands are extrapolation, which the out-of-distribution monitor may or may not
//! catch (a dragged box read 111× the threshold; a second box, which the `paper` features cannot
//! see, reads nothing at all). The operator is told what differs, in words, before it matters.
//!
//! A `paper`-layout policy was trained in one scene, its setup's, recorded in its provenance as
//! `training_scene`; a `scene`/`links` policy in random scenes of up to [`BOX_SLOTS`] boxes, some
//! crossing the table at up to [`MAX_CROSSING_SPEED_M_S`] (see [`crate::scene::random`]).

use nalgebra::{Point3, Vector3};

use super::features::{BOX_SLOTS, FeatureLayout};
use crate::scene::random::MAX_CROSSING_SPEED_M_S;
use crate::scene::{BoxObstacle, Scene};

/// Differences smaller than this (m) are the same scene: a drag let go where it started.
const SAME_PLACE_M: f64 = 0.01;

/// What a policy was trained in, as its file records it.
#[derive(Debug, Clone, PartialEq)]
pub enum TrainedScenes {
    /// One scene, every episode (`--scenes setup`).
    Setup(Scene),
    /// Random scenes (`--scenes varied`).
    Varied,
    /// A `paper`-layout policy whose provenance names no scene (made before issue 39): nothing
    /// can be said.
    Unknown,
}

/// Why `scene` is not one a policy with `layout`, trained in `trained`, learnt; `None` when it
/// is (or when nothing is known to compare it with).
pub fn scene_notice(layout: FeatureLayout, trained: &TrainedScenes, scene: &Scene) -> Option<String> {
    let differences = match (layout, trained) {
        (FeatureLayout::Paper, TrainedScenes::Setup(training)) => one_scene_differences(training, scene),
        (FeatureLayout::Paper, _) => return None,
        (FeatureLayout::Scene | FeatureLayout::Links, _) => varied_differences(scene),
    };
    (!differences.is_empty()).then(|| {
        format!(
            "not the scene its policy was trained in: {}. Its commands here are untested; the MPC is made for any scene",
            differences.join("; ")
        )
    })
}

/// How `scene` differs from the one scene a `paper` policy was trained in, whose features hold
/// the first box's centre only.
fn one_scene_differences(training: &Scene, scene: &Scene) -> Vec<String> {
    let mut out = Vec::new();
    match (training.table, scene.table) {
        (Some(a), Some(b)) if (a.height - b.height).abs() > SAME_PLACE_M => out.push(format!(
            "the table top is at z = {:.2} m, it was trained with z = {:.2} m",
            b.height, a.height
        )),
        (Some(_), None) => out.push("there is no table, it was trained with one".to_owned()),
        (None, Some(_)) => out.push("there is a table, it was trained with none".to_owned()),
        _ => {}
    }
    match (training.boxes.first(), scene.boxes.first()) {
        (Some(a), Some(b)) => {
            if (a.center - b.center).norm() > SAME_PLACE_M {
                out.push(format!(
                    "box `{}` is at {}, it was trained with it at {}",
                    b.name,
                    metres(&b.center),
                    metres(&a.center)
                ));
            }
            if (a.size - b.size).amax() > SAME_PLACE_M {
                out.push(format!(
                    "box `{}` measures {}, it was trained with {}",
                    b.name,
                    size(&b.size),
                    size(&a.size)
                ));
            }
            if b.moves() && !a.moves() {
                out.push(format!("box `{}` moves, it was trained with it standing still", b.name));
            }
        }
        (Some(a), None) => out.push(format!("there is no box, it was trained with `{}`", a.name)),
        (None, Some(b)) => out.push(format!("box `{}` was not there in training", b.name)),
        (None, None) => {}
    }
    let unseen: Vec<&str> = scene.boxes.iter().skip(1).map(|b| b.name.as_str()).collect();
    if !unseen.is_empty() {
        out.push(format!(
            "it sees the first box only, not {}",
            unseen.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
        ));
    }
    out
}

/// How `scene` lies outside the random scenes a `scene`/`links` policy was trained in.
fn varied_differences(scene: &Scene) -> Vec<String> {
    let mut out = Vec::new();
    if scene.boxes.len() > BOX_SLOTS {
        out.push(format!(
            "it sees the {BOX_SLOTS} boxes nearest its tool, and the scene has {}",
            scene.boxes.len()
        ));
    }
    for b in &scene.boxes {
        let speed = top_speed(b);
        if speed > MAX_CROSSING_SPEED_M_S + 1e-9 {
            out.push(format!(
                "box `{}` moves at up to {speed:.2} m/s, it was trained with boxes crossing at up to {MAX_CROSSING_SPEED_M_S} m/s",
                b.name
            ));
        }
    }
    out
}

/// The fastest a box goes (m/s): its constant velocity, or its path's fastest segment.
fn top_speed(b: &BoxObstacle) -> f64 {
    match &b.path {
        None => b.velocity.norm(),
        Some(path) => {
            let mut from = (0.0, b.center);
            let mut top: f64 = 0.0;
            for w in &path.waypoints {
                let dt = w.t - from.0;
                if dt > 0.0 {
                    top = top.max((w.center - from.1).norm() / dt);
                }
                from = (w.t, w.center);
            }
            top
        }
    }
}

/// A position to the centimetre, with no "-0.00".
fn metres(p: &Point3<f64>) -> String {
    let cm = |v: f64| if v.abs() < 0.005 { 0.0 } else { v };
    format!("({:.2}, {:.2}, {:.2}) m", cm(p.x), cm(p.y), cm(p.z))
}

fn size(s: &Vector3<f64>) -> String {
    format!("{:.2} × {:.2} × {:.2} m", s.x, s.y, s.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Table;

    fn scene(boxes: &[(&str, [f64; 3], [f64; 3])]) -> Scene {
        Scene {
            table: Some(Table { height: 0.0 }),
            boxes: boxes
                .iter()
                .map(|(name, c, s)| BoxObstacle {
                    name: (*name).to_owned(),
                    center: Point3::from(*c),
                    size: Vector3::from(*s),
                    velocity: Vector3::zeros(),
                    path: None,
                })
                .collect(),
        }
    }

    fn paper() -> Scene {
        scene(&[("box", [0.45, 0.15, 0.15], [0.2, 0.3, 0.3])])
    }

    #[test]
    fn the_training_scene_and_a_drag_let_go_where_it_started_say_nothing() {
        let trained = TrainedScenes::Setup(paper());
        assert_eq!(scene_notice(FeatureLayout::Paper, &trained, &paper()), None);
        let nudged = scene(&[("box", [0.455, 0.15, 0.15], [0.2, 0.3, 0.3])]);
        assert_eq!(scene_notice(FeatureLayout::Paper, &trained, &nudged), None);
    }

    #[test]
    fn a_moved_box_and_a_second_one_are_named() {
        let trained = TrainedScenes::Setup(paper());
        let moved = scene(&[
            ("box", [0.45, -0.20, 0.15], [0.2, 0.3, 0.3]),
            ("post", [0.3, 0.3, 0.2], [0.04, 0.04, 0.4]),
        ]);
        let notice = scene_notice(FeatureLayout::Paper, &trained, &moved).unwrap_or_default();
        assert!(notice.contains("box `box` is at (0.45, -0.20, 0.15) m"), "{notice}");
        assert!(notice.contains("trained with it at (0.45, 0.15, 0.15) m"), "{notice}");
        assert!(notice.contains("not `post`"), "{notice}");
        let mut moving = paper();
        moving.boxes[0].velocity = Vector3::new(0.1, 0.0, 0.0);
        let notice = scene_notice(FeatureLayout::Paper, &trained, &moving).unwrap_or_default();
        assert!(notice.contains("moves"), "{notice}");
    }

    #[test]
    fn a_policy_of_unknown_training_says_nothing_and_a_varied_one_counts_boxes_and_speed() {
        let crowded = scene(&[
            ("a", [0.3, 0.3, 0.1], [0.1, 0.1, 0.2]),
            ("b", [0.5, 0.3, 0.1], [0.1, 0.1, 0.2]),
            ("c", [0.3, -0.3, 0.1], [0.1, 0.1, 0.2]),
            ("d", [0.5, -0.3, 0.1], [0.1, 0.1, 0.2]),
        ]);
        assert_eq!(
            scene_notice(FeatureLayout::Paper, &TrainedScenes::Unknown, &crowded),
            None
        );
        let notice = scene_notice(FeatureLayout::Links, &TrainedScenes::Varied, &crowded).unwrap_or_default();
        assert!(
            notice.contains("the 3 boxes nearest its tool, and the scene has 4"),
            "{notice}"
        );
        assert_eq!(
            scene_notice(FeatureLayout::Links, &TrainedScenes::Varied, &paper()),
            None
        );
        let mut fast = paper();
        fast.boxes[0].velocity = Vector3::new(0.5, 0.0, 0.0);
        let notice = scene_notice(FeatureLayout::Scene, &TrainedScenes::Varied, &fast).unwrap_or_default();
        assert!(notice.contains("0.50 m/s"), "{notice}");
    }
}
