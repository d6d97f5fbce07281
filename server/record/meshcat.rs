//! Mirrors the console to a running meshcat server (PyPI `meshcat`: `meshcat-server`), for users
//! of Drake or Pinocchio who watch their scenes there: the table, the boxes and their
//! ellipsoids, each lane's arm (the UR5's meshes, tinted in its controller's colour), and the
//! reference, under `/meshcat/shared-control`.
//!
//! meshcat's protocol is ZeroMQ REQ/REP: each command is a three-part message
//! `[type, path, msgpack {type, path, …}]` that the server answers with `ok`; objects are
//! three.js JSON (geometry, material, object with a column-major matrix); a mesh's vertex
//! buffers travel as msgpack extensions (typed arrays), as meshcat-python sends them. It is spoken here with
//! the pure-Rust `zeromq` crate and `rmp-serde`, not the `meshcat` crate, which builds libzmq
//! from source, pins old nalgebra and urdf-rs, and blocks forever when no server answers.
//!
//! The mirror is a task on the async side fed by the console's typed ticks ([`MirroredTick`]): a
//! slow or absent meshcat server makes it skip ticks, never delays one. Every connect and every request is
//! bounded by [`REQUEST_TIMEOUT`]; a failure is one warning, then a new attempt after [`RETRY`].

use std::sync::Arc;
use std::time::Duration;

use bytes::Bytes;
use nalgebra::{Isometry3, Matrix4, Point3, UnitQuaternion, Vector3};
use serde::Serialize;
use serde_json::{Value, json};
use tokio::sync::watch;
use zeromq::{ReqSocket, Socket, SocketRecv, SocketSend, ZmqMessage};

use crate::config::Setup;
use crate::control::{ControllerKind, lane_colours};
use crate::robot::mesh::{self, MeshPart};
use crate::robot::{JointVector, Primitive};

/// How long a connect or one command may take.
pub const REQUEST_TIMEOUT: Duration = Duration::from_secs(1);

/// Wait before trying a lost or missing meshcat server again.
pub const RETRY: Duration = Duration::from_secs(5);

/// Where our scene lives in meshcat's tree.
pub const ROOT: &str = "/meshcat/shared-control";

/// Why a meshcat command failed.
#[derive(Debug, thiserror::Error)]
pub enum MeshcatError {
    #[error("meshcat server {url}: no answer within {timeout:?} ({what})")]
    Timeout {
        url: String,
        what: &'static str,
        timeout: Duration,
    },
    #[error("meshcat server {url}: {message}")]
    Zmq { url: String, message: String },
    #[error("meshcat server {url} answered `{answer}` to {command} {path}")]
    Refused {
        url: String,
        command: String,
        path: String,
        answer: String,
    },
}

/// A connection to a meshcat server.
pub struct Meshcat {
    socket: ReqSocket,
    url: String,
}

/// three.js wants matrices column-major.
fn column_major(m: &Matrix4<f64>) -> Vec<f64> {
    m.as_slice().to_vec()
}

fn material(color: u32, opacity: f64, wireframe: bool) -> Value {
    json!({
        "uuid": "", "type": "MeshPhongMaterial", "color": color, "reflectivity": 0.5, "side": 2,
        "transparent": opacity < 1.0, "opacity": opacity, "linewidth": 1.0,
        "wireframe": wireframe, "wireframeLinewidth": 1.0, "vertexColors": 0,
    })
}

/// A three.js object (JSON format 4.5): one geometry drawn with one material, placed by its
/// column-major matrix in its parent.
#[derive(Serialize)]
struct ThreeObject<G> {
    metadata: Value,
    geometries: [G; 1],
    materials: [Value; 1],
    object: Value,
}

/// A three.js object: `geometry` (whose uuid is `{id}-geometry`) drawn with `material`, placed
/// by `matrix` in its parent.
fn three_object<G: Serialize>(id: &str, geometry: G, mut material: Value, matrix: &Matrix4<f64>) -> ThreeObject<G> {
    let material_id = format!("{id}-material");
    material["uuid"] = json!(material_id);
    ThreeObject {
        metadata: json!({ "version": 4.5, "type": "Object" }),
        geometries: [geometry],
        materials: [material],
        object: json!({
            "uuid": id, "type": "Mesh", "geometry": format!("{id}-geometry"), "material": material_id,
            "matrix": column_major(matrix),
        }),
    }
}

/// A three.js object of JSON `geometry` (a `BoxGeometry`, say).
fn object(id: &str, mut geometry: Value, material: Value, matrix: &Matrix4<f64>) -> ThreeObject<Value> {
    geometry["uuid"] = json!(format!("{id}-geometry"));
    three_object(id, geometry, material, matrix)
}

/// A three.js object of a mesh part.
fn mesh_object(id: &str, part: &MeshPart, material: Value, matrix: &Matrix4<f64>) -> ThreeObject<MeshGeometry> {
    three_object(id, MeshGeometry::of(id, part), material, matrix)
}

/// A typed array as meshcat's msgpack carries it (as meshcat-python sends them): an extension
/// holding the values' little-endian bytes, 22 for a `Uint32Array`, 23 for a `Float32Array`.
/// It is a quarter to a half of the size of the values as msgpack numbers.
struct TypedArray {
    extension: i8,
    bytes: Vec<u8>,
}

impl TypedArray {
    fn f32(values: impl Iterator<Item = f32>) -> Self {
        Self {
            extension: 23,
            bytes: values.flat_map(f32::to_le_bytes).collect(),
        }
    }

    fn u32(values: impl Iterator<Item = u32>) -> Self {
        Self {
            extension: 22,
            bytes: values.flat_map(u32::to_le_bytes).collect(),
        }
    }
}

/// Bytes serialised as msgpack `bin` (inside an extension), not as an array of numbers.
struct RawBytes<'a>(&'a [u8]);

impl Serialize for RawBytes<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_bytes(self.0)
    }
}

impl Serialize for TypedArray {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_newtype_struct(
            rmp_serde::MSGPACK_EXT_STRUCT_NAME,
            &(self.extension, RawBytes(&self.bytes)),
        )
    }
}

#[derive(Serialize)]
struct Attribute {
    #[serde(rename = "itemSize")]
    item_size: u8,
    #[serde(rename = "type")]
    kind: &'static str,
    array: TypedArray,
    normalized: bool,
}

#[derive(Serialize)]
struct Attributes {
    position: Attribute,
    normal: Attribute,
}

#[derive(Serialize)]
struct GeometryData {
    attributes: Attributes,
    index: Attribute,
}

/// A mesh part as three.js `BufferGeometry`: positions, normals and triangle indices.
#[derive(Serialize)]
struct MeshGeometry {
    uuid: String,
    #[serde(rename = "type")]
    kind: &'static str,
    data: GeometryData,
}

impl MeshGeometry {
    fn of(id: &str, part: &MeshPart) -> Self {
        let vectors = |v: &[[f32; 3]]| Attribute {
            item_size: 3,
            kind: "Float32Array",
            array: TypedArray::f32(v.iter().flatten().copied()),
            normalized: false,
        };
        Self {
            uuid: format!("{id}-geometry"),
            kind: "BufferGeometry",
            data: GeometryData {
                attributes: Attributes {
                    position: vectors(&part.positions),
                    normal: vectors(&part.normals),
                },
                index: Attribute {
                    item_size: 1,
                    kind: "Uint32Array",
                    array: TypedArray::u32(part.triangles.iter().flatten().copied()),
                    normalized: false,
                },
            },
        }
    }
}

/// The payload of a `set_object` command.
#[derive(Serialize)]
struct SetObject<'a, O> {
    #[serde(rename = "type")]
    kind: &'static str,
    path: &'a str,
    object: O,
}

fn box_geometry(size: Vector3<f64>) -> Value {
    json!({ "type": "BoxGeometry", "width": size.x, "height": size.y, "depth": size.z })
}

fn sphere_geometry() -> Value {
    json!({ "type": "SphereGeometry", "radius": 1.0, "widthSegments": 20, "heightSegments": 20 })
}

/// A primitive as three.js geometry and the matrix that maps three.js's conventions to URDF's
/// (cylinders along y there, along z here; spheres scaled from radius 1).
fn primitive(p: Primitive) -> (Value, Matrix4<f64>) {
    let y_to_z = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2).to_homogeneous();
    match p {
        Primitive::Box { half_extents } => (box_geometry(half_extents * 2.0), Matrix4::identity()),
        Primitive::Cylinder { radius, half_length } => (
            json!({ "type": "CylinderGeometry", "radiusTop": radius, "radiusBottom": radius,
                    "height": 2.0 * half_length, "radialSegments": 32 }),
            y_to_z,
        ),
        // meshcat has no capsule: its bounding cylinder.
        Primitive::Capsule { radius, half_length } => (
            json!({ "type": "CylinderGeometry", "radiusTop": radius, "radiusBottom": radius,
                    "height": 2.0 * (half_length + radius), "radialSegments": 32 }),
            y_to_z,
        ),
        Primitive::Sphere { radius } => (sphere_geometry(), Matrix4::new_scaling(radius)),
    }
}

fn lane_path(lane: usize) -> String {
    format!("{ROOT}/lanes/{lane}")
}

impl Meshcat {
    /// Connects to `url` (e.g. `tcp://127.0.0.1:6000`), waiting at most [`REQUEST_TIMEOUT`].
    pub async fn connect(url: &str) -> Result<Self, MeshcatError> {
        let mut socket = ReqSocket::new();
        match tokio::time::timeout(REQUEST_TIMEOUT, socket.connect(url)).await {
            Err(_) => Err(MeshcatError::Timeout {
                url: url.to_owned(),
                what: "connect",
                timeout: REQUEST_TIMEOUT,
            }),
            Ok(Err(e)) => Err(MeshcatError::Zmq {
                url: url.to_owned(),
                message: e.to_string(),
            }),
            Ok(Ok(())) => Ok(Self {
                socket,
                url: url.to_owned(),
            }),
        }
    }

    fn zmq(&self, e: impl std::fmt::Display) -> MeshcatError {
        MeshcatError::Zmq {
            url: self.url.clone(),
            message: e.to_string(),
        }
    }

    /// Sends one command and waits for its `ok`.
    pub async fn command(&mut self, kind: &str, path: &str, mut payload: Value) -> Result<(), MeshcatError> {
        payload["type"] = json!(kind);
        payload["path"] = json!(path);
        let packed = rmp_serde::to_vec_named(&payload).map_err(|e| self.zmq(e))?;
        self.send(kind, path, packed).await
    }

    /// Sends a command already packed as msgpack, and waits for its `ok`.
    async fn send(&mut self, kind: &str, path: &str, packed: Vec<u8>) -> Result<(), MeshcatError> {
        let message = ZmqMessage::try_from(vec![
            Bytes::copy_from_slice(kind.as_bytes()),
            Bytes::copy_from_slice(path.as_bytes()),
            Bytes::from(packed),
        ])
        .map_err(|e| self.zmq(e))?;
        let timeout = |what| MeshcatError::Timeout {
            url: self.url.clone(),
            what,
            timeout: REQUEST_TIMEOUT,
        };
        tokio::time::timeout(REQUEST_TIMEOUT, self.socket.send(message))
            .await
            .map_err(|_| timeout("send"))?
            .map_err(|e| self.zmq(e))?;
        let reply = tokio::time::timeout(REQUEST_TIMEOUT, self.socket.recv())
            .await
            .map_err(|_| timeout("reply"))?
            .map_err(|e| self.zmq(e))?;
        let answer = reply
            .get(0)
            .map(|b| String::from_utf8_lossy(b).into_owned())
            .unwrap_or_default();
        if answer == "ok" {
            Ok(())
        } else {
            Err(MeshcatError::Refused {
                url: self.url.clone(),
                command: kind.to_owned(),
                path: path.to_owned(),
                answer,
            })
        }
    }

    async fn set_object<G: Serialize>(&mut self, path: &str, object: ThreeObject<G>) -> Result<(), MeshcatError> {
        let command = SetObject {
            kind: "set_object",
            path,
            object,
        };
        let packed = rmp_serde::to_vec_named(&command).map_err(|e| self.zmq(e))?;
        self.send("set_object", path, packed).await
    }

    async fn set_transform(&mut self, path: &str, pose: &Matrix4<f64>) -> Result<(), MeshcatError> {
        self.command("set_transform", path, json!({ "matrix": column_major(pose) }))
            .await
    }

    /// Draws the scene and an arm at home for each lane, of these controllers and coloured by
    /// them (as in the console), replacing whatever was under [`ROOT`].
    pub async fn draw_scene(&mut self, setup: &Setup, controllers: &[ControllerKind]) -> Result<(), MeshcatError> {
        let lanes = controllers.len();
        self.command("delete", ROOT, json!({})).await?;
        if let Some(table) = setup.scene.table {
            let slab = Isometry3::translation(0.3, 0.0, table.height - 0.01).to_homogeneous();
            let o = object(
                "table",
                box_geometry(Vector3::new(1.6, 1.6, 0.02)),
                material(0x96785a, 1.0, false),
                &slab,
            );
            self.set_object(&format!("{ROOT}/table"), o).await?;
        }
        for b in &setup.scene.boxes {
            let at = Isometry3::translation(b.center.x, b.center.y, b.center.z).to_homogeneous();
            let o = object(&b.name, box_geometry(b.size), material(0x787878, 1.0, false), &at);
            self.set_object(&format!("{ROOT}/obstacles/{}", b.name), o).await?;
            let e = b.ellipsoid();
            let shape = at * Matrix4::new_nonuniform_scaling(&e.semi_axes);
            let o = object(
                &format!("{}-ellipsoid", b.name),
                sphere_geometry(),
                material(0xc8c8c8, 0.25, true),
                &shape,
            );
            self.set_object(&format!("{ROOT}/obstacles/{}/ellipsoid", b.name), o)
                .await?;
        }
        let dot = object(
            "reference",
            sphere_geometry(),
            material(0xff9628, 1.0, false),
            &Matrix4::new_scaling(0.015),
        );
        self.set_object(&format!("{ROOT}/reference"), dot).await?;
        // The UR5's meshes where the arm has them (else its collision primitives), decoded
        // once per process.
        let meshes = match mesh::shipped_visuals(setup.arm.visual_meshes()) {
            Ok(meshes) if !meshes.is_empty() => Some(meshes),
            Ok(_) => None,
            Err(e) => {
                tracing::warn!("{e}: the meshcat mirror draws the arm's collision primitives");
                None
            }
        };
        for (lane, colour) in lane_colours(controllers).into_iter().enumerate() {
            let [r, g, b] = colour.0;
            let color = u32::from_be_bytes([0, r, g, b]);
            let links = format!("{}/links", lane_path(lane));
            if let Some(meshes) = &meshes {
                for (visual, parts) in meshes {
                    let link = setup.arm.link_name(visual.link);
                    let placed = visual.origin.to_homogeneous() * Matrix4::new_nonuniform_scaling(&visual.scale);
                    for (i, part) in parts.iter().enumerate() {
                        let [r, g, b] = part.tinted(colour.0);
                        let o = mesh_object(
                            &format!("lane{lane}-{link}-mesh{i}"),
                            part,
                            material(u32::from_be_bytes([0, r, g, b]), 1.0, false),
                            &placed,
                        );
                        self.set_object(&format!("{links}/{link}/mesh_{i}"), o).await?;
                    }
                }
                continue;
            }
            for (i, shape) in setup.arm.collision_shapes().iter().enumerate() {
                let (geometry, convention) = primitive(shape.primitive);
                let link = setup.arm.link_name(shape.link);
                let o = object(
                    &format!("lane{lane}-{link}-{i}"),
                    geometry,
                    material(color, 0.6, false),
                    &(shape.origin.to_homogeneous() * convention),
                );
                self.set_object(&format!("{links}/{link}/visual_{i}"), o).await?;
            }
        }
        let home = setup.params.episode.home;
        let homes = vec![home; lanes];
        self.draw_tick(setup, &homes, setup.arm.tool_position(&home)).await
    }

    /// Moves each lane's links to its configuration and the reference to `p_d`.
    pub async fn draw_tick(
        &mut self,
        setup: &Setup,
        lanes: &[JointVector],
        p_d: Point3<f64>,
    ) -> Result<(), MeshcatError> {
        for (lane, q) in lanes.iter().enumerate() {
            let pose = setup.arm.pose(q);
            for (link, iso) in setup.arm.link_names().iter().zip(pose.links()) {
                self.set_transform(&format!("{}/links/{link}", lane_path(lane)), &iso.to_homogeneous())
                    .await?;
            }
        }
        let at = Isometry3::translation(p_d.x, p_d.y, p_d.z).to_homogeneous();
        self.set_transform(&format!("{ROOT}/reference"), &at).await
    }
}

/// What the mirror draws of a console tick: the session it belongs to (a new one redraws the
/// scene), the reference, and each lane's controller and joint positions. The console's own
/// typed tick implements it (`live::LiveTick`), so the mirror never parses the server's JSON.
pub trait MirroredTick: Send + Sync + 'static {
    fn session(&self) -> u64;
    fn p_d(&self) -> Point3<f64>;
    fn arms(&self) -> Vec<(ControllerKind, JointVector)>;
}

/// Mirrors the console's `ticks` to the meshcat server at `url` until the ticks end. `setup`
/// gives the console's current setup (the scene may be replaced while it runs). The mirror
/// draws the latest tick whenever it is free: a slow server makes it skip ticks.
pub async fn mirror<T: MirroredTick>(
    url: String,
    setup: impl Fn() -> Setup + Send,
    mut ticks: watch::Receiver<Option<Arc<T>>>,
) {
    let mut connection: Option<Meshcat> = None;
    let mut drawn: Option<(u64, Vec<ControllerKind>)> = None;
    let mut next_attempt = tokio::time::Instant::now();
    let mut warned = false;
    loop {
        if ticks.changed().await.is_err() {
            return;
        }
        let Some(tick) = ticks.borrow_and_update().clone() else {
            continue;
        };
        if connection.is_none() {
            if tokio::time::Instant::now() < next_attempt {
                continue;
            }
            match Meshcat::connect(&url).await {
                Ok(m) => {
                    tracing::info!("mirroring the console to meshcat at {url}");
                    connection = Some(m);
                    drawn = None;
                    warned = false;
                }
                Err(e) => {
                    if !warned {
                        tracing::warn!("{e}; trying again every {RETRY:?}");
                        warned = true;
                    }
                    next_attempt = tokio::time::Instant::now() + RETRY;
                    continue;
                }
            }
        }
        let Some(meshcat) = connection.as_mut() else { continue };
        let setup = setup();
        let arms = tick.arms();
        let lanes: Vec<JointVector> = arms.iter().map(|(_, q)| *q).collect();
        let controllers: Vec<ControllerKind> = arms.iter().map(|(c, _)| *c).collect();
        let mut result = Ok(());
        let scene = (tick.session(), controllers);
        if drawn.as_ref() != Some(&scene) {
            result = meshcat.draw_scene(&setup, &scene.1).await;
            drawn = Some(scene);
        }
        if result.is_ok() {
            result = meshcat.draw_tick(&setup, &lanes, tick.p_d()).await;
        }
        if let Err(e) = result {
            // A REQ socket that missed a reply cannot go on: start again later.
            tracing::warn!("{e}; trying again in {RETRY:?}");
            warned = true;
            connection = None;
            next_attempt = tokio::time::Instant::now() + RETRY;
        }
    }
}
