//! Our types as the SDK's: colours, poses, points, text fields, and write errors with the file they were for.

use std::path::Path;

use nalgebra::{Isometry3, Point3};
use re_sdk_types::AnyValues;
use re_sdk_types::archetypes::Transform3D;
use re_sdk_types::components::{Color, Text};
use re_sdk_types::datatypes::Quaternion;

use crate::record::RecordError;

pub(super) fn write_error(path: &Path) -> impl Fn(re_sdk::RecordingStreamError) -> RecordError + '_ {
    move |e| RecordError::Write {
        path: path.to_owned(),
        message: e.to_string(),
    }
}

pub(super) fn color([r, g, b]: [u8; 3], alpha: u8) -> Color {
    Color::from_unmultiplied_rgba(r, g, b, alpha)
}

pub(super) fn quaternion(iso: &Isometry3<f64>) -> Quaternion {
    let q = iso.rotation.quaternion();
    Quaternion::from_xyzw([q.i as f32, q.j as f32, q.k as f32, q.w as f32])
}

/// A rigid transform, clearing the transform's other fields (for static poses).
pub(super) fn transform(iso: &Isometry3<f64>) -> Transform3D {
    let t = iso.translation.vector;
    Transform3D::from_translation_rotation([t.x as f32, t.y as f32, t.z as f32], quaternion(iso))
}

/// A pose update: only translation and rotation are written (a third of a full transform's
/// columns), as nothing else ever changes.
pub(super) fn pose_update(iso: &Isometry3<f64>) -> Transform3D {
    let t = iso.translation.vector;
    Transform3D::update_fields()
        .with_translation([t.x as f32, t.y as f32, t.z as f32])
        .with_quaternion(quaternion(iso))
}

pub(super) fn point(p: &Point3<f64>) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}
/// Fields as a property the viewer shows: each a text component.
pub(super) fn text_values(fields: &[(String, String)]) -> AnyValues {
    fields
        .iter()
        // A field needs a name (only an empty key fails).
        .filter_map(|(key, value)| Some((re_sdk::ComponentIdentifier::try_new(key).ok()?, value)))
        .fold(AnyValues::default(), |values, (key, value)| {
            values.with_component::<Text>(key, [value.clone()])
        })
}
