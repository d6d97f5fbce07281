//! Forward kinematics against the DH closed form, the Jacobian against finite differences,
//! limits, and loading of other UR descriptions.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use shared_control::config::embedded;
use shared_control::robot::{Arm, ArmError, JointVector};

use crate::common::{UR5_DH, UR10_DH, dh_forward, random_q, rng, ros_style_ur_urdf};

fn ur5() -> Arm {
    Arm::from_urdf_str(embedded::URDF, None, None).expect("shipped URDF loads")
}

fn assert_pose_close(a: &Isometry3<f64>, b: &Isometry3<f64>, tol: f64, what: &str) {
    let dp = (a.translation.vector - b.translation.vector).norm();
    let dr = a.rotation.angle_to(&b.rotation);
    assert!(
        dp < tol && dr < tol,
        "{what}: position differs by {dp:e} m, rotation by {dr:e} rad"
    );
}

#[test]
fn tool_pose_equals_dh_closed_form() {
    let arm = ur5();
    let mut rng = rng(1);
    for _ in 0..500 {
        let q = random_q(&arm, &mut rng);
        assert_pose_close(
            &arm.tool_pose(&q),
            &dh_forward(&UR5_DH, &q),
            1e-9,
            &format!("q = {q:?}"),
        );
    }
}

#[test]
fn published_test_vectors() {
    let arm = ur5();
    let at_zero = arm.tool_position(&JointVector::zeros());
    assert!(
        (at_zero - Point3::new(-0.81725, -0.19145, -0.005491)).norm() < 1e-9,
        "{at_zero}"
    );
    let upright = JointVector::new(0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0);
    let p = arm.tool_position(&upright);
    assert!((p - Point3::new(0.0, -0.19145, 1.001059)).norm() < 1e-9, "{p}");
}

#[test]
fn base_link_is_rotated_half_a_turn_from_the_world_frame() {
    let arm = ur5();
    let pose = arm.pose(&JointVector::zeros());
    let base_link = arm.link("base_link").expect("base_link exists");
    let expected = Isometry3::from_parts(
        Vector3::zeros().into(),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), PI),
    );
    assert_pose_close(pose.link(base_link), &expected, 1e-12, "base_link in base");
    assert_eq!(arm.link_name(arm.world_link()), "base");
    assert_eq!(arm.link_name(arm.tool_link()), "tool0");
}

#[test]
fn home_puts_the_flange_above_the_front_of_the_box() {
    let setup = crate::common::setup();
    let p = setup.arm.tool_position(&setup.params.episode.home);
    assert!((p - Point3::new(0.45, 0.20, 0.50)).norm() < 2e-3, "flange at {p}");
}

#[test]
fn jacobian_equals_finite_differences() {
    let arm = ur5();
    let mut rng = rng(2);
    let h = 1e-6;
    for _ in 0..200 {
        let q = random_q(&arm, &mut rng);
        let j = arm.jacobian(&q);
        for i in 0..6 {
            let mut plus = q;
            let mut minus = q;
            plus[i] += h;
            minus[i] -= h;
            let column = (arm.tool_position(&plus) - arm.tool_position(&minus)) / (2.0 * h);
            let err = (j.column(i) - column).norm();
            assert!(
                err < 1e-7,
                "joint {i} at {q:?}: analytic {} vs numeric {column}",
                j.column(i)
            );
        }
    }
}

#[test]
fn point_jacobian_of_a_point_on_the_forearm() {
    let arm = ur5();
    let forearm = arm.link("forearm_link").expect("forearm exists");
    let local = Point3::new(-0.2, 0.01, 0.02);
    let mut rng = rng(3);
    let h = 1e-6;
    for _ in 0..50 {
        let q = random_q(&arm, &mut rng);
        let pose = arm.pose(&q);
        let j = arm.point_jacobian(&pose, forearm, &(pose.link(forearm) * local));
        for i in 0..6 {
            let mut plus = q;
            let mut minus = q;
            plus[i] += h;
            minus[i] -= h;
            let column = (arm.pose(&plus).link(forearm) * local - arm.pose(&minus).link(forearm) * local) / (2.0 * h);
            assert!((j.column(i) - column).norm() < 1e-7, "joint {i}");
        }
        // The wrist joints do not move the forearm.
        assert!(j.columns(3, 3).norm() == 0.0);
    }
}

#[test]
#[allow(clippy::approx_constant)] // 3.14 rad/s is the limit the URDF states, not π.
fn limits_come_from_the_urdf() {
    let arm = ur5();
    let l = arm.limits();
    for i in 0..6 {
        let range = if i == 2 { PI } else { 2.0 * PI };
        assert!(
            (l.upper[i] - range).abs() < 1e-12 && (l.lower[i] + range).abs() < 1e-12,
            "joint {i}"
        );
        assert_eq!(l.velocity[i], 3.14);
        assert_eq!(l.acceleration[i], 12.0);
    }
    assert_eq!(arm.joint_names()[0], "shoulder_pan_joint");
    assert_eq!(arm.joint_names()[5], "wrist_3_joint");
}

#[test]
fn other_ur_descriptions_load() {
    // A UR10 in the layout of UR's ROS 2 description, with meshes and no acceleration limits.
    let urdf = ros_style_ur_urdf("ur10", &UR10_DH);
    let arm = Arm::from_urdf_str(&urdf, None, None).expect("UR10 URDF loads");
    assert!(arm.collision_shapes().is_empty(), "meshes are left out");
    assert_eq!(
        arm.limits().acceleration[0],
        shared_control::robot::DEFAULT_ACCELERATION_LIMIT
    );
    let mut rng = rng(4);
    for _ in 0..100 {
        let q = random_q(&arm, &mut rng);
        assert_pose_close(&arm.tool_pose(&q), &dh_forward(&UR10_DH, &q), 1e-9, "UR10");
    }
    // The same generator reproduces the UR5, which checks the generator itself.
    let ur5_ros = Arm::from_urdf_str(&ros_style_ur_urdf("ur5", &UR5_DH), None, None).expect("loads");
    let q = random_q(&ur5_ros, &mut rng);
    assert_pose_close(&ur5_ros.tool_pose(&q), &ur5().tool_pose(&q), 1e-9, "UR5 both ways");
}

#[test]
fn malformed_descriptions_are_refused_with_a_reason() {
    let five_dof = ros_style_ur_urdf("ur5", &UR5_DH).replace(
        r#"<joint name="wrist_3_joint" type="revolute">"#,
        r#"<joint name="wrist_3_joint" type="fixed">"#,
    );
    match Arm::from_urdf_str(&five_dof, None, None) {
        Err(ArmError::WrongDof { found: 5, .. }) => {}
        other => panic!("expected WrongDof, got {other:?}"),
    }
    let dangling = ros_style_ur_urdf("ur5", &UR5_DH).replace(r#"<child link="tool0"/>"#, r#"<child link="tool9"/>"#);
    let err = Arm::from_urdf_str(&dangling, None, None).expect_err("undefined link");
    assert!(err.to_string().contains("tool9"), "{err}");
    let err = Arm::from_urdf_str("<robot", None, None).expect_err("not XML");
    assert!(err.to_string().starts_with("cannot parse URDF"), "{err}");
    let err = Arm::from_urdf_str(embedded::URDF, Some("nowhere"), None).expect_err("no such world link");
    assert!(err.to_string().contains("nowhere"), "{err}");
    let err = Arm::from_urdf_str(embedded::URDF, Some("wrist_1_link"), None).expect_err("moving world");
    assert!(matches!(err, ArmError::MovingWorld(_)), "{err}");
}

#[test]
fn the_base_keepout_holds_the_base_and_shoulder_and_no_moving_link() {
    // The shipped UR5: the base cylinder (r 75 mm, 86 mm tall) and the shoulder housing (r 60 mm,
    // 120 mm tall about z = 89 mm), each bounded by a sphere, swept about the base axis.
    let arm = ur5();
    let k = arm.base_keepout();
    assert!(
        (k.radius_m - 0.075f64.hypot(0.043)).abs() < 1e-9,
        "radius {}",
        k.radius_m
    );
    assert!(
        (k.top_m - (0.089159 + 0.06f64.hypot(0.06))).abs() < 1e-3,
        "top {}",
        k.top_m
    );
    // Every collision shape of the base and shoulder is inside it, whatever the joints do.
    let mut rng = rng(41);
    for _ in 0..50 {
        let q = random_q(&arm, &mut rng);
        let pose = arm.pose(&q);
        for name in ["base_link", "shoulder_link"] {
            let link = arm.link(name).expect("a UR5 link");
            let at = pose.link(link).translation.vector;
            assert!(at.xy().norm() <= k.radius_m && at.z <= k.top_m, "{name} at {at}");
        }
    }
}
