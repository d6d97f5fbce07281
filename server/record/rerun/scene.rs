//! The scene's entities: the table, and each box with its MPC ellipsoid, logged again only where it has moved.

use super::*;

use nalgebra::Point3;
use re_sdk::RecordingStream;
use re_sdk_types::archetypes::{Boxes3D, Ellipsoids3D, LineStrips3D, Points3D, ViewCoordinates};
use re_sdk_types::components::FillMode;

use crate::config::Setup;
use crate::record::RecordError;
use crate::record::blueprint::paths;

/// Logs a box (its body and its MPC ellipsoid) where it is, at the stream's current time.
pub(super) fn log_box(s: &RecordingStream, b: &crate::scene::BoxObstacle) -> Result<(), re_sdk::RecordingStreamError> {
    let (entity, body, ellipsoid) = box_entities(b);
    s.log(entity.as_str(), &body)?;
    s.log(format!("{entity}/ellipsoid").as_str(), &ellipsoid)
}

/// A box that has moved less than this (m) since it was logged is not logged again.
pub(super) const BOX_MOVED_M: f64 = 1e-4;

/// A box's entity path, its solid body and its MPC ellipsoid (wireframe), where it is now.
pub(super) fn box_entities(b: &crate::scene::BoxObstacle) -> (String, Boxes3D, Ellipsoids3D) {
    let h = b.half_extents();
    let e = b.ellipsoid();
    (
        format!("world/obstacles/{}", b.name),
        Boxes3D::from_centers_and_half_sizes([point(&b.center)], [[h.x as f32, h.y as f32, h.z as f32]])
            .with_colors([color([120, 120, 120], 255)])
            .with_fill_mode(FillMode::Solid)
            .with_labels([b.name.as_str()]),
        Ellipsoids3D::from_centers_and_half_sizes(
            [point(&e.center)],
            [[e.semi_axes.x as f32, e.semi_axes.y as f32, e.semi_axes.z as f32]],
        )
        .with_colors([color([200, 200, 200], 90)])
        .with_fill_mode(FillMode::MajorWireframe),
    )
}

impl RerunRecording {
    pub(super) fn log_scene(&self, setup: &Setup) -> Result<(), RecordError> {
        let s = &self.stream;
        let err = write_error(&self.path);
        s.log_static(paths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP())
            .map_err(&err)?;
        if let Some(table) = setup.scene.table {
            // The table is a half-space; draw a 1.6 m square slab of it around the arm's reach.
            s.log_static(
                "world/table",
                &Boxes3D::from_centers_and_half_sizes([[0.3, 0.0, (table.height - 0.01) as f32]], [[0.8, 0.8, 0.01]])
                    .with_colors([color([150, 120, 90], 255)])
                    .with_fill_mode(FillMode::Solid),
            )
            .map_err(&err)?;
        }
        // Boxes are temporal data, not static: static data would hide any motion, scripted or
        // dragged by the operator. One that moves along a path is logged at every step
        // ([`RerunRecording::step`]); one that stands still once, at the start.
        s.set_duration_secs(TIMELINE, 0.0);
        for b in setup.scene.boxes.iter().filter(|b| !b.moves()) {
            log_box(s, b).map_err(&err)?;
        }
        s.log_static(
            "world/reference",
            &Points3D::update_fields()
                .with_colors([color(REFERENCE, 255)])
                .with_radii([0.015]),
        )
        .map_err(&err)?;
        s.log_static(
            "world/reference/trail",
            &LineStrips3D::update_fields()
                .with_colors([color(REFERENCE, 160)])
                .with_radii([0.003]),
        )
        .map_err(&err)
    }

    /// Logs box `index` at `center` (at the stream's current time) unless it is logged there
    /// already; an index the scene does not have is ignored.
    pub(super) fn place_box(&mut self, index: usize, center: Point3<f64>) -> Result<(), RecordError> {
        let Some((b, logged)) = self.boxes.get_mut(index) else {
            return Ok(());
        };
        if *logged && (b.center - center).norm() < BOX_MOVED_M {
            return Ok(());
        }
        b.center = center;
        *logged = true;
        log_box(&self.stream, b).map_err(write_error(&self.path))
    }
}
