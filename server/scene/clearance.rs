//! Exact minimum distance between the arm's link geometry and the scene: d_O of the reward (29),
//! and the collision test (d_O ≤ 0). Computed with parry; parry speaks glam, so this is the one
//! place where nalgebra poses are converted.

use std::f64::consts::PI;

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
    /// No motion of the arm changes this shape's distance to the table (see
    /// [`table_invariant`]), so it is not checked against the table.
    table_invariant: bool,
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

/// Configurations spread over the joint ranges (a Kronecker sequence, clipped to ±π): enough to
/// tell a shape whose height never changes from one that moves.
fn spread_configurations(arm: &Arm, count: usize) -> Vec<crate::robot::JointVector> {
    let limits = arm.limits();
    let steps = [0.618_034, 0.414_214, 0.732_051, 0.236_068, 0.645_751, 0.316_625];
    (1..=count)
        .map(|k| {
            crate::robot::JointVector::from_fn(|j, _| {
                let (lo, hi) = (limits.lower[j].max(-PI), limits.upper[j].min(PI));
                lo + (hi - lo) * (k as f64 * steps[j % steps.len()]).fract()
            })
        })
        .collect()
}

/// Whether the shape's distance to the table is the same in every configuration: true of the
/// base, and of everything turning only about vertical or table-parallel axes it is symmetric
/// about (the UR5's shoulder housing stands 29 mm above its mounting surface whatever the
/// joints do). Such a distance says nothing about how the arm moves; counted in d_O it would
/// put a constant floor under r_O (29) in every step, so these shapes are checked against
/// the boxes only.
fn table_invariant(
    arm: &Arm,
    link: LinkId,
    origin: &Isometry3<f64>,
    shape: &dyn Shape,
    table: &(Pose, HalfSpace),
) -> bool {
    if arm.is_mounted(link) {
        return true;
    }
    let distances: Vec<f64> = spread_configurations(arm, 24)
        .iter()
        .filter_map(|q| {
            let world = to_pose(&(arm.pose(q).link(link) * origin));
            query::distance(&world, shape, &table.0, &table.1)
                .ok()
                .map(|d| d.distance)
        })
        .collect();
    let (lo, hi) = distances
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
            (lo.min(*d), hi.max(*d))
        });
    hi - lo < 1e-9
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
        let table = scene.table.map(|t| {
            (
                Pose::from_translation(Vec3::new(0.0, 0.0, t.height)),
                HalfSpace::new(Vec3::Z),
            )
        });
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
                    table_invariant: table
                        .as_ref()
                        .is_some_and(|t| table_invariant(arm, s.link, &origin, shape.as_ref(), t)),
                    origin,
                    shape,
                }
            })
            .collect();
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
    /// nothing to collide with. Shapes whose height no joint can change (the base, the shoulder
    /// housing) are not checked against the table they stand on.
    pub fn nearest(&self, pose: &ArmPose) -> Option<Nearest> {
        self.nearest_among(pose, |i| self.boxes[i].0)
    }

    /// [`Clearance::nearest`] with each box where `now` has it (the scene this clearance was made
    /// for, at one instant: the same boxes, moved; see [`Scene::at`]).
    pub fn nearest_in(&self, pose: &ArmPose, now: &Scene) -> Option<Nearest> {
        debug_assert_eq!(
            now.boxes.len(),
            self.boxes.len(),
            "a clearance measures the scene it was made for"
        );
        self.nearest_among(pose, |i| match now.boxes.get(i) {
            Some(b) => Pose::from_translation(Vec3::new(b.center.x, b.center.y, b.center.z)),
            None => self.boxes[i].0,
        })
    }

    fn nearest_among(&self, pose: &ArmPose, box_pose: impl Fn(usize) -> Pose) -> Option<Nearest> {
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
                && !s.table_invariant
            {
                // A half-space against a convex shape is always supported.
                if let Ok(d) = query::distance(&world, s.shape.as_ref(), table_pose, half_space) {
                    consider(d.distance, s.link, Obstacle::Table);
                }
            }
            for (i, (_, shape)) in self.boxes.iter().enumerate() {
                if let Ok(d) = query::distance(&world, s.shape.as_ref(), &box_pose(i), shape.as_ref()) {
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

    /// d_O with each box where `now` has it ([`Clearance::nearest_in`]).
    pub fn min_distance_in(&self, pose: &ArmPose, now: &Scene) -> f64 {
        self.nearest_in(pose, now).map_or(f64::INFINITY, |n| n.distance)
    }
}
