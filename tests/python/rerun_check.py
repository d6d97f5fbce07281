"""Reads our Rerun recordings with Rerun's own Python SDK (PyPI `rerun-sdk`, the crate's version).

Run by .ci/run. Three recordings are checked:
1. `run --shield on --record`: one lane, a whole episode; its step count comes from `run --json`;
   the shield's figures are plotted at every step. Then one in a scene with a moving box: the
   box is logged at every step, a standing one once.
2. A console session (`serve`, two lanes on a built-in trace at 4× speed, created over REST):
   the file is listed by GET /api/recordings, downloads byte for byte, and holds both lanes,
   and the box the operator dragged over the websocket where it was, then where it was put.
3. A session cut short by SIGKILL of the server: the file is still readable up to its last
   flush (at least the steps flushed before the kill), and `rerun rrd optimize` completes it.
4. A session ended by SIGTERM (a plain `kill`, `docker stop`): the server exits in order and
   the file is complete as it is: `rerun rrd verify` and `RrdReader.store()` accept it; the
   idle default session the server started with leaves no file.
5. The two-lane session's file in Rerun's own native viewer, headless (`--screenshot-to`): each
   lane's 3D view shows its own arm only, in its controller's colour.
Also a `direct` run (it ignores the box): its contacts' beginnings and ends are events on the
timeline (`/events`, a text log), as many as the runs of steps with d_O ≤ 0 in its d_O series,
and its arm turns red at each. The session's events (begins, paused, held, plays, the reference
ended, the recording ends; E-STOP and stopped in 4.) are checked in order.
For each: `rerun rrd verify` accepts the file, and `rerun.experimental.RrdReader` finds the
expected entities, one row per step on the `sim_time` timeline, and our blueprint (a 3D view per
lane and the overlay, each from the fixed eye; the plot tabs; the side panels collapsed); the first
two also carry the recording's name and its properties (controllers, reference, scene) and, once
finished, each lane's summary (steps, J_n, Ĵ_n, contact steps) under `/__properties`.

    python tests/python/rerun_check.py path/to/shared-control
"""

import json
import os
import re
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

# Nothing of Rerun's (config, analytics) may land in the user's home: set before the import.
WORK = Path(tempfile.mkdtemp(prefix="rerun-check-"))
os.environ["RERUN_ANALYTICS"] = "0"
for _xdg in ["XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "XDG_STATE_HOME"]:
    os.environ[_xdg] = str(WORK / _xdg.lower())

import rerun.experimental as rrx  # noqa: E402
import websocket  # noqa: E402  (PyPI websocket-client: the console's operator)

ROOT = Path(__file__).resolve().parents[2]

LINKS = ["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"]
PLOTS = ["tracking_error", "J_n", "J_hat_n", "d_O", "compute_us"]
# Per lane: the reward terms (27)-(29), and p_e per axis beside p_d.
REWARD_TERMS = ["r_T", "r_U", "r_O"]
AXES = ["x", "y", "z"]
# The plot tabs of the blueprint (server/record/blueprint.rs), in order.
PLOT_TABS = ["tracking", "errors and returns", "reward terms", "joint speeds", "compute and shield"]
# The colour an arm turns in contact (RGBA as one u32), server/record/rerun.rs.
CONTACT_RGBA = 0xFF0000C8
# Logged only on shielded lanes (every lane has their static style row).
SHIELD_PLOTS = ["shield_correction", "shield_min_h"]
# A console session's recording is flushed every tick (server/record/sink.rs); `eval --record`
# files every FLUSH_EVERY steps (server/record/mod.rs). The SIGKILL check asks for two of these.
FLUSH_EVERY = 20


def rows_by_entity(path):
    """Rows logged per entity path (static rows included), from every chunk of the recording."""
    rows = {}
    for chunk in rrx.RrdReader(path).stream():
        entity = str(chunk.entity_path)
        rows[entity] = rows.get(entity, 0) + chunk.num_rows
    return rows


def properties(path):
    """The recording's name and properties, as {entity: {field: text}}, from its static
    `/__properties` rows (the last value of each field)."""
    found = {}
    for chunk in rrx.RrdReader(path).stream():
        entity = str(chunk.entity_path)
        if not entity.startswith("/__properties"):
            continue
        batch = chunk.to_record_batch()
        fields = found.setdefault(entity, {})
        for name, column in zip(batch.schema.names, batch.columns):
            for value in column.to_pylist():
                while isinstance(value, list) and value:
                    value = value[0]
                if value is not None and value != []:
                    fields[name.split(":")[-1]] = value
    return found


def column_rows(path, entity, suffix):
    """(sim_time, value) of every row of `entity`'s column whose name ends with `suffix`, in
    time order; list values are unwrapped to their first element."""
    rows = []
    for chunk in rrx.RrdReader(path).stream():
        if str(chunk.entity_path) != entity:
            continue
        batch = chunk.to_record_batch()
        names = batch.schema.names
        times = next((batch.column(i).to_pylist() for i, n in enumerate(names) if n == "sim_time"), None)
        values = next((batch.column(i).to_pylist() for i, n in enumerate(names) if n.endswith(suffix)), None)
        if values is None:
            continue  # a static style row (SeriesLines), say
        for k, value in enumerate(values):
            while isinstance(value, list) and value:
                value = value[0]
            rows.append((times[k] if times else k, value))
    return [v for _, v in sorted(rows, key=lambda r: r[0])]


def glb_vertex_counts():
    """Vertices per shipped mesh file, from its glTF JSON chunk's POSITION accessors (read here
    with the standard library, independently of the server's decoder)."""
    counts = {}
    for glb in sorted((ROOT / "urdf/meshes/ur5").glob("*.glb")):
        data = glb.read_bytes()
        (length,) = struct.unpack_from("<I", data, 12)
        gltf = json.loads(data[20:20 + length])
        counts[glb.name] = sum(gltf["accessors"][p["attributes"]["POSITION"]]["count"] for m in gltf["meshes"] for p in m["primitives"])
    return counts


def check_meshes(path, lane="direct"):
    """Each link of `lane` is drawn with its URDF mesh: static `Mesh3D` parts with as many
    vertices (and normals) as the glb file has, logged once."""
    urdf = (ROOT / "urdf/ur5.urdf").read_text()
    link_meshes = dict(re.findall(r'<link name="([^"]+)">(?:(?!</link>).)*?<mesh filename="meshes/ur5/([^"]+)"', urdf, re.S))
    assert len(link_meshes) == 7, link_meshes
    counts = glb_vertex_counts()
    for link, glb in link_meshes.items():
        prefix = f"/world/lanes/{lane}/links/{link}/mesh_"
        vertices = normals = 0
        for chunk in rrx.RrdReader(path).stream():
            if not str(chunk.entity_path).startswith(prefix):
                continue
            batch = chunk.to_record_batch()
            for name, column in zip(batch.schema.names, batch.columns):
                if name.endswith("vertex_positions"):
                    assert chunk.num_rows == 1 and "sim_time" not in batch.schema.names, f"{chunk.entity_path}: not logged once, static"
                    vertices += sum(len(v) for v in column.to_pylist() if v)
                if name.endswith("vertex_normals"):
                    normals += sum(len(v) for v in column.to_pylist() if v)
        assert vertices == normals == counts[glb], (link, glb, vertices, normals, counts[glb])


def verify(path, env):
    result = subprocess.run(["rerun", "rrd", "verify", str(path)], env=env, capture_output=True, text=True)
    assert result.returncode == 0, f"rerun rrd verify {path}: {result.stdout}{result.stderr}"


def check_lane(rows, lane, steps, path):
    """Every entity of a lane is there, with one row per step (+1 static row for styled ones)."""
    for link in LINKS:
        entity = f"/world/lanes/{lane}/links/{link}"
        assert rows.get(entity) == steps, f"{path}: {entity} has {rows.get(entity)} rows, expected {steps}"
    # The sphere cover, one subtree for every lane: its static radii, then its centres per step.
    cover = f"/world/cover/{lane}"
    assert rows.get(cover) == steps + 1, f"{path}: {cover} has {rows.get(cover)} rows, expected {steps + 1}"
    plotted = [f"/plots/{plot}/{lane}" for plot in PLOTS]
    plotted += [f"/plots/reward/{lane}/{term}" for term in REWARD_TERMS]
    plotted += [f"/plots/tracking/{axis}/{lane}" for axis in AXES]
    for entity in plotted:
        # One static SeriesLines row, then one scalar per step.
        assert rows.get(entity) == steps + 1, f"{path}: {entity} has {rows.get(entity)} rows, expected {steps + 1}"
    joints = [e for e in rows if e.startswith(f"/plots/joint_speeds/{lane}/")]
    assert len(joints) == 6, (path, joints)


def check_scene(rows, path):
    for entity in ["/world", "/world/table", "/world/obstacles/box", "/world/obstacles/box/ellipsoid", "/world/reference", "/world/reference/trail"]:
        assert entity in rows, f"{path}: no {entity} in {sorted(rows)[:20]}…"


def box_centers(path, entity):
    """(sim_time in s, centre) of every row of a box entity, in time order."""
    rows = []
    for chunk in rrx.RrdReader(path).stream():
        if str(chunk.entity_path) != entity:
            continue
        batch = chunk.to_record_batch()
        times = batch.column("sim_time").to_pylist()
        centers = batch.column("Boxes3D:centers").to_pylist()
        for t, c in zip(times, centers):
            rows.append((t.total_seconds(), [round(v, 4) for v in c[0]]))
    return sorted(rows)


def one(value):
    """A cell's value: single-element lists unwrapped."""
    while isinstance(value, list) and len(value) == 1:
        value = value[0]
    return value


def blueprint_rows(path):
    """The blueprint store's rows, as {entity: {field: last value}}."""
    reader = rrx.RrdReader(path)
    stores = reader.blueprints()
    assert stores, f"{path}: no blueprint"
    rows = {}
    for chunk in reader.stream(store=stores[0]):
        batch = chunk.to_record_batch()
        fields = rows.setdefault(str(chunk.entity_path), {})
        for name, column in zip(batch.schema.names, batch.columns):
            values = column.to_pylist() if ":" in name else []
            if values:
                fields[name.split(":")[-1]] = one(values[-1])
    return rows


def check_blueprint(path, lanes):
    """The layout the viewer opens on: one 3D view per lane (only that lane's arm, no cover)
    beside the overlay in tabs, the sphere covers on a tab of their own, each from the fixed eye;
    plots in tabs, per lane where they are a lane's, their legends at the top right (off the
    run's start); the side panels collapsed."""
    rows = blueprint_rows(path)
    views = {e: r for e, r in rows.items() if "class_identifier" in r}
    spatial = {r["display_name"]: e for e, r in views.items() if r["class_identifier"] == "3D"}
    expected = (set(lanes) if len(lanes) > 1 else set()) | {"all lanes", "sphere cover"}
    assert set(spatial) == expected, f"{path}: 3D views {sorted(spatial)}, expected {sorted(expected)}"
    for name, view in spatial.items():
        eye = rows.get(f"{view}/EyeControls3D", {})
        assert eye.get("position") and eye["position"][2] > 1.0 and eye.get("look_target"), f"{path}: view {name}'s eye {eye}"
        query = rows[f"{view}/ViewContents"]["query"]
        if name in lanes:
            assert f"+ /world/lanes/{name}/**" in query and "- $origin/lanes/**" in query, (name, query)
        # The cover's spheres hide the meshes: shown on their own tab only.
        covered = "- $origin/cover/**" not in query
        assert covered == (name == "sphere cover"), (name, query)
    containers = {e: r for e, r in rows.items() if "container_kind" in r}
    tabs = {r.get("display_name"): r for r in containers.values() if r["container_kind"] == 1}
    assert "plots" in tabs and "3D" in tabs, f"{path}: tab containers {sorted(map(str, tabs))}"
    children = [containers.get(c, views.get(c, {})).get("display_name") for c in tabs["plots"]["contents"]]
    assert children == PLOT_TABS, f"{path}: plot tabs {children}"
    origins = {r["space_origin"] for r in views.values() if r["class_identifier"] == "TimeSeries"}
    wanted = {f"/plots/tracking/{axis}" for axis in AXES}
    wanted |= {f"/plots/reward/{lane}" for lane in lanes} | {f"/plots/joint_speeds/{lane}" for lane in lanes}
    assert wanted <= origins, f"{path}: no plots of {sorted(wanted - origins)}"
    series_views = [e for e, r in views.items() if r["class_identifier"] == "TimeSeries"]
    for view in series_views:
        legend = rows.get(f"{view}/PlotLegend", {})
        assert legend.get("corner") == 2, f"{path}: {views[view].get('display_name')}'s legend {legend}, expected right top (2)"
    for panel, column in [("/blueprint_panel", "state"), ("/selection_panel", "state"), ("/time_panel", "state")]:
        assert rows.get(panel, {}).get(column) == 2, f"{path}: {panel} is {rows.get(panel)}, expected collapsed (2)"
    # The time follows the data: a finished recording opens on its end, not playing from 0.
    assert rows.get("/time_panel", {}).get("play_state") == 3, f"{path}: time panel {rows.get('/time_panel')}, expected following (3)"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def request(url, body=None, method=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, method=method, headers={"content-type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:
        return r.read()


def wait_for_server(base):
    deadline = time.time() + 20
    while time.time() < deadline:
        try:
            request(f"{base}/api/controllers")
            return
        except OSError:
            time.sleep(0.1)
    raise AssertionError("the console did not start")


def check_viewer(path, shot, env):
    """Rerun's own native viewer opens the two-lane (drl, mpc) recording headless and takes a
    screenshot: the left 3D view (drl's) shows a blue arm and no green one, the one beside it
    (mpc's) a green arm and no blue one, as the controllers' colours are (DRL blue, MPC green)."""
    from PIL import Image
    import numpy as np

    result = subprocess.run(
        ["rerun", "--headless", "--screenshot-to", str(shot), "--window-size", "1600x1000", str(path)],
        env=env, capture_output=True, text=True, timeout=300,
    )
    assert result.returncode == 0 and shot.exists(), f"the viewer took no screenshot: {result.stdout[-2000:]}{result.stderr[-2000:]}"
    image = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    height, width, _ = image.shape
    assert image.std() > 10, f"{shot}: blank ({image.std():.1f} grey levels of spread)"
    # The 3D views fill the left 3/5 of the window, above the events log: drl's left, mpc's right.
    views = image[int(0.08 * height):int(0.75 * height), : int(0.6 * width)]
    r, g, b = views[..., 0], views[..., 1], views[..., 2]
    blue = (b > r + 60) & (b > g + 20)
    green = (g > r + 50) & (g > b + 50)
    half = views.shape[1] // 2
    share = lambda mask, cols: mask[:, cols].mean() * 100  # noqa: E731
    left, right = slice(0, half), slice(half, None)
    figures = {
        "blue left": share(blue, left), "green left": share(green, left),
        "blue right": share(blue, right), "green right": share(green, right),
    }
    assert figures["blue left"] > 1.0 and figures["green right"] > 1.0, f"{shot}: arms not drawn ({figures})"
    assert figures["green left"] < 0.2 and figures["blue right"] < 0.2, f"{shot}: a lane's view shows the other lane ({figures})"
    return width, height, figures


def main(binary):
    work = WORK
    env = dict(os.environ)

    # 1. `run --record`.
    episode = work / "episode.rrd"
    summary = json.loads(
        subprocess.run(
            [binary, "run", "--controller", "mpc", "--synth", "set1", "--duration", "12", "--shield", "on", "--record", str(episode), "--json"],
            check=True, capture_output=True, text=True,
        ).stdout
    )
    verify(episode, env)
    rows = rows_by_entity(episode)
    check_scene(rows, episode)
    check_lane(rows, "mpc", summary["steps"], episode)

    # 1b. A box that moves is logged where it is at every step (a static row would hide its
    # motion); one that stands still once.
    scene = work / "moving.toml"
    scene.write_text(
        "[table]\nheight = 0.0\n"
        "[[box]]\nname = \"box\"\ncenter = [0.45, 0.15, 0.15]\nsize = [0.2, 0.3, 0.3]\n"
        "[[box]]\nname = \"cart\"\ncenter = [0.45, -0.40, 0.10]\nsize = [0.1, 0.1, 0.2]\nvelocity = [0.0, 0.05, 0.0]\n"
    )
    moving = work / "moving.rrd"
    moving_summary = json.loads(
        subprocess.run(
            [binary, "run", "--controller", "mpc", "--synth", "set1", "--duration", "6", "--scene", str(scene), "--record", str(moving), "--json"],
            check=True, capture_output=True, text=True,
        ).stdout
    )
    verify(moving, env)
    moving_rows = rows_by_entity(moving)
    cart, steps = moving_rows.get("/world/obstacles/cart"), moving_summary["steps"]
    assert cart == steps, f"{moving}: the cart has {cart} rows for {steps} steps"
    standing = moving_rows.get("/world/obstacles/box")
    assert standing == 1, f"{moving}: the standing box has {standing} rows"
    assert rows["/world/reference"] == summary["steps"] + 1, rows["/world/reference"]
    for plot in SHIELD_PLOTS:
        entity = f"/plots/{plot}/mpc"
        assert rows.get(entity) == summary["steps"] + 1, f"{episode}: {entity} has {rows.get(entity)} rows"
    check_blueprint(episode, ["mpc"])
    # Named and described, with the run's own figures as its summary.
    described = properties(episode)
    run = described.get("/__properties/run", {})
    assert run.get("controllers") == "mpc" and run.get("reference", "").startswith("trace "), f"{episode}: {run}"
    recorded = described.get("/__properties/summary", {})
    assert int(recorded["mpc.steps"]) == summary["steps"], (recorded, summary["steps"])
    assert abs(float(recorded["mpc.J_n"]) - summary["J_n"]) < 1e-3 * max(1.0, abs(summary["J_n"])), (recorded, summary["J_n"])
    print(f"run --record: {summary['steps']} steps, {len(rows)} entities, {episode.stat().st_size} bytes; its summary property holds the run's J_n")

    # Events: a `direct` run (it ignores the box) logs each contact's beginning and end on the
    # timeline, as many as the runs of steps with d_O ≤ 0 in its own d_O series.
    contact = work / "direct.rrd"
    direct = json.loads(
        subprocess.run(
            [binary, "run", "--controller", "direct", "--synth", "set1", "--duration", "20", "--record", str(contact), "--json"],
            env=env,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    )
    texts = column_rows(contact, "/events", "text")
    begins = [t for t in texts if t.startswith("direct: contact begins")]
    ends = [t for t in texts if t == "direct: contact ends"]
    d_o = column_rows(contact, "/plots/d_O/direct", "scalars")
    onsets = sum(1 for before, now in zip([1.0] + d_o, d_o) if before > 0 >= now)
    assert direct["collisions"] > 0 and onsets > 0, (direct["collisions"], onsets)
    assert len(begins) == onsets and len(ends) in (onsets, onsets - 1), (len(begins), len(ends), onsets, texts[:4])
    # The arm is the UR5's meshes, each logged once, and it turns red at each contact and back
    # at its end (every part of it, each shaded by its material).
    check_meshes(contact)
    upper_arm = sorted(e for e in rows_by_entity(contact) if e.startswith("/world/lanes/direct/links/upper_arm_link/mesh_"))
    assert upper_arm, "no mesh of the upper arm"
    colours = column_rows(contact, upper_arm[0], "albedo_factor")
    lane_rgba, contact_rgba = colours[0], colours[1]
    assert lane_rgba != contact_rgba and contact_rgba >> 24 > 0 and (contact_rgba >> 8) & 0xFFFF == 0, (hex(lane_rgba), hex(contact_rgba))
    assert colours[1:] == [contact_rgba, lane_rgba] * len(ends) + [contact_rgba] * (len(begins) - len(ends)), (
        upper_arm[0], [hex(c) for c in colours[:6]])
    assert texts[0] == f"direct on {direct['trace']} begins" and texts[-1].startswith("the recording ends: direct "), (texts[0], texts[-1])
    print(f"events: {len(begins)} contacts of a direct run begin and {len(ends)} end on the timeline; its arm turns red {len(begins)} times")

    # 2. A console session with two lanes, recorded while it runs.
    recordings = work / "recordings"
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    server = subprocess.Popen([binary, "serve", "--addr", f"127.0.0.1:{port}", "--recordings", str(recordings)], env=env)
    try:
        wait_for_server(base)
        speed = 4.0
        status = json.loads(request(f"{base}/api/sessions", {"lanes": ["drl", "mpc"], "source": {"kind": "trace", "id": "set1:0"}, "speed": speed}))
        name = status["recording"]
        assert name and name.endswith(".rrd"), status
        # The operator drags the box during the session (issue 20): the recording shows it moved.
        time.sleep(1.0)
        dragged = [0.45, -0.05, 0.15]
        operator = websocket.create_connection(f"ws://127.0.0.1:{port}/ws", timeout=10)
        operator.send(json.dumps({"type": "move_box", "name": "box", "center": dragged, "done": True}))
        # Paused and played again by the operator (who holds control): both are events.
        time.sleep(0.5)
        operator.send(json.dumps({"type": "session", "command": "pause"}))
        time.sleep(0.5)
        operator.send(json.dumps({"type": "session", "command": "play"}))
        while json.loads(request(f"{base}/api/sessions"))["state"] != "finished":
            time.sleep(0.2)
        operator.close()
        # A new session finishes the previous one's file.
        request(f"{base}/api/sessions", {"lanes": ["drl"], "source": {"kind": "live"}, "speed": 1})
        listed = json.loads(request(f"{base}/api/recordings"))
        names = [r["name"] for r in listed["recordings"]]
        assert name in names, (name, names)
        entry = next(r for r in listed["recordings"] if r["name"] == name)
        assert entry["open_command"] == f"rerun {recordings / name}", entry
        path = recordings / name
        assert request(base + entry["url"]) == path.read_bytes(), "the download differs from the file"
        verify(path, env)
        rows = rows_by_entity(path)
        check_scene(rows, path)
        # One step per tick while playing: ceil(duration / (speed · τs)), after the ticks of the
        # ramp from the tool to the trace's start (issue 37: at 1 m/s, so at most 30 ticks for
        # the 1.5 m the arm can reach across).
        duration = status["duration_s"]
        expected = -(-round(duration / (speed * 0.05) * 1e6) // 1_000_000)
        steps = rows["/world/lanes/drl/links/shoulder_link"]
        assert expected - 1 <= steps <= expected + 30, (steps, expected)
        check_lane(rows, "drl", steps, path)
        check_lane(rows, "mpc", rows["/world/lanes/mpc/links/shoulder_link"], path)
        placed = box_centers(path, "/world/obstacles/box")
        assert len(placed) == 2, f"{path}: the dragged box was logged {placed}, expected at the start and once dragged"
        assert placed[0] == (0.0, [0.45, 0.15, 0.15]) and placed[1][1] == dragged and 0.0 < placed[1][0] < duration / speed, placed
        assert abs(rows["/world/lanes/mpc/links/shoulder_link"] - steps) <= 1
        check_blueprint(path, ["drl", "mpc"])
        # Its name and properties (issue 24): what it is of, and how each lane did.
        described = properties(path)
        names = [v for k, v in described.get("/__properties", {}).items() if k.endswith("name")]
        assert any("drl, mpc on trace set1:0" in n for n in names), f"{path}: recording name {described.get('/__properties')}"
        run = described.get("/__properties/run", {})
        assert run.get("controllers") == "drl, mpc" and run.get("reference") == "trace set1:0", f"{path}: {run}"
        assert "box at (0.450, 0.150, 0.150) m" in run.get("boxes", ""), f"{path}: {run}"
        lane_summary = described.get("/__properties/summary", {})
        for lane in ["drl", "mpc"]:
            assert int(lane_summary.get(f"{lane}.steps", 0)) == rows[f"/world/lanes/{lane}/links/shoulder_link"], (lane, lane_summary)
            assert float(lane_summary[f"{lane}.J_n"]) < 0 and lane_summary[f"{lane}.collision_steps"] == "0", (lane, lane_summary)
        # The session's events, in order.
        texts = column_rows(path, "/events", "text")
        sequence = [
            next((i for i, t in enumerate(texts) if t.startswith(p)), None)
            for p in [f"session {status['id']}: drl, mpc on trace set1:0 begins", "the session is paused", "drl: held at rest", "the session plays",
                      "the session's reference has ended", "the recording ends: drl "]
        ]
        assert None not in sequence and sequence == sorted(sequence), f"{path}: events {texts}"
        print(f"console session: {steps} steps per lane (expected {expected}), {path.stat().st_size} bytes, named {names[0]!r}, {len(run)} properties and a summary, {len(texts)} events")

        session_file = path

        # 3. SIGKILL mid-session: what was flushed stays readable.
        status = json.loads(request(f"{base}/api/sessions", {"lanes": ["drl"], "source": {"kind": "trace", "id": "set1:1"}, "speed": 1}))
        killed = recordings / status["recording"]
        time.sleep(3.0)
        server.send_signal(signal.SIGKILL)
        server.wait()
    finally:
        if server.poll() is None:
            server.kill()
    rows = rows_by_entity(killed)
    steps = rows.get("/world/lanes/drl/links/shoulder_link", 0)
    # About 60 ticks ran; all but the last unflushed ones must be there.
    assert steps >= 2 * FLUSH_EVERY, f"{killed}: only {steps} steps readable after SIGKILL"
    # The SDK batches rows per entity on its own clock, so entities may end a few steps apart.
    # A learned lane also logs its out-of-distribution score and who commanded (issue 21).
    for plot in PLOTS + ["ood_score", "mpc_in_charge"]:
        assert rows.get(f"/plots/{plot}/drl", 0) >= 2 * FLUSH_EVERY, (plot, rows.get(f"/plots/{plot}/drl"))
    # Cut short, the file has no index footer (`rerun rrd verify` insists on one); the viewer
    # opens it as it is, and `rerun rrd optimize` writes a complete copy.
    repaired = work / "repaired.rrd"
    subprocess.run(["rerun", "rrd", "optimize", str(killed), "-o", str(repaired)], env=env, check=True, capture_output=True)
    verify(repaired, env)
    assert rows_by_entity(repaired)["/world/lanes/drl/links/shoulder_link"] == steps
    print(f"after SIGKILL: {steps} steps readable, {killed.stat().st_size} bytes")

    # 4. SIGTERM mid-session: the server shuts down in order and the file is complete; the
    # default session it started with, which nobody drove, leaves no file.
    before = set(recordings.iterdir())
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    server = subprocess.Popen([binary, "serve", "--addr", f"127.0.0.1:{port}", "--recordings", str(recordings)], env=env)
    try:
        wait_for_server(base)
        status = json.loads(request(f"{base}/api/sessions", {"lanes": ["mpc"], "source": {"kind": "trace", "id": "set1:2"}, "speed": 1}))
        terminated = recordings / status["recording"]
        time.sleep(2.0)
        request(f"{base}/api/estop", {})
        time.sleep(0.5)
        server.send_signal(signal.SIGTERM)
        assert server.wait(timeout=20) == 0, f"serve exited with {server.returncode} on SIGTERM"
    finally:
        if server.poll() is None:
            server.kill()
    left = sorted(p.name for p in set(recordings.iterdir()) - before)
    assert left == [terminated.name], f"the SIGTERMed server left {left}, expected only {terminated.name}"
    verify(terminated, env)
    store = rrx.RrdReader(terminated).store()
    steps = rows_by_entity(terminated).get("/world/lanes/mpc/links/shoulder_link", 0)
    assert steps >= 20, f"{terminated}: {steps} steps after 2 s"
    texts = column_rows(terminated, "/events", "text")
    for wanted in ["E-STOP: every arm is stopped and held", "the session is stopped", "mpc: held at rest"]:
        assert wanted in texts, f"{terminated}: no event {wanted!r} in {texts}"
    assert texts[-1].startswith("the recording ends: mpc "), texts[-1]
    # 5. The two-lane session's recording in Rerun's own viewer (kept as a CI artefact).
    shot = Path(os.environ.get("RERUN_SCREENSHOT", str(work / "rerun-viewer.png")))
    width, height, figures = check_viewer(session_file, shot, env)
    print(f"viewer: {shot} ({width}×{height} px): " + ", ".join(f"{k} {v:.1f} %" for k, v in figures.items()))
    print(f"after E-STOP and SIGTERM: exit 0, {steps} steps, the file verifies and loads as a store ({type(store).__name__}); events {texts[1:]}")


if __name__ == "__main__":
    main(sys.argv[1])
