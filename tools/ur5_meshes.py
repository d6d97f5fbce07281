"""Takes the UR5's visual meshes once from PyPI's `example-robot-data` and writes them, as glTF
binary, under `urdf/meshes/ur5/` with where they come from (issue 25).

The wheel (131 MB) is not something CI should download on every run, so the result is
committed; run this again only to refresh it:

    python -m venv /tmp/meshes && /tmp/meshes/bin/pip install trimesh==4.5.3 pycollada==0.8
    /tmp/meshes/bin/python tools/ur5_meshes.py            # downloads the wheel with pip
    /tmp/meshes/bin/python tools/ur5_meshes.py --wheel example_robot_data-6.0.0-0-py3-none-any.whl

What it writes:
- `{base,shoulder,upperarm,forearm,wrist1,wrist2,wrist3}.glb`: each COLLADA file of
  `robots/ur_description/meshes/ur5/visual/` (ros-industrial's `ur_description`, kinetic), its
  node transforms baked into the vertices, so that a glb's vertices are in its mesh frame;
- `visuals.toml`: which link of `urdf/ur5.urdf` each mesh belongs to, and its origin there.
  `ur_description` (ROS 1) draws each mesh at its own link frame, whose conventions differ
  from the ROS 2 description our URDF follows; the origin is computed, not copied: both URDFs'
  forward kinematics at q = 0, from the frame they share (`base_link`: the base mesh hangs from
  our `base_link_inertia`, π about z from it), give T_ours(link)⁻¹ · T_ros1(link);
- `PROVENANCE.md` (package, version, the wheel's and every file's sha256) and `LICENSE`.
"""

import argparse
import hashlib
import io
import math
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import trimesh

PACKAGE, VERSION = "example-robot-data", "6.0.0"
PREFIX = "cmeel.prefix/share/example-robot-data/robots/ur_description/"
# Mesh file → its link in both descriptions.
MESHES = {
    "base": "base_link",
    "shoulder": "shoulder_link",
    "upperarm": "upper_arm_link",
    "forearm": "forearm_link",
    "wrist1": "wrist_1_link",
    "wrist2": "wrist_2_link",
    "wrist3": "wrist_3_link",
}
# The base mesh hangs from our base_link_inertia (the ROS 2 description's, base_link rotated by π).
OURS = {**MESHES, "base": "base_link_inertia"}
ROOT = Path(__file__).resolve().parent.parent


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def matrix_rpy(m):
    """URDF's roll, pitch, yaw (fixed axes x, y, z) of rotation matrix m."""
    pitch = math.asin(max(-1.0, min(1.0, -m[2, 0])))
    if abs(m[2, 0]) < 1 - 1e-9:
        roll, yaw = math.atan2(m[2, 1], m[2, 2]), math.atan2(m[1, 0], m[0, 0])
    else:
        roll, yaw = math.atan2(-m[1, 2], m[1, 1]), 0.0
    return roll, pitch, yaw


def frames_at_zero(urdf_text, root):
    """Every link's pose (4×4) relative to `root` with all joints at zero."""
    robot = ET.fromstring(urdf_text)
    children = {}
    for joint in robot.findall("joint"):
        origin = joint.find("origin")
        xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
        rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
        t = np.eye(4)
        t[:3, :3], t[:3, 3] = rpy_matrix(*rpy), xyz
        children.setdefault(joint.find("parent").get("link"), []).append((joint.find("child").get("link"), t))
    poses, todo = {root: np.eye(4)}, [root]
    while todo:
        link = todo.pop()
        for child, t in children.get(link, []):
            poses[child] = poses[link] @ t
            todo.append(child)
    return poses


def snapped(angle):
    """`angle`, a multiple of π/2 exactly where it is one to 1e-9 (the floating-point sum of
    rotations leaves ~1e-11 of noise)."""
    k = round(angle / (math.pi / 2))
    return k * (math.pi / 2) + 0.0 if abs(angle - k * math.pi / 2) < 1e-9 else angle


def sha256(data):
    return hashlib.sha256(data).hexdigest()


def baked_glb(dae_bytes):
    """The COLLADA scene as one glb whose vertices are in the file's frame (no node transforms)."""
    scene = trimesh.load(io.BytesIO(dae_bytes), file_type="dae", force="scene")
    meshes = scene.dump(concatenate=False)
    return trimesh.Scene(meshes).export(file_type="glb")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--wheel", type=Path, help=f"the {PACKAGE} {VERSION} wheel (downloaded with pip if absent)")
    parser.add_argument("--out", type=Path, default=ROOT / "urdf/meshes/ur5")
    args = parser.parse_args()
    wheel = args.wheel
    if wheel is None:
        target = Path(tempfile.mkdtemp(prefix="erd-"))
        subprocess.run([sys.executable, "-m", "pip", "download", "--no-deps", f"{PACKAGE}=={VERSION}", "-d", str(target)], check=True)
        wheel = next(target.glob("*.whl"))
    wheel_bytes = wheel.read_bytes()
    archive = zipfile.ZipFile(io.BytesIO(wheel_bytes))
    args.out.mkdir(parents=True, exist_ok=True)

    ros1 = frames_at_zero(archive.read(PREFIX + "urdf/ur5_robot.urdf").decode(), "base_link")
    ours = frames_at_zero((ROOT / "urdf/ur5.urdf").read_text(), "base_link")
    rows, toml = [], ["# The UR5's visual meshes in urdf/ur5.urdf's link frames; written by tools/ur5_meshes.py.", ""]
    for name, link in MESHES.items():
        source = f"{PREFIX}meshes/ur5/visual/{name}.dae"
        dae = archive.read(source)
        glb = baked_glb(dae)
        (args.out / f"{name}.glb").write_bytes(glb)
        origin = np.linalg.inv(ours[OURS[name]]) @ ros1[link]
        xyz = [round(float(v), 9) + 0.0 for v in origin[:3, 3]]
        rpy = [snapped(v) for v in matrix_rpy(origin[:3, :3])]
        toml += [
            "[[mesh]]",
            f'file = "{name}.glb"',
            f'link = "{OURS[name]}"',
            f"xyz = [{', '.join(map(str, xyz))}]",
            f"rpy = [{', '.join(map(str, rpy))}]",
            "",
        ]
        rows.append(f"| `{name}.glb` | `{source.removeprefix('cmeel.prefix/share/example-robot-data/')}` | {len(dae)} | `{sha256(dae)}` | {len(glb)} | `{sha256(glb)}` |")
    (args.out / "visuals.toml").write_text("\n".join(toml))
    license_text = archive.read("example_robot_data-6.0.0.dist-info/licenses/LICENSE").decode()
    (args.out / "LICENSE").write_text(license_text)
    readme = archive.read(PREFIX + "README.md").decode().strip()
    (args.out / "PROVENANCE.md").write_text(
        "\n".join(
            [
                "# The UR5's visual meshes",
                "",
                f"From the PyPI package `{PACKAGE}` {VERSION} (`{wheel.name}`, sha256 `{sha256(wheel_bytes)}`),",
                "its `robots/ur_description/`, whose README says:",
                "",
                *[f"> {line}" for line in readme.splitlines()],
                "",
                "ros-industrial's `ur_description` is BSD-licensed; the package's licence (BSD-3-Clause) is",
                "in `LICENSE` beside this file. Converted from COLLADA to glTF binary by `tools/ur5_meshes.py`",
                "(trimesh 4.5.3, pycollada 0.8), node transforms baked into the vertices. Each mesh's",
                "origin in `urdf/ur5.urdf`'s link is in `visuals.toml`.",
                "",
                "| file | source in the package | source bytes | source sha256 | bytes | sha256 |",
                "|---|---|---:|---|---:|---|",
                *rows,
                "",
            ]
        )
    )
    print(f"wrote {len(MESHES)} meshes to {args.out}")


if __name__ == "__main__":
    main()
