"""`serve --meshcat` against the real meshcat server (PyPI `meshcat`: `meshcat-server`).

Run by .ci/run. Checks that:
1. the console mirrors the scene (table, box, its ellipsoid, the reference) and both lanes' arms
   into meshcat's scene tree, as meshcat itself reports it (`get_scene`), each arm in its
   controller's colour (`GET /api/controllers`), each link as its UR5 mesh (the glb's vertex
   and triangle counts), and that the arms' transforms change as the session plays;
2. when the meshcat server dies, the console goes on ticking (a warning, no stall);
3. a console started with no meshcat server listening serves normally.

    python tests/python/meshcat_check.py path/to/shared-control
"""

import base64
import json
import re
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import umsgpack
import zmq

ROOT = "/meshcat/shared-control"
REPO = Path(__file__).resolve().parents[2]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def request(url, body=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, headers={"content-type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:
        return json.loads(r.read())


def start_console(binary, meshcat_url, recordings):
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    console = subprocess.Popen(
        [binary, "serve", "--addr", f"127.0.0.1:{port}", "--meshcat", meshcat_url, "--recordings", recordings],
        stderr=subprocess.PIPE, text=True,
    )
    deadline = time.time() + 20
    while time.time() < deadline:
        try:
            request(f"{base}/api/controllers")
            return console, base
        except OSError:
            time.sleep(0.1)
    console.kill()
    raise AssertionError("the console did not start")


def scene(zmq_url):
    """meshcat's scene tree as (command, path) → last payload, from its own `get_scene`."""
    context = zmq.Context.instance()
    sock = context.socket(zmq.REQ)
    sock.setsockopt(zmq.RCVTIMEO, 5000)
    sock.connect(zmq_url)
    sock.send(b"get_scene")
    html = sock.recv().decode()
    sock.close()
    commands = {}
    # The drawing commands are `fetch("data:application/octet-binary;base64,…")` lines.
    for blob in re.findall(r'octet-binary;base64,([A-Za-z0-9+/=]+)"', html):
        data = umsgpack.unpackb(base64.b64decode(blob))
        if isinstance(data, dict) and "type" in data:
            commands[(data["type"], data["path"])] = data
    return commands


def glb_counts():
    """(vertices, indices) per shipped mesh file, from its glTF JSON chunk's accessors."""
    counts = {}
    for glb in sorted((REPO / "urdf/meshes/ur5").glob("*.glb")):
        data = glb.read_bytes()
        (length,) = struct.unpack_from("<I", data, 12)
        gltf = json.loads(data[20:20 + length])
        primitives = [p for m in gltf["meshes"] for p in m["primitives"]]
        counts[glb.name] = (
            sum(gltf["accessors"][p["attributes"]["POSITION"]]["count"] for p in primitives),
            sum(gltf["accessors"][p["indices"]]["count"] for p in primitives),
        )
    return counts


def ticking(base, seconds):
    """The session's reference time advances while we watch."""
    t0 = request(f"{base}/api/sessions")["ref_t"]
    time.sleep(seconds)
    t1 = request(f"{base}/api/sessions")["ref_t"]
    return t1 > t0 + 0.5 * seconds


def main(binary):
    recordings = tempfile.mkdtemp(prefix="meshcat-check-")
    zmq_port = free_port()
    zmq_url = f"tcp://127.0.0.1:{zmq_port}"
    meshcat = subprocess.Popen(["meshcat-server", "--zmq-url", zmq_url], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    console = None
    try:
        # meshcat-server prints its URLs once it listens.
        line = meshcat.stdout.readline()
        assert "zmq_url" in line, line
        console, base = start_console(binary, zmq_url, recordings)
        request(f"{base}/api/sessions", {"lanes": ["drl", "mpc"], "source": {"kind": "trace", "id": "set1:0"}, "speed": 2})
        time.sleep(2.0)
        first = scene(zmq_url)
        objects = {path for kind, path in first if kind == "set_object"}
        for path in [f"{ROOT}/table", f"{ROOT}/obstacles/box", f"{ROOT}/obstacles/box/ellipsoid", f"{ROOT}/reference"]:
            assert path in objects, (path, sorted(objects))
        for lane in (0, 1):
            visuals = [p for p in objects if p.startswith(f"{ROOT}/lanes/{lane}/links/")]
            assert len(visuals) >= 6, (lane, visuals)
        assert not any(p.startswith(f"{ROOT}/lanes/2/") for p in objects)
        # Every link is drawn with its UR5 mesh: as many vertices, normals and triangles as its
        # glb file has (typed arrays, as meshcat-python sends them).
        glb = glb_counts()
        urdf = (REPO / "urdf/ur5.urdf").read_text()
        link_meshes = dict(re.findall(r'<link name="([^"]+)">(?:(?!</link>).)*?<mesh filename="meshes/ur5/([^"]+)"', urdf, re.S))
        assert len(link_meshes) == 7, link_meshes
        for link, name in link_meshes.items():
            parts = [v for (kind, path), v in first.items() if kind == "set_object" and path.startswith(f"{ROOT}/lanes/0/links/{link}/mesh_")]
            data = [p["object"]["geometries"][0]["data"] for p in parts]
            vertices = sum(len(d["attributes"]["position"]["array"].data) // 12 for d in data)
            normals = sum(len(d["attributes"]["normal"]["array"].data) // 12 for d in data)
            indices = sum(len(d["index"]["array"].data) // 4 for d in data)
            assert (vertices, normals, indices) == (glb[name][0], glb[name][0], glb[name][1]), (link, name, vertices, normals, indices, glb[name])
        # Each arm in its controller's colour, as in the console and the recordings (DRL blue,
        # MPC green), whatever lane it runs in: every part of it is that colour, shaded.
        controllers = {c["name"]: c["colour"] for c in request(f"{base}/api/controllers")}
        for lane, controller in [(0, "drl"), (1, "mpc")]:
            expected = [int(controllers[controller][k:k + 2], 16) for k in (1, 3, 5)]
            parts = [v for (kind, path), v in first.items() if kind == "set_object" and path.startswith(f"{ROOT}/lanes/{lane}/links/upper_arm_link/mesh_")]
            assert parts, (lane, "no mesh of the upper arm")
            for part in parts:
                drawn = part["object"]["materials"][0]["color"]
                rgb = [(drawn >> 16) & 255, (drawn >> 8) & 255, drawn & 255]
                shade = max(rgb) / max(expected)
                assert 0.5 <= shade <= 1.5 and all(abs(d - e * shade) <= 2 for d, e in zip(rgb, expected)), (lane, controller, rgb, expected)
        wrist = ("set_transform", f"{ROOT}/lanes/0/links/wrist_3_link")
        assert wrist in first, sorted(p for k, p in first if k == "set_transform")[:10]
        assert len(first[wrist]["matrix"]) == 16
        time.sleep(1.0)
        second = scene(zmq_url)
        assert first[wrist]["matrix"] != second[wrist]["matrix"], "the mirrored arm does not move"
        print(f"meshcat mirror: {len(objects)} objects, {sum(1 for k, _ in second if k == 'set_transform')} transforms")

        # 2. The meshcat server dies: the console goes on.
        meshcat.kill()
        meshcat.wait()
        assert ticking(base, 2.0), "the console stalled when meshcat died"
        assert console.poll() is None
        print("meshcat killed: the console kept ticking")
    finally:
        if meshcat.poll() is None:
            meshcat.kill()
        if console is not None:
            console.kill()
            stderr = console.communicate()[1]
    assert "meshcat" in stderr, f"no warning about the lost meshcat server: {stderr}"

    # 3. No meshcat server at all.
    console, base = start_console(binary, f"tcp://127.0.0.1:{free_port()}", recordings)
    try:
        request(f"{base}/api/sessions", {"lanes": ["mpc"], "source": {"kind": "trace", "id": "set1:0"}, "speed": 1})
        assert ticking(base, 2.0), "the console stalled without a meshcat server"
    finally:
        console.kill()
        stderr = console.communicate()[1]
    assert "meshcat" in stderr, stderr
    print("no meshcat server: the console ticks, with a warning")


if __name__ == "__main__":
    main(sys.argv[1])
