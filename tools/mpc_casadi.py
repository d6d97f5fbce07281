#!/usr/bin/env python3
"""The CasADi comparison run beside `shared-control bench mpc` (issue 26).

The same real-time iteration of the MPC (36)-(38) as server/control/mpc, written with CasADi
and solved by qpOASES: per tick one Gauss-Newton QP around the previous plan shifted by one
step, in the offsets d_k from it and one slack per step; the same cost (c1, c2 of
urdf/params.toml), the same constraints (every sphere of the paper's cover outside each box's
ellipsoid grown by its radius and the safety margin and above the table, joint speed limits,
the acceleration bound on the first command, position limits), built from the same files
(urdf/ur5.urdf, urdf/ur5-spheres-paper.toml, urdf/scene.toml, urdf/params.toml). Two
differences, both in CasADi's favour: it imposes every obstacle constraint (13 per step) in one
fixed-sparsity QP, where ours ranks them and imposes the 6 of smallest margin (`bench mpc`
also times ours with all of them), and the plant is an ideal integrator, not the servo model.

Timed per tick: evaluating the CasADi function that linearises and assembles the QP (H, g, A
and bounds, from q, the last command, the shifted plan and the predicted references), and
qpOASES solving it. Run from the repository root, with casadi from PyPI:

    shared-control traces gen --set set1 --seed 2026 --out /tmp/traces
    python3 tools/mpc_casadi.py /tmp/traces/set1-seed2026-000.csv [--json]
"""

import argparse
import csv
import json
import math
import statistics
import time
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import casadi as ca
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DOF = 6
DEFAULT_ACCELERATION = 12.0


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def origin(element):
    o = element.find("origin")
    xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
    rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
    t = np.eye(4)
    t[:3, :3] = rpy_matrix(*rpy)
    t[:3, 3] = xyz
    return t


def axis_rotation(axis, angle):
    """4x4 rotation by the symbolic `angle` about the unit `axis` (Rodrigues)."""
    k = np.asarray(axis) / np.linalg.norm(axis)
    kx = ca.DM([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    r = ca.DM.eye(3) + ca.sin(angle) * kx + (1 - ca.cos(angle)) * (kx @ kx)
    t = ca.SX.eye(4)
    t[:3, :3] = r
    return t


class Arm:
    """The URDF's chain, in the world frame `base` (the UR controller's Base)."""

    def __init__(self, urdf):
        root = ET.parse(urdf).getroot()
        self.joint_of = {}
        self.actuated = []
        for j in root.findall("joint"):
            child, parent = j.find("child").get("link"), j.find("parent").get("link")
            entry = {"parent": parent, "origin": origin(j), "type": j.get("type")}
            if entry["type"] == "revolute":
                entry["axis"] = [float(v) for v in j.find("axis").get("xyz").split()]
                limit = j.find("limit")
                entry["index"] = len(self.actuated)
                self.actuated.append(
                    {
                        "lower": float(limit.get("lower")),
                        "upper": float(limit.get("upper")),
                        "velocity": float(limit.get("velocity")),
                        "acceleration": float(limit.get("acceleration", DEFAULT_ACCELERATION)),
                    }
                )
            self.joint_of[child] = entry
        # The world frame: `base`, fixed to the root.
        self.world_from_root = np.linalg.inv(self.joint_of["base"]["origin"])

    def link(self, name, q):
        """World-from-link transform of `name` at the symbolic joints `q`."""
        chain = []
        while name in self.joint_of:
            chain.append(self.joint_of[name])
            name = self.joint_of[name]["parent"]
        t = ca.SX(self.world_from_root)
        for joint in reversed(chain):
            t = t @ ca.SX(joint["origin"])
            if joint["type"] == "revolute":
                t = t @ axis_rotation(joint["axis"], q[joint["index"]])
        return t


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", help="a CSV trace t,x,y,z (shared-control traces gen)")
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    args = parser.parse_args()

    params = tomllib.loads((ROOT / "urdf/params.toml").read_text())
    scene = tomllib.loads((ROOT / "urdf/scene.toml").read_text())
    cover = tomllib.loads((ROOT / "urdf/ur5-spheres-paper.toml").read_text())["sphere"]
    arm = Arm(ROOT / "urdf/ur5.urdf")
    tau = params["episode"]["time_step_s"]
    n = params["mpc"]["horizon"]
    c1, c2 = params["reward"]["c1"], params["reward"]["c2"]
    rho = params["mpc"]["slack_penalty"]
    margin = params["mpc"]["safety_margin_m"]
    window = params["mpc"]["velocity_window"]
    home = np.array(params["episode"]["home"])
    limits = arm.actuated
    vmax = np.array([l["velocity"] for l in limits])
    amax = np.array([l["acceleration"] for l in limits])
    lower = np.array([l["lower"] for l in limits])
    upper = np.array([l["upper"] for l in limits])

    # Kinematics as CasADi functions of q: the tool position, and each sphere's centre.
    q = ca.SX.sym("q", DOF)
    tool = ca.Function("tool", [q], [arm.link("tool0", q)[:3, 3]])
    tool_jacobian = ca.Function("tool_jacobian", [q], [ca.jacobian(tool(q), q)])
    centres = []
    for s in cover:
        centre = arm.link(s["link"], q) @ ca.SX(list(s["center"]) + [1.0])
        centres.append(ca.Function("centre", [q], [centre[:3]]))

    # The keep-outs: each box's ellipsoid (semi-axes = half-extents × √3) and the table, which
    # a sphere of constant height (the shoulder's) does not get.
    keepouts = []
    probe = np.random.default_rng(0).uniform(-3, 3, (20, DOF))
    for i, s in enumerate(cover):
        r = s["radius"] + margin
        for b in scene.get("box", []):
            semi = np.array(b["size"]) / 2 * math.sqrt(3) + r
            keepouts.append(("ellipsoid", i, np.array(b["center"]), semi))
        heights = [float(centres[i](p)[2]) for p in probe]
        if "table" in scene and max(heights) - min(heights) > 1e-9:
            keepouts.append(("table", i, scene["table"]["height"] + r, None))

    def g_of(kind, i, centre_or_height, semi, qk):
        c = centres[i](qk)
        if kind == "ellipsoid":
            return ca.norm_2((c - centre_or_height) / semi) - 1.0
        return c[2] - centre_or_height

    # g and ∂g/∂q of every keep-out, as functions of q.
    margins = []
    for kind, i, where, semi in keepouts:
        value = g_of(kind, i, where, semi, q)
        margins.append(ca.Function("margin", [q], [value, ca.jacobian(value, q)]))

    # The QP of one tick, as one CasADi function of (q_meas, u_prev, ū, p̂).
    q0 = ca.SX.sym("q0", DOF)
    u_prev = ca.SX.sym("u_prev", DOF)
    u_bar = ca.SX.sym("u_bar", DOF, n)
    targets = ca.SX.sym("targets", 3, n)
    d = ca.SX.sym("d", DOF, n)
    sigma = ca.SX.sym("sigma", n)
    x = ca.vertcat(ca.vec(d), sigma)
    cost, rows, lo, hi = 0, [], [], []
    q_bar = q0
    for k in range(n):
        q_bar = q_bar + tau * u_bar[:, k]
        e = tool(q_bar) - targets[:, k] + tool_jacobian(q_bar) @ d[:, k]
        u_k = u_bar[:, k] + (d[:, k] - (d[:, k - 1] if k > 0 else 0)) / tau
        cost += 0.5 * c1 * ca.dot(e, e) + c2 * ca.dot(u_k, u_k) + rho * sigma[k]
        rows.append(u_k)
        lo.append(-vmax)
        hi.append(vmax)
        if k == 0:
            rows.append(u_k - u_prev)
            lo.append(-amax * tau)
            hi.append(amax * tau)
        rows.append(q_bar + d[:, k])
        lo.append(lower)
        hi.append(upper)
        for margin_of in margins:
            value, grad = margin_of(q_bar)
            rows.append(value + grad @ d[:, k] + sigma[k])
            lo.append(np.zeros(1))
            hi.append(np.full(1, np.inf))
    constraint = ca.vertcat(*rows)
    h_expr, g_expr = ca.hessian(cost, x)
    a_expr = ca.jacobian(constraint, x)
    at_zero = ca.substitute([g_expr, constraint], [x], [ca.DM.zeros(x.shape)])
    qp_data = ca.Function(
        "qp_data",
        [q0, u_prev, u_bar, targets],
        [h_expr, at_zero[0], a_expr, at_zero[1]],
    )
    lo, hi = np.concatenate(lo), np.concatenate(hi)
    lbx = np.concatenate([np.full(DOF * n, -np.inf), np.zeros(n)])
    solver = ca.conic(
        "rti",
        "qpoases",
        {"h": h_expr.sparsity(), "a": a_expr.sparsity()},
        {"printLevel": "none", "error_on_fail": False},
    )

    with open(args.trace) as f:
        trace = np.array([[float(v) for v in row[:4]] for row in csv.reader(f) if row and row[0][0].isdigit()])
    duration = trace[-1, 0]
    steps = int(round(duration / tau))

    def reference(t):
        return np.array([np.interp(t, trace[:, 0], trace[:, i]) for i in (1, 2, 3)])

    qk, u_last = home.copy(), np.zeros(DOF)
    plan = np.zeros((DOF, n))
    recent = []
    linearise_us, solve_us, errors, failures = [], [], [], 0
    for step in range(steps):
        t = step * tau
        p_d = reference(t)
        recent = (recent + [p_d])[-window:]
        if len(recent) >= 2:
            ts = np.arange(len(recent)) - (len(recent) - 1) / 2
            velocity = (ts[:, None] * (np.array(recent) - np.mean(recent, axis=0))).sum(0) / (ts @ ts * tau)
        else:
            velocity = np.zeros(3)
        predicted = np.stack([p_d + velocity * (k + 1) * tau for k in range(n)], axis=1)
        shifted = np.concatenate([plan[:, 1:], plan[:, -1:]], axis=1)
        started = time.perf_counter()
        h, g, a, c = qp_data(qk, u_last, shifted, predicted)
        linearised = time.perf_counter()
        c = np.asarray(c).ravel()
        result = solver(h=h, g=g, a=a, lba=lo - c, uba=hi - c, lbx=lbx)
        solved = time.perf_counter()
        linearise_us.append((linearised - started) * 1e6)
        solve_us.append((solved - linearised) * 1e6)
        if not solver.stats()["success"]:
            failures += 1
            u = plan[:, 1] if n > 1 else np.zeros(DOF)
            plan = shifted
        else:
            z = np.asarray(result["x"]).ravel()
            dz = z[: DOF * n].reshape(n, DOF).T
            previous = np.concatenate([np.zeros((DOF, 1)), dz[:, :-1]], axis=1)
            plan = shifted + (dz - previous) / tau
            u = plan[:, 0]
        u = np.clip(u, u_last - amax * tau, u_last + amax * tau)
        u = np.clip(u, -vmax, vmax)
        qk = qk + u * tau
        u_last = u
        errors.append(float(np.linalg.norm(np.asarray(tool(qk)).ravel() - p_d)))

    total = [a + b for a, b in zip(linearise_us, solve_us)]

    def figures(v):
        v = sorted(v)
        return {
            "mean": statistics.fmean(v),
            "p50": v[len(v) // 2],
            "p99": v[min(len(v) - 1, math.ceil(0.99 * len(v)) - 1)],
            "max": v[-1],
        }

    report = {
        "trace": Path(args.trace).name,
        "steps": steps,
        "rows_per_qp": int(constraint.shape[0]),
        "variables": int(x.shape[0]),
        "tick_us": figures(total),
        "linearise_and_assemble_us": figures(linearise_us),
        "qpoases_us": figures(solve_us),
        "failed_qps": failures,
        "mean_tracking_error_m": statistics.fmean(errors),
        "casadi": ca.__version__,
    }
    if args.json:
        print(json.dumps(report))
        return
    t, lin, qp = report["tick_us"], report["linearise_and_assemble_us"], report["qpoases_us"]
    print(f"CasADi {ca.__version__} + qpOASES RTI: {report['trace']} ({steps} ticks, {report['variables']} variables, {report['rows_per_qp']} rows)")
    print(f"  time per tick   mean {t['mean']:.0f} µs  median {t['p50']:.0f}  p99 {t['p99']:.0f}  worst {t['max']:.0f}")
    print(f"  CasADi linearise + assemble  mean {lin['mean']:.0f} µs  median {lin['p50']:.0f}")
    print(f"  qpOASES                      mean {qp['mean']:.0f} µs  median {qp['p50']:.0f}")
    print(f"  failed QPs {failures}, mean tracking error {report['mean_tracking_error_m'] * 1e3:.1f} mm")


if __name__ == "__main__":
    main()
