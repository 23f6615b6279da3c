#!/usr/bin/python3
"""Converts every <traj>/traj_data.json of a simulator dataset into the traj_data.pkl that
visualnav-transformer's training (and tools/train_sim.py) reads.

  sim_dataset_to_pkl.py DATA [--check]

traj_data.json: {"position": [[x, y], ...N], "yaw": [...N], "perturbed": [0|1, ...N]} (odom frame,
metres / radians; "perturbed", optional, marks the frames whose expert guidance was in an imperfection
episode: a detour or a turn away).
traj_data.pkl:  {"position": np.ndarray (N, 2) float64, "yaw": np.ndarray (N,) float64} (pickle), plus
"perturbed": np.ndarray (N,) bool when the json has it (upstream's training ignores extra keys).

The trajectories are those named in DATA/manifest.json "trajectories" (names or objects with a "name"),
else every sub-folder holding a traj_data.json. Each must hold 0.jpg .. (N-1).jpg. Idempotent: a pkl
whose content already equals the json is left untouched. --check only validates. Exit status 0 = all
converted (or already current), 2 = a malformed folder (each problem is printed).
"""

import argparse
import json
import os
import pickle
import sys
from typing import List

import numpy as np


class Malformed(Exception):
    """A problem with one trajectory or the dataset folder."""


def load_json(path: str):
    """The JSON document at ``path``; Malformed when it is missing or not valid JSON."""
    if not os.path.isfile(path):
        raise Malformed(f"{path}: missing")
    try:
        with open(path) as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise Malformed(f"{path}: not valid JSON ({e})") from None


def trajectory_names(data: str) -> List[str]:
    """Names from manifest.json "trajectories", or the sub-folders holding a traj_data.json."""
    manifest = os.path.join(data, "manifest.json")
    if not os.path.isfile(manifest):
        raise Malformed(f"{manifest}: missing (not a simulator dataset folder?)")
    doc = load_json(manifest)
    entries = doc.get("trajectories")
    if isinstance(entries, list) and entries:
        names = []
        for e in entries:
            name = e.get("name") if isinstance(e, dict) else e
            if not isinstance(name, str) or not name:
                raise Malformed(f"{manifest}: trajectories entry {e!r} has no name")
            names.append(name)
        return names
    names = sorted(d for d in os.listdir(data) if os.path.isfile(os.path.join(data, d, "traj_data.json")))
    if not names:
        raise Malformed(f"{data}: no trajectory folder with a traj_data.json")
    return names


def read_json_trajectory(folder: str):
    """{"position": (N, 2), "yaw": (N,)[, "perturbed": (N,) bool]} from traj_data.json, frames checked."""
    path = os.path.join(folder, "traj_data.json")
    doc = load_json(path)
    if not isinstance(doc, dict) or "position" not in doc or "yaw" not in doc:
        raise Malformed(f"{path}: needs the keys \"position\" and \"yaw\"")
    try:
        pos = np.asarray(doc["position"], dtype=np.float64)
        yaw = np.asarray(doc["yaw"], dtype=np.float64)
    except (TypeError, ValueError):
        raise Malformed(f"{path}: position / yaw are not numeric arrays") from None
    if pos.ndim != 2 or pos.shape[1] != 2:
        raise Malformed(f"{path}: position must be N x 2, got shape {pos.shape}")
    if yaw.ndim != 1 or len(yaw) != len(pos):
        raise Malformed(f"{path}: yaw must have N = {len(pos)} values, got shape {yaw.shape}")
    if len(pos) == 0:
        raise Malformed(f"{path}: empty trajectory")
    if not (np.isfinite(pos).all() and np.isfinite(yaw).all()):
        raise Malformed(f"{path}: non-finite position or yaw")
    out = {"position": pos, "yaw": yaw}
    if "perturbed" in doc:
        flags = doc["perturbed"]
        if not isinstance(flags, list) or len(flags) != len(pos) or any(f not in (0, 1) for f in flags):
            raise Malformed(f"{path}: perturbed must hold N = {len(pos)} values, each 0 or 1")
        out["perturbed"] = np.asarray(flags, dtype=bool)
    missing = [i for i in range(len(pos)) if not os.path.isfile(os.path.join(folder, f"{i}.jpg"))]
    if missing:
        raise Malformed(f"{folder}: {len(missing)} of {len(pos)} frames missing (first {missing[0]}.jpg)")
    return out


def is_current(path: str, arrays) -> bool:
    """True when ``path`` already holds exactly these arrays (the same keys, values and dtypes)."""
    try:
        with open(path, "rb") as f:
            old = pickle.load(f)
        return set(old) == set(arrays) and all(
            np.asarray(old[k]).dtype == v.dtype and np.array_equal(np.asarray(old[k]), v) for k, v in arrays.items())
    except Exception:  # noqa: BLE001 - any unreadable pkl is rewritten
        return False


def convert(data: str, check_only: bool = False, log=print) -> int:
    """Converts (or checks) every trajectory; returns the exit status."""
    try:
        names = trajectory_names(data)
    except Malformed as e:
        log(f"error: {e}")
        return 2
    problems, written, current = [], 0, 0
    for name in names:
        folder = os.path.join(data, name)
        try:
            arrays = read_json_trajectory(folder)
        except Malformed as e:
            problems.append(str(e))
            continue
        out = os.path.join(folder, "traj_data.pkl")
        if is_current(out, arrays):
            current += 1
            continue
        if check_only:
            problems.append(f"{out}: missing or out of date")
            continue
        tmp = out + ".tmp"
        with open(tmp, "wb") as f:
            pickle.dump(arrays, f)
        os.replace(tmp, out)
        written += 1
    for p in problems:
        log(f"error: {p}")
    for split in ("train", "test"):
        split_file = os.path.join(data, "splits", split, "traj_names.txt")
        if not os.path.isfile(split_file):
            log(f"warning: {split_file} missing (tools/train_sim.py needs it)")
    log(f"{data}: {len(names)} trajectories, {written} pkl written, {current} already current, "
        f"{len(problems)} problems")
    return 2 if problems else 0


def main(argv=None) -> int:
    """Entry point."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data", help="dataset folder (holds manifest.json)")
    p.add_argument("--check", action="store_true", help="validate only; report missing or stale pkl files")
    args = p.parse_args(argv)
    if not os.path.isdir(args.data):
        print(f"error: {args.data}: not a folder", file=sys.stderr)
        return 2
    return convert(args.data, args.check, log=lambda m: print(m, file=sys.stderr if m.startswith("error") else
                                                               sys.stdout))


if __name__ == "__main__":
    sys.exit(main())
