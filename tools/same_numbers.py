#!/usr/bin/env python3
"""Whether two builds of shared-control compute the same numbers: both run the same evaluations
(every controller, raw and shielded, in the paper's scene, in moving scenes, and in the operator's
profile) and every number of every episode's summary in results.json is compared to the last bit,
timings left out. A refactoring must print "identical"; anything else lists the episodes and the
numbers that moved.

    python3 tools/same_numbers.py OLD_BINARY NEW_BINARY [--trajectories 6]
"""

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

CONTROLLERS = "drl,drl-scene,mpc,direct,hybrid"
RUNS = {
    "paper": ["--sets", "set1,set2,set3"],
    "moving": ["--sets", "set1", "--scenes", "moving"],
    "teleop": ["--sets", "set2", "--profile", "teleop"],
}
# Keys whose values are wall-clock times, or carry no number of the episode's.
TIMING = ("compute", "_us", "wall", "threads", "latency", "call_times", "handling")


def leaves(value, path, out):
    if isinstance(value, dict):
        for key in sorted(value):
            if not any(t in key for t in TIMING):
                leaves(value[key], f"{path}.{key}", out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            leaves(v, f"{path}[{i}]", out)
    else:
        out[path] = repr(value)


def numbers(binary, trajectories, work):
    out = {}
    for name, args in RUNS.items():
        target = work / name
        subprocess.run(
            [binary, "eval", "--controllers", CONTROLLERS, "--trajectories", str(trajectories),
             "--duration", "40", "--shield", "on", *args, "--out", str(target)],
            check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )
        results = json.loads((target / "results.json").read_text())
        for episode in results["episodes"]:
            key = f"{name} {episode['controller']}/{episode['set']}/{episode['trace_index']}"
            summary = dict(episode.get("summary") or {})
            # Figures that moved between nested and flat in the summary are compared by name.
            summary.update(summary.pop("controller_report", {}))
            hybrid = summary.get("hybrid")
            if isinstance(hybrid, dict) and "mpc" in hybrid:
                summary["mpc"] = hybrid.pop("mpc")
            shield = summary.get("shield")
            if isinstance(shield, dict):
                shield.pop("packets", None)
            summary.pop("packets", None)
            leaves(summary, key, out)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--trajectories", type=int, default=6)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        work = Path(work)
        old = numbers(args.old, args.trajectories, work / "old")
        new = numbers(args.new, args.trajectories, work / "new")
    moved = sorted(k for k in old.keys() | new.keys() if old.get(k) != new.get(k))
    episodes = {k.rsplit(".", 1)[0].split(".")[0] for k in old}
    if not moved:
        print(f"identical: {len(old)} numbers of {len(episodes)} episodes")
        return 0
    changed = sorted({k.split(".")[0] for k in moved})
    print(f"{len(moved)} of {len(old)} numbers differ, in {len(changed)} of {len(episodes)} episodes:")
    for key in moved:
        print(f"  {key}: {old.get(key)} -> {new.get(key)}")
    return 1


if __name__ == "__main__":
    sys.exit(main())
