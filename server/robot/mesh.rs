//! The arm's visual meshes: which mesh file each link's URDF visual names, and those files
//! decoded into triangles for the viewers that take geometry rather than files (the Rerun
//! recordings, the meshcat mirror). The shipped meshes (`urdf/meshes/`, glTF binary) are
//! embedded in the binary; the console's page loads the same files over HTTP.
//!
//! Only what drawing needs is read: positions, normals (computed where a file has none, as
//! glTF's spec asks of viewers), triangle indices and each part's base colour. Distances never
//! use these meshes: collision geometry stays the URDF's primitives and the sphere covers.

use std::borrow::Cow;
use std::collections::HashMap;
use std::sync::{Arc, LazyLock, Mutex};

use nalgebra::{Isometry3, Matrix4, Point3, Vector3};
use rust_embed::RustEmbed;

use super::arm::LinkId;

/// A URDF visual that is a mesh file, fixed to a link.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkMesh {
    pub link: LinkId,
    /// Pose of the mesh frame in the link frame (the visual's `<origin>`).
    pub origin: Isometry3<f64>,
    /// The file as the URDF names it (`meshes/ur5/base.glb`), relative to the URDF.
    pub filename: String,
    /// The URDF's `scale` (1 unless it says otherwise).
    pub scale: Vector3<f64>,
}

/// One part of a mesh file (a glTF primitive: one material), in the mesh frame, as vertex
/// buffers (`[f32; 3]`, the layout every viewer takes).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshPart {
    pub positions: Vec<[f32; 3]>,
    /// Unit normals, one per vertex.
    pub normals: Vec<[f32; 3]>,
    pub triangles: Vec<[u32; 3]>,
    /// The part's material colour (linear RGBA, 0–1).
    pub base_colour: [f32; 4],
}

impl MeshPart {
    /// Relative lightness (0–1) of the part's material.
    pub fn lightness(&self) -> f32 {
        let [r, g, b, _] = self.base_colour;
        (0.2126 * r + 0.7152 * g + 0.0722 * b).clamp(0.0, 1.0)
    }

    /// The part drawn in `rgb` (a lane's colour): shaded by its material's lightness, so the
    /// housing's dark and light parts stay apart (the UR5's are 5–50 % light: 0.6–1.0 × `rgb`).
    pub fn tinted(&self, rgb: [u8; 3]) -> [u8; 3] {
        let shade = 0.55 + 0.9 * self.lightness();
        rgb.map(|c| (f32::from(c) * shade).round().min(255.0) as u8)
    }
}

/// Why a mesh could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    #[error("mesh {0}: not among the meshes shipped under urdf/meshes/")]
    NotShipped(String),
    #[error("mesh {file}: {message}")]
    Invalid { file: String, message: String },
}

/// The shipped meshes, embedded (served at `/urdf/meshes/` as well).
#[derive(RustEmbed)]
#[folder = "urdf/meshes/"]
struct Shipped;

/// The bytes of a shipped mesh file, by its path under `urdf/meshes/` (`ur5/base.glb`).
pub fn shipped_file(path: &str) -> Option<Cow<'static, [u8]>> {
    Shipped::get(path).map(|f| f.data)
}

/// The decoded parts of the shipped mesh a URDF names (`meshes/ur5/base.glb`), decoded once
/// per process.
pub fn shipped(filename: &str) -> Result<Arc<[MeshPart]>, MeshError> {
    static DECODED: LazyLock<Mutex<HashMap<String, Arc<[MeshPart]>>>> = LazyLock::new(Default::default);
    let mut decoded = DECODED.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some(parts) = decoded.get(filename) {
        return Ok(parts.clone());
    }
    let path = filename.strip_prefix("meshes/").unwrap_or(filename);
    let bytes = shipped_file(path).ok_or_else(|| MeshError::NotShipped(filename.to_owned()))?;
    let parts: Arc<[MeshPart]> = decode_glb(&bytes, filename)?.into();
    decoded.insert(filename.to_owned(), parts.clone());
    Ok(parts)
}

/// A mesh visual with its decoded parts.
pub type DecodedVisual<'a> = (&'a LinkMesh, Arc<[MeshPart]>);

/// Each of `visuals` (an arm's [`super::Arm::visual_meshes`]) with its decoded parts; an
/// error names the first that cannot be drawn.
pub fn shipped_visuals(visuals: &[LinkMesh]) -> Result<Vec<DecodedVisual<'_>>, MeshError> {
    visuals.iter().map(|v| Ok((v, shipped(&v.filename)?))).collect()
}

/// The triangle parts of a glTF binary file, with every node's transform applied (so the
/// vertices are in the file's frame); `file` names it in errors.
pub fn decode_glb(bytes: &[u8], file: &str) -> Result<Vec<MeshPart>, MeshError> {
    let invalid = |message: String| MeshError::Invalid {
        file: file.to_owned(),
        message,
    };
    let gltf = gltf::Gltf::from_slice(bytes).map_err(|e| invalid(e.to_string()))?;
    let blob = gltf.blob.as_deref();
    let scene = gltf
        .default_scene()
        .or_else(|| gltf.scenes().next())
        .ok_or_else(|| invalid("no scene".to_owned()))?;
    let mut parts = Vec::new();
    let mut stack: Vec<(gltf::Node, Matrix4<f32>)> = scene.nodes().map(|n| (n, Matrix4::identity())).collect();
    while let Some((node, parent)) = stack.pop() {
        let placed = parent * Matrix4::from(node.transform().matrix());
        if let Some(mesh) = node.mesh() {
            for primitive in mesh.primitives() {
                if primitive.mode() != gltf::mesh::Mode::Triangles {
                    return Err(invalid(format!(
                        "{:?} primitives are not drawn, only triangles",
                        primitive.mode()
                    )));
                }
                let reader = primitive.reader(|buffer| match buffer.source() {
                    gltf::buffer::Source::Bin => blob,
                    gltf::buffer::Source::Uri(_) => None,
                });
                let positions: Vec<[f32; 3]> = reader
                    .read_positions()
                    .ok_or_else(|| invalid("a primitive without positions (or an external buffer)".to_owned()))?
                    .map(|p| {
                        let p = placed.transform_point(&Point3::from(p));
                        [p.x, p.y, p.z]
                    })
                    .collect();
                let indices: Vec<u32> = match reader.read_indices() {
                    Some(indices) => indices.into_u32().collect(),
                    None => (0..positions.len() as u32).collect(),
                };
                if !indices.len().is_multiple_of(3) {
                    return Err(invalid(format!(
                        "{} indices do not make whole triangles",
                        indices.len()
                    )));
                }
                if let Some(bad) = indices.iter().find(|&&i| i as usize >= positions.len()) {
                    return Err(invalid(format!("index {bad} past the {} vertices", positions.len())));
                }
                let triangles: Vec<[u32; 3]> = indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
                let normals = match reader.read_normals() {
                    Some(normals) => {
                        let linear = placed.fixed_view::<3, 3>(0, 0).into_owned();
                        let normal_matrix = linear.try_inverse().map_or(linear, |m| m.transpose());
                        normals
                            .map(|n| unit(normal_matrix * Vector3::from(n)))
                            .collect::<Vec<_>>()
                    }
                    None => vertex_normals(&positions, &triangles),
                };
                if normals.len() != positions.len() {
                    return Err(invalid(format!(
                        "{} normals for {} vertices",
                        normals.len(),
                        positions.len()
                    )));
                }
                parts.push(MeshPart {
                    positions,
                    normals,
                    triangles,
                    base_colour: primitive.material().pbr_metallic_roughness().base_color_factor(),
                });
            }
        }
        stack.extend(node.children().map(|child| (child, placed)));
    }
    if parts.is_empty() {
        return Err(invalid("no triangles".to_owned()));
    }
    Ok(parts)
}

fn unit(v: Vector3<f32>) -> [f32; 3] {
    let n = v.try_normalize(1e-12).unwrap_or_else(Vector3::z);
    [n.x, n.y, n.z]
}

/// Smooth normals: each vertex's is the area-weighted mean of its triangles' normals.
fn vertex_normals(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Vec<[f32; 3]> {
    let mut sums = vec![Vector3::<f32>::zeros(); positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| Vector3::from(positions[i as usize]));
        // Twice the triangle's area, along its normal.
        let n = (b - a).cross(&(c - a));
        for i in t {
            sums[*i as usize] += n;
        }
    }
    sums.into_iter().map(unit).collect()
}
