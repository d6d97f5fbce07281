//! The obstacle model of the MPC, eq. (38d): every sphere of the cover stays outside each box's
//! over-approximating ellipsoid grown by the sphere's radius (the paper's, RA-L 2019, Sec. II.C),
//! or outside the box itself (the operator profile's [`MpcObstacle::Box`]: the exact
//! sphere-to-box distance, linearised per step, so the arm may pass as close as its own
//! geometry allows), and entirely above the table. Each constraint is a function g(c) ≥ 0 of a
//! sphere centre c; the QP uses its linearisation in q through the centre's point Jacobian. A box that
//! moves is constrained where it is predicted to be at each step, O_{t+k|t} = O_t + k τs v_t (the
//! constant-velocity prediction, as for the reference): [`SphereConstraint::predicted`].

use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::robot::{Arm, SphereCover};
use crate::scene::{BoxObstacle, Ellipsoid, Scene, box_distance_and_direction};

/// Which shape of each box the MPC keeps its spheres out of (`[mpc] obstacle`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MpcObstacle {
    /// The paper's ellipsoid through the box's corners: smooth, but 7–11 cm outside its faces.
    #[default]
    Ellipsoid,
    /// The box itself: g = dist(c, box) − r, the exact distance, whose gradient is the unit
    /// direction away from the nearest point (continuous outside the box).
    Box,
}

/// What a sphere must stay clear of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Keepout {
    /// Outside this ellipsoid, grown by the sphere's radius.
    Ellipsoid(Ellipsoid),
    /// At least the sphere's radius from this axis-aligned box (centre, half-extents).
    Box {
        center: Point3<f64>,
        half_extents: Vector3<f64>,
    },
    /// Above the table plane at this height.
    Table(f64),
}

/// One constraint g(c) ≥ 0 on one sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereConstraint {
    /// Index into the cover's spheres.
    pub sphere: usize,
    pub keepout: Keepout,
    /// The box (index into the scene's boxes) an ellipsoid is around; `None` for the table.
    pub obstacle: Option<usize>,
}

impl Keepout {
    /// The box `b` itself, as a keep-out.
    pub fn of_box(b: &BoxObstacle) -> Self {
        Self::Box {
            center: b.center,
            half_extents: b.half_extents(),
        }
    }
}

impl SphereConstraint {
    /// Moves the keep-out to where `now` has its box (the scene at this tick, [`Scene::at`]).
    pub fn observe(&mut self, now: &Scene) {
        if let Some(b) = self.obstacle.and_then(|i| now.boxes.get(i)) {
            match self.keepout {
                Keepout::Ellipsoid(_) => self.keepout = Keepout::Ellipsoid(b.ellipsoid()),
                Keepout::Box { .. } => self.keepout = Keepout::of_box(b),
                Keepout::Table(_) => {}
            }
        }
    }

    /// The constraint `ahead` seconds later, its box moved on at its velocity in `now` (O_{t+k|t}).
    pub fn predicted(&self, now: &Scene, ahead: f64) -> Self {
        match (self.obstacle.and_then(|i| now.boxes.get(i)), self.keepout) {
            (Some(b), Keepout::Ellipsoid(e)) => Self {
                keepout: Keepout::Ellipsoid(Ellipsoid {
                    center: e.center + b.velocity * ahead,
                    ..e
                }),
                ..*self
            },
            (Some(b), Keepout::Box { center, half_extents }) => Self {
                keepout: Keepout::Box {
                    center: center + b.velocity * ahead,
                    half_extents,
                },
                ..*self
            },
            _ => *self,
        }
    }

    /// g and ∂g/∂c for a sphere of radius `r` at centre `c`.
    ///
    /// Ellipsoid: g = ‖D(c − c_e)‖ − 1 with D = diag(1/(a_i + r)): the same feasible set as the
    /// squared form ‖D(c − c_e)‖² ≥ 1, but its linearisation stays accurate far from the
    /// surface. Table: g = c_z − r − h, in metres.
    pub fn margin(&self, c: &Point3<f64>, r: f64) -> (f64, Vector3<f64>) {
        match self.keepout {
            Keepout::Ellipsoid(e) => {
                let scale = e.semi_axes.map(|a| 1.0 / (a + r));
                let scaled = (c - e.center).component_mul(&scale);
                let norm = scaled.norm().max(1e-9);
                (norm - 1.0, scaled.component_mul(&scale) / norm)
            }
            Keepout::Box { center, half_extents } => {
                let (distance, direction) = box_distance_and_direction(&center, &half_extents, c);
                (distance - r, direction)
            }
            Keepout::Table(h) => (c.z - r - h, Vector3::z()),
        }
    }

    /// Roughly how many metres one unit of g is, to rank constraints of both kinds by
    /// closeness: the smallest grown semi-axis for an ellipsoid, 1 for the table.
    pub fn metres_per_unit(&self, r: f64) -> f64 {
        match self.keepout {
            Keepout::Ellipsoid(e) => e.semi_axes.min() + r,
            Keepout::Box { .. } | Keepout::Table(_) => 1.0,
        }
    }
}

/// Every constraint the MPC imposes at each predicted step: each sphere against each box
/// ellipsoid, and against the table, except where the table constraint is constant. A sphere
/// whose centre lies on the axis of every joint that moves it, or is moved only about the
/// vertical base axis, never changes height whatever q is (the shoulder sphere; a sphere on
/// the lift axis over the lift housing): its table constraint is left out rather than made
/// permanently infeasible, since the mounting it covers stands on the table.
pub fn constraints_for(arm: &Arm, cover: &SphereCover, scene: &Scene, model: MpcObstacle) -> Vec<SphereConstraint> {
    let mut out = Vec::new();
    for (sphere, height_fixed) in cover.height_fixed(arm).into_iter().enumerate() {
        for (i, b) in scene.boxes.iter().enumerate() {
            out.push(SphereConstraint {
                sphere,
                keepout: match model {
                    MpcObstacle::Ellipsoid => Keepout::Ellipsoid(b.ellipsoid()),
                    MpcObstacle::Box => Keepout::of_box(b),
                },
                obstacle: Some(i),
            });
        }
        if let Some(table) = scene.table
            && !height_fixed
        {
            out.push(SphereConstraint {
                sphere,
                keepout: Keepout::Table(table.height),
                obstacle: None,
            });
        }
    }
    out
}
