//! Exact minimum distance between the arm's link geometry and the scene: d_O of the reward (29),
//! and the collision test (d_O ≤ 0). Computed with parry; parry speaks glam, so this is the one
//! place where nalgebra poses are converted.

use nalgebra::Isometry3;
use parry3d_f64::math::{Pose, Rot3, Vec3};
use parry3d_f64::query;
use parry3d_f64::shape::{Ball, Capsule, ConvexPolyhedron, Cuboid, Cylinder, HalfSpace, Shape};

use super::Scene;
use crate::robot::{Arm, ArmPose, LinkId, Primitive};

/// What the distance is measured to for each box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ObstacleModel {
    /// The box itself (what the reward and collisions normally use).
    #[default]
    Exact,
    /// The box's over-approximating ellipsoid ([`super::BoxObstacle::ellipsoid`]), the MPC's
    /// conservative model; training against it reproduces the paper's blue curve of Fig. 4.
    Ellipsoid,
}

/// Which obstacle a distance was measured to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Obstacle {
    Table,
    /// Index into [`Scene::boxes`].
    Box(usize),
}

/// The closest pair found by [`Clearance::nearest`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// Separation in metres; 0 when the shapes touch or overlap.
    pub distance: f64,
    pub link: LinkId,
    pub obstacle: Obstacle,
}

struct ArmShape {
    link: LinkId,
    mounted: bool,
    origin: Isometry3<f64>,
    shape: Box<dyn Shape>,
}

/// Distance queries between one arm and one scene, with the parry shapes built once.
pub struct Clearance {
    arm_shapes: Vec<ArmShape>,
    table: Option<(Pose, HalfSpace)>,
    boxes: Vec<(Pose, Box<dyn Shape>)>,
}

/// A convex polyhedron just containing the ellipsoid: 24 × 12 latitude–longitude vertices on
/// the ellipsoid scaled by 1/cos²(π/12), so that its faces lie outside the ellipsoid.
fn ellipsoid_hull(semi_axes: &nalgebra::Vector3<f64>) -> Option<ConvexPolyhedron> {
    let (around, down) = (24, 12);
    let grow = 1.0 / (std::f64::consts::PI / down as f64).cos().powi(2);
    let mut points = Vec::with_capacity(around * (down + 1));
    for i in 0..=down {
        let polar = std::f64::consts::PI * i as f64 / down as f64;
        for j in 0..around {
            let azimuth = std::f64::consts::TAU * j as f64 / around as f64;
            points.push(Vec3::new(
                semi_axes.x * grow * polar.sin() * azimuth.cos(),
                semi_axes.y * grow * polar.sin() * azimuth.sin(),
                semi_axes.z * grow * polar.cos(),
            ));
        }
    }
    ConvexPolyhedron::from_convex_hull(&points)
}

fn to_pose(iso: &Isometry3<f64>) -> Pose {
    let t = iso.translation.vector;
    let q = iso.rotation.quaternion();
    Pose::from_parts(Vec3::new(t.x, t.y, t.z), Rot3::from_xyzw(q.i, q.j, q.k, q.w))
}

impl Clearance {
    /// Prepares the queries for `arm` among `scene`, measuring to the boxes themselves.
    pub fn new(arm: &Arm, scene: &Scene) -> Self {
        Self::with_model(arm, scene, ObstacleModel::Exact)
    }

    /// Prepares the queries, measuring to each box as `model` says.
    pub fn with_model(arm: &Arm, scene: &Scene, model: ObstacleModel) -> Self {
        // parry's cylinders and capsules run along y; URDF's along z.
        let z_to_y = Isometry3::rotation(nalgebra::Vector3::x() * std::f64::consts::FRAC_PI_2);
        let arm_shapes = arm
            .collision_shapes()
            .iter()
            .map(|s| {
                let (shape, origin): (Box<dyn Shape>, _) = match s.primitive {
                    Primitive::Box { half_extents } => (
                        Box::new(Cuboid::new(Vec3::new(half_extents.x, half_extents.y, half_extents.z))),
                        s.origin,
                    ),
                    Primitive::Cylinder { radius, half_length } => {
                        (Box::new(Cylinder::new(half_length, radius)), s.origin * z_to_y)
                    }
                    Primitive::Capsule { radius, half_length } => {
                        (Box::new(Capsule::new_y(half_length, radius)), s.origin * z_to_y)
                    }
                    Primitive::Sphere { radius } => (Box::new(Ball::new(radius)), s.origin),
                };
                ArmShape {
                    link: s.link,
                    mounted: arm.is_mounted(s.link),
                    origin,
                    shape,
                }
            })
            .collect();
        let table = scene.table.map(|t| {
            (
                Pose::from_translation(Vec3::new(0.0, 0.0, t.height)),
                HalfSpace::new(Vec3::Z),
            )
        });
        let boxes = scene
            .boxes
            .iter()
            .map(|b| {
                let h = b.half_extents();
                let pose = Pose::from_translation(Vec3::new(b.center.x, b.center.y, b.center.z));
                let cuboid = || -> Box<dyn Shape> { Box::new(Cuboid::new(Vec3::new(h.x, h.y, h.z))) };
                let shape: Box<dyn Shape> = match model {
                    ObstacleModel::Exact => cuboid(),
                    ObstacleModel::Ellipsoid => match ellipsoid_hull(&b.ellipsoid().semi_axes) {
                        Some(hull) => Box::new(hull),
                        None => {
                            tracing::warn!(name = %b.name, "no ellipsoid hull for this box; using the box");
                            cuboid()
                        }
                    },
                };
                (pose, shape)
            })
            .collect();
        Self {
            arm_shapes,
            table,
            boxes,
        }
    }

    /// The closest link–obstacle pair at the configuration of `pose`, or `None` when there is
    /// nothing to collide with. Links mounted with the base are not checked against the table
    /// they stand on.
    pub fn nearest(&self, pose: &ArmPose) -> Option<Nearest> {
        let mut best: Option<Nearest> = None;
        let mut consider = |distance: f64, link: LinkId, obstacle: Obstacle| {
            if best.is_none_or(|b| distance < b.distance) {
                best = Some(Nearest {
                    distance,
                    link,
                    obstacle,
                });
            }
        };
        for s in &self.arm_shapes {
            let world = to_pose(&(pose.link(s.link) * s.origin));
            if let Some((table_pose, half_space)) = &self.table
                && !s.mounted
            {
                // A half-space against a convex shape is always supported.
                if let Ok(d) = query::distance(&world, s.shape.as_ref(), table_pose, half_space) {
                    consider(d.distance, s.link, Obstacle::Table);
                }
            }
            for (i, (box_pose, shape)) in self.boxes.iter().enumerate() {
                if let Ok(d) = query::distance(&world, s.shape.as_ref(), box_pose, shape.as_ref()) {
                    consider(d.distance, s.link, Obstacle::Box(i));
                }
            }
        }
        best
    }

    /// d_O: the minimum distance between the arm and every obstacle (m), +∞ with no obstacles.
    pub fn min_distance(&self, pose: &ArmPose) -> f64 {
        self.nearest(pose).map_or(f64::INFINITY, |n| n.distance)
    }
}
