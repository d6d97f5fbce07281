//! The UR5's visual meshes under `urdf/meshes/ur5/` (issue 25): each file is the one its
//! provenance names (sha256), a glTF binary whose vertices are in its mesh frame, and, placed
//! at its origin in `visuals.toml`, it sits where the primitives of its link are. The meshes
//! split the arm's housings between links differently from our hand-drawn primitives, so the
//! test is containment with a margin, not equality; a wrong origin (ROS 1's frame convention
//! for ROS 2's, a flipped sign) moves a mesh by a link's length, which it catches (checked
//! against the ROS 1 origins below).

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;
use sha2::{Digest, Sha256};
use shared_control::robot::Primitive;
use shared_control::robot::mesh;

use crate::common::setup;

#[derive(Deserialize)]
struct Visuals {
    mesh: Vec<MeshVisual>,
}

#[derive(Deserialize)]
struct MeshVisual {
    file: String,
    link: String,
    xyz: [f64; 3],
    rpy: [f64; 3],
}

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("urdf/meshes/ur5")
}

/// An axis-aligned box: (lowest, highest) corner.
type Aabb = (Point3<f64>, Point3<f64>);

fn union(a: Aabb, b: Aabb) -> Aabb {
    (a.0.inf(&b.0), a.1.sup(&b.1))
}

/// The box around `local` (in some frame) placed by `pose`.
fn placed(pose: &Isometry3<f64>, (lo, hi): Aabb) -> Aabb {
    let corners = (0..8).map(|k| {
        Point3::new(
            if k & 1 == 0 { lo.x } else { hi.x },
            if k & 2 == 0 { lo.y } else { hi.y },
            if k & 4 == 0 { lo.z } else { hi.z },
        )
    });
    corners.map(|c| pose * c).fold(
        (Point3::from([f64::INFINITY; 3]), Point3::from([f64::NEG_INFINITY; 3])),
        |(lo, hi), p| (lo.inf(&p), hi.sup(&p)),
    )
}

/// The glb's vertices' box in its mesh frame, from its POSITION accessors' min and max (the
/// glTF spec requires them); its nodes must carry no transform.
fn glb_bounds(bytes: &[u8], name: &str) -> Aabb {
    assert_eq!(&bytes[0..4], b"glTF", "{name}: not glTF binary");
    assert_eq!(
        u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes")),
        2,
        "{name}: glTF 2"
    );
    let json_length = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as usize;
    assert_eq!(&bytes[16..20], b"JSON", "{name}: the first chunk is its JSON");
    let gltf: serde_json::Value = serde_json::from_slice(&bytes[20..20 + json_length]).expect("glTF JSON");
    for node in gltf["nodes"].as_array().expect("nodes") {
        for transform in ["matrix", "translation", "rotation", "scale"] {
            assert!(
                node.get(transform).is_none(),
                "{name}: a node has a {transform}: vertices not in the mesh frame"
            );
        }
    }
    let accessors = gltf["accessors"].as_array().expect("accessors");
    let mut bounds: Option<Aabb> = None;
    for mesh in gltf["meshes"].as_array().expect("meshes") {
        for primitive in mesh["primitives"].as_array().expect("primitives") {
            let accessor = &accessors[primitive["attributes"]["POSITION"].as_u64().expect("POSITION") as usize];
            let corner = |key: &str| {
                let v: Vec<f64> = accessor[key]
                    .as_array()
                    .expect("min and max")
                    .iter()
                    .filter_map(|x| x.as_f64())
                    .collect();
                Point3::new(v[0], v[1], v[2])
            };
            let b = (corner("min"), corner("max"));
            bounds = Some(bounds.map_or(b, |a| union(a, b)));
        }
    }
    bounds.expect("some geometry")
}

/// The primitive's box in its own frame.
fn primitive_bounds(primitive: &Primitive) -> Aabb {
    let half = match *primitive {
        Primitive::Box { half_extents } => half_extents,
        Primitive::Cylinder { radius, half_length } => Vector3::new(radius, radius, half_length),
        Primitive::Capsule { radius, half_length } => Vector3::new(radius, radius, half_length + radius),
        Primitive::Sphere { radius } => Vector3::repeat(radius),
    };
    (Point3::from(-half), Point3::from(half))
}

/// How far a mesh may stand out of its link's primitives' box (m): the meshes give the joint
/// housings (0.06 m in radius) to the links differently, the upper arm's mesh holding the
/// elbow's, say, which our primitives give the forearm.
const MARGIN_M: f64 = 0.07;

/// `mesh` sits where `primitives` are: its centre inside their box, and it inside their box
/// grown by [`MARGIN_M`].
fn sits_in(mesh: Aabb, primitives: Aabb) -> bool {
    let centre = nalgebra::center(&mesh.0, &mesh.1);
    let inside = |p: &Point3<f64>, (lo, hi): Aabb| (0..3).all(|i| lo[i] <= p[i] && p[i] <= hi[i]);
    let margin = Vector3::repeat(MARGIN_M);
    let grown = (primitives.0 - margin, primitives.1 + margin);
    inside(&centre, primitives) && inside(&mesh.0, grown) && inside(&mesh.1, grown)
}

fn volume((lo, hi): Aabb) -> f64 {
    let d = (hi - lo).map(|v| v.max(0.0));
    d.x * d.y * d.z
}

#[test]
fn the_meshes_are_the_ones_their_provenance_names_and_cover_their_links() {
    let s = setup();
    let provenance = std::fs::read_to_string(dir().join("PROVENANCE.md")).expect("PROVENANCE.md");
    let visuals: Visuals =
        toml::from_str(&std::fs::read_to_string(dir().join("visuals.toml")).expect("visuals.toml")).expect("TOML");
    assert_eq!(
        visuals.mesh.len(),
        7,
        "base, shoulder, upper arm, forearm, three wrists"
    );
    let mut results = Vec::new();
    for visual in &visuals.mesh {
        let bytes = std::fs::read(dir().join(&visual.file)).expect("mesh file");
        let digest: String = Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect();
        let row = provenance
            .lines()
            .find(|l| l.starts_with(&format!("| `{}` |", visual.file)))
            .unwrap_or_else(|| panic!("{} is not in PROVENANCE.md", visual.file));
        assert!(
            row.contains(&digest),
            "{}: sha256 {digest} is not the one PROVENANCE.md gives",
            visual.file
        );

        let link = s
            .arm
            .link(&visual.link)
            .unwrap_or_else(|| panic!("no link {}", visual.link));
        let origin = Isometry3::from_parts(
            Translation3::from(Vector3::from(visual.xyz)),
            UnitQuaternion::from_euler_angles(visual.rpy[0], visual.rpy[1], visual.rpy[2]),
        );
        let mesh = placed(&origin, glb_bounds(&bytes, &visual.file));
        let primitives = s
            .arm
            .collision_shapes()
            .iter()
            .filter(|shape| shape.link == link)
            .map(|shape| placed(&shape.origin, primitive_bounds(&shape.primitive)))
            .reduce(union)
            .unwrap_or_else(|| panic!("{} has no primitive", visual.link));
        // With ROS 1's origin (the identity: its meshes sit at its own link frames), every
        // link but the two at the base must fail.
        let wrong = placed(&Isometry3::identity(), glb_bounds(&bytes, &visual.file));
        let overlap = (mesh.0.sup(&primitives.0), mesh.1.inf(&primitives.1));
        let iou = volume(overlap) / (volume(mesh) + volume(primitives) - volume(overlap));
        let centres = (nalgebra::center(&mesh.0, &mesh.1) - nalgebra::center(&primitives.0, &primitives.1)).norm();
        println!(
            "{}: mesh {:?}–{:?}, primitives {:?}–{:?}, IoU {iou:.2}, centres {:.1} mm apart",
            visual.file,
            mesh.0.coords.as_slice(),
            mesh.1.coords.as_slice(),
            primitives.0.coords.as_slice(),
            primitives.1.coords.as_slice(),
            centres * 1e3
        );
        results.push((
            visual.file.clone(),
            sits_in(mesh, primitives),
            sits_in(wrong, primitives),
        ));
    }
    for (file, sits, wrong_sits) in &results {
        assert!(sits, "{file} is not where its link's primitives are");
        assert!(
            !wrong_sits || file == "shoulder.glb" || file == "base.glb",
            "{file}: ROS 1's origin passes too: the test sees nothing"
        );
    }
}

#[test]
fn the_urdf_draws_every_link_with_its_mesh_at_its_origin() {
    let urdf = urdf_rs::read_from_string(shared_control::config::embedded::URDF).expect("the shipped URDF");
    let visuals: Visuals =
        toml::from_str(&std::fs::read_to_string(dir().join("visuals.toml")).expect("visuals.toml")).expect("TOML");
    for visual in &visuals.mesh {
        let link = urdf.links.iter().find(|l| l.name == visual.link).expect("the link");
        assert_eq!(link.visual.len(), 1, "{}: one visual, its mesh", visual.link);
        let v = &link.visual[0];
        match &v.geometry {
            urdf_rs::Geometry::Mesh { filename, .. } => {
                assert_eq!(filename, &format!("meshes/ur5/{}", visual.file), "{}", visual.link)
            }
            other => panic!("{}: a {other:?}, not its mesh", visual.link),
        }
        for (urdf_value, toml_value) in v
            .origin
            .xyz
            .iter()
            .chain(v.origin.rpy.iter())
            .zip(visual.xyz.iter().chain(&visual.rpy))
        {
            assert!(
                (urdf_value - toml_value).abs() < 1e-9,
                "{}: origin {:?} against {:?}",
                visual.link,
                v.origin,
                (visual.xyz, visual.rpy)
            );
        }
        // The collision geometry stays primitive: what every distance is computed on.
        assert!(!link.collision.is_empty(), "{}", visual.link);
        assert!(
            link.collision
                .iter()
                .all(|c| !matches!(c.geometry, urdf_rs::Geometry::Mesh { .. })),
            "{}",
            visual.link
        );
    }
}

#[test]
fn the_arm_decodes_every_mesh_it_draws_as_the_file_bounds_it() {
    let s = setup();
    let visuals = s.arm.visual_meshes();
    assert_eq!(visuals.len(), 7, "the shipped UR5 has seven meshes");
    let decoded = mesh::shipped_visuals(visuals).expect("every shipped mesh decodes");
    for (visual, parts) in decoded {
        let file = visual.filename.trim_start_matches("meshes/ur5/");
        let bytes = std::fs::read(dir().join(file)).expect("the glb");
        let expected = glb_bounds(&bytes, file);
        let mut lo = Point3::from([f64::INFINITY; 3]);
        let mut hi = Point3::from([f64::NEG_INFINITY; 3]);
        for part in parts.iter() {
            assert_eq!(part.normals.len(), part.positions.len(), "{file}");
            assert!(!part.triangles.is_empty(), "{file}");
            assert!(
                part.triangles
                    .iter()
                    .flatten()
                    .all(|&i| (i as usize) < part.positions.len()),
                "{file}: an index past the vertices"
            );
            for n in &part.normals {
                let length = Vector3::new(n[0], n[1], n[2]).norm();
                assert!((length - 1.0).abs() < 1e-4, "{file}: a normal of length {length}");
            }
            for p in &part.positions {
                let p = Point3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]));
                lo = lo.inf(&p);
                hi = hi.sup(&p);
            }
            // Normals point out of the housing: the faces wind counter-clockwise seen from
            // outside, as glTF asks (the enclosed volume is positive), and the vertex normals
            // agree with the faces they join (a flipped cross product would make them all
            // disagree).
            let vertex = |i: u32| Vector3::from(part.positions[i as usize]).cast::<f64>();
            let (mut volume, mut agreeing) = (0.0, 0usize);
            for &[a, b, c] in &part.triangles {
                let (pa, pb, pc) = (vertex(a), vertex(b), vertex(c));
                volume += pa.dot(&pb.cross(&pc)) / 6.0;
                let face = (pb - pa).cross(&(pc - pa));
                agreeing += [a, b, c]
                    .iter()
                    .filter(|&&i| Vector3::from(part.normals[i as usize]).cast::<f64>().dot(&face) > 0.0)
                    .count();
            }
            assert!(volume > 0.0, "{file}: a part encloses {volume} m³");
            assert!(
                agreeing * 10 >= part.triangles.len() * 3 * 9,
                "{file}: {agreeing} of {} vertex normals agree with their faces",
                part.triangles.len() * 3
            );
        }
        assert!(
            (lo - expected.0).norm() < 1e-6 && (hi - expected.1).norm() < 1e-6,
            "{file}: decoded bounds {lo:?}–{hi:?}, the accessors' {expected:?}"
        );
    }
}

#[test]
fn a_broken_or_missing_mesh_is_an_error_that_names_it() {
    let bytes = std::fs::read(dir().join("wrist3.glb")).expect("the glb");
    let e = mesh::decode_glb(&bytes[..bytes.len() / 2], "cut.glb").expect_err("half a file");
    assert!(e.to_string().starts_with("mesh cut.glb: "), "{e}");
    let e = mesh::decode_glb(b"not a mesh at all", "text.glb").expect_err("not glTF");
    assert!(e.to_string().starts_with("mesh text.glb: "), "{e}");
    let e = mesh::shipped("meshes/ur10/base.glb").expect_err("not shipped");
    assert!(e.to_string().contains("meshes/ur10/base.glb"), "{e}");
}
