//! The ROS 2 bridge's names and frames (the graph itself is tested against Cyclone DDS in
//! tests/python/ros2_check.py).

use shared_control::api::ros2::target_in_base;
use shared_control::ros2::Ros2Options;
use shared_control::ros2::msgs::{Header, Point, Pose, PoseStamped};

fn options(namespace: &str) -> Ros2Options {
    Ros2Options {
        domain_id: 0,
        namespace: namespace.to_owned(),
    }
}

#[test]
fn topics_are_under_the_namespace() {
    let root = options("/");
    assert_eq!(root.topic("joint_states").expect("name").to_string(), "/joint_states");
    assert_eq!(
        root.topic("shared_control/target").expect("name").to_string(),
        "/shared_control/target"
    );
    let cell = options("/cell1");
    assert_eq!(
        cell.topic("joint_states").expect("name").to_string(),
        "/cell1/joint_states"
    );
    assert_eq!(
        cell.topic("shared_control/status").expect("name").to_string(),
        "/cell1/shared_control/status"
    );
    assert_eq!(
        options("/cell1/").topic("joint_states").expect("name").to_string(),
        "/cell1/joint_states"
    );
}

#[test]
fn bad_namespaces_and_domains_are_refused_with_the_reason() {
    for namespace in ["cell1", "/two words", "/a//b"] {
        let error = match options(namespace).checked() {
            Ok(_) => panic!("namespace {namespace:?} accepted"),
            Err(e) => e.to_string(),
        };
        assert!(error.contains(namespace.trim_end_matches('/')), "{namespace}: {error}");
    }
    let error = Ros2Options {
        domain_id: 233,
        namespace: "/".to_owned(),
    }
    .checked()
    .expect_err("domain 233")
    .to_string();
    assert!(error.contains("0 to 232"), "{error}");
}

fn target(frame: &str, x: f64, y: f64, z: f64) -> PoseStamped {
    PoseStamped {
        header: Header {
            frame_id: frame.to_owned(),
            ..Header::default()
        },
        pose: Pose {
            position: Point { x, y, z },
            ..Pose::default()
        },
    }
}

#[test]
fn targets_are_read_in_base_and_base_link_is_turned_by_pi() {
    let p = target_in_base(&target("base", 0.4, 0.2, 0.3)).expect("base");
    assert_eq!((p.x, p.y, p.z), (0.4, 0.2, 0.3));
    let p = target_in_base(&target("", 0.4, 0.2, 0.3)).expect("no frame");
    assert_eq!((p.x, p.y, p.z), (0.4, 0.2, 0.3));
    // ur_description: base = Rz(π)·base_link.
    let p = target_in_base(&target("/base_link", 0.4, 0.2, 0.3)).expect("base_link");
    assert_eq!((p.x, p.y, p.z), (-0.4, -0.2, 0.3));
    let error = target_in_base(&target("tool0", 0.0, 0.0, 0.1)).expect_err("tool0");
    assert!(error.contains("`tool0`") && error.contains("ignored"), "{error}");
}
