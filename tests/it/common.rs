//! Helpers shared by the integration tests.

use nalgebra::{Isometry3, Matrix4, Rotation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use shared_control::config::Setup;
use shared_control::robot::{Arm, JointVector};

/// Runs the `shared-control` binary with `args`.
pub fn shared_control(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_shared-control"))
        .args(args)
        .output()
        .expect("binary runs")
}

pub fn setup() -> Setup {
    Setup::embedded().expect("embedded defaults load")
}

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// A random configuration within the limits (±π for unbounded joints).
pub fn random_q(arm: &Arm, rng: &mut ChaCha8Rng) -> JointVector {
    let l = arm.limits();
    JointVector::from_fn(|i, _| {
        let lo = l.lower[i].max(-std::f64::consts::PI);
        let hi = l.upper[i].min(std::f64::consts::PI);
        rng.random_range(lo..hi)
    })
}

/// Standard DH parameters (d, a, α) of a UR arm.
pub struct Dh {
    pub d: [f64; 6],
    pub a: [f64; 6],
    pub alpha: [f64; 6],
}

pub const UR5_DH: Dh = Dh {
    d: [0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823],
    a: [0.0, -0.425, -0.39225, 0.0, 0.0, 0.0],
    alpha: [
        std::f64::consts::FRAC_PI_2,
        0.0,
        0.0,
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        0.0,
    ],
};

pub const UR10_DH: Dh = Dh {
    d: [0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922],
    a: [0.0, -0.612, -0.5723, 0.0, 0.0, 0.0],
    alpha: UR5_DH.alpha,
};

/// The DH closed form T_0^6(q) = Π Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i).
pub fn dh_forward(dh: &Dh, q: &JointVector) -> Isometry3<f64> {
    let mut t = Matrix4::identity();
    for i in 0..6 {
        let (st, ct) = q[i].sin_cos();
        let (sa, ca) = dh.alpha[i].sin_cos();
        #[rustfmt::skip]
        let a = Matrix4::new(
            ct, -st * ca, st * sa, dh.a[i] * ct,
            st, ct * ca, -ct * sa, dh.a[i] * st,
            0.0, sa, ca, dh.d[i],
            0.0, 0.0, 0.0, 1.0,
        );
        t *= a;
    }
    let rotation = Rotation3::from_matrix_unchecked(t.fixed_view::<3, 3>(0, 0).into_owned());
    Isometry3::from_parts(
        Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]).into(),
        UnitQuaternion::from_rotation_matrix(&rotation),
    )
}

/// A UR URDF in the layout of Universal Robots' ROS 2 description (mesh geometry, no
/// acceleration limits), for the arm with DH parameters `dh`.
pub fn ros_style_ur_urdf(name: &str, dh: &Dh) -> String {
    let h = std::f64::consts::FRAC_PI_2;
    let pi = std::f64::consts::PI;
    let link = |n: &str| {
        format!(
            r#"<link name="{n}"><visual><geometry><mesh filename="package://ur_description/meshes/{n}.dae"/></geometry></visual><collision><geometry><mesh filename="package://ur_description/meshes/{n}.stl"/></geometry></collision></link>"#
        )
    };
    let joint = |n: &str, p: &str, c: &str, xyz: [f64; 3], rpy: [f64; 3]| {
        format!(
            r#"<joint name="{n}" type="revolute"><parent link="{p}"/><child link="{c}"/><origin xyz="{} {} {}" rpy="{} {} {}"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14"/></joint>"#,
            xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]
        )
    };
    let fixed = |n: &str, p: &str, c: &str, rpy: [f64; 3]| {
        format!(
            r#"<joint name="{n}" type="fixed"><parent link="{p}"/><child link="{c}"/><origin xyz="0 0 0" rpy="{} {} {}"/></joint>"#,
            rpy[0], rpy[1], rpy[2]
        )
    };
    let mut s = format!(r#"<?xml version="1.0"?><robot name="{name}">"#);
    for n in [
        "base_link",
        "base_link_inertia",
        "shoulder_link",
        "upper_arm_link",
        "forearm_link",
        "wrist_1_link",
        "wrist_2_link",
        "wrist_3_link",
    ] {
        s += &link(n);
    }
    for n in ["flange", "tool0", "base"] {
        s += &format!(r#"<link name="{n}"/>"#);
    }
    s += &fixed(
        "base_link-base_link_inertia",
        "base_link",
        "base_link_inertia",
        [0.0, 0.0, pi],
    );
    s += &joint(
        "shoulder_pan_joint",
        "base_link_inertia",
        "shoulder_link",
        [0.0, 0.0, dh.d[0]],
        [0.0; 3],
    );
    s += &joint(
        "shoulder_lift_joint",
        "shoulder_link",
        "upper_arm_link",
        [0.0; 3],
        [h, 0.0, 0.0],
    );
    s += &joint(
        "elbow_joint",
        "upper_arm_link",
        "forearm_link",
        [dh.a[1], 0.0, 0.0],
        [0.0; 3],
    );
    s += &joint(
        "wrist_1_joint",
        "forearm_link",
        "wrist_1_link",
        [dh.a[2], 0.0, dh.d[3]],
        [0.0; 3],
    );
    s += &joint(
        "wrist_2_joint",
        "wrist_1_link",
        "wrist_2_link",
        [0.0, -dh.d[4], 0.0],
        [h, 0.0, 0.0],
    );
    s += &joint(
        "wrist_3_joint",
        "wrist_2_link",
        "wrist_3_link",
        [0.0, dh.d[5], 0.0],
        [h, pi, pi],
    );
    s += &fixed("wrist_3-flange", "wrist_3_link", "flange", [0.0, -h, -h]);
    s += &fixed("flange-tool0", "flange", "tool0", [h, 0.0, h]);
    s += &fixed("base_link-base_fixed_joint", "base_link", "base", [0.0, 0.0, pi]);
    s + "</robot>"
}

/// The library's trace straight through the default box.
pub fn through_box_trace() -> shared_control::reference::Trace {
    let setup = setup();
    let b = &setup.scene.boxes[0];
    shared_control::reference::synth::through_box(&b.name, b.center, b.size).expect("valid trace")
}
