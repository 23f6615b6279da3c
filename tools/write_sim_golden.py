#!/usr/bin/python3
"""Writes golden.json for models trained by tools/train_sim.py, on real simulator frames.

  write_sim_golden.py MODEL_DIR [MODEL_DIR ...] --data DATA_DIR
  write_sim_golden.py models/sim/gnm models/sim/vint models/sim/nomad --data data/sim_nav

For each MODEL_DIR (a train_sim.py --out folder: best.pt, manifest.json, export.json, metrics.json and
the exported graphs) the trained module(s) are rebuilt from best.pt as train_sim.py's export does
(presets.build(model, preset) + load_state_dict, eval). MODEL_DIR/golden.json then gets exactly the
structure of tests/fixtures/models/<model>/golden.json (tools/make_test_models.py; same keys, so the
C++ golden test code reads both), computed with the same saferpath_models.golden functions and with
make_test_models.py's tolerances and DDPM noise seed, and MODEL_DIR/golden_checks.json the measured
differences (OpenCV vs PyTorch, PIL vs INTER_AREA, sensitivity to preprocessing mistakes).

Inputs: real frames of the first trajectory of DATA/splits/test/traj_names.txt, written as RGB PNG to
ROOT/golden_inputs/ws<ws>/ (ROOT = the folder holding the model folders, e.g. models/sim; shared by all
models trained with waypoint spacing ws): frame_<i>.png for i = 0, ws, ..., C*ws (ws = the training's --waypoint-spacing from
metrics.json, C = the largest context_size of gnm/vint/nomad and of the given models, so the shared
frames do not depend on which models are passed) and goal.png = frame C*ws + 8*ws. Each golden.json
lists the frames its model sees, oldest first (its context_size + 1 newest of them). Every image path in
golden.json is relative to ROOT; graph file names are relative to MODEL_DIR (as in the fixtures).
golden_inputs/ws<ws>/inputs.json records where the frames came from; a later run reuses them when its data
holds the same frames pixel for pixel (any dataset folder: a copy, or one regenerated with perturbed-frame
marks), and stops (exit 2) when it would need different ones, rather than break the other models' golden.json.

The exported graphs in MODEL_DIR are run with OpenCV's DNN module on the golden inputs. Exit status:
0 = every difference within its tolerance; 1 = at least one is not (golden.json is still written);
2 = bad arguments, model folder or data. Deterministic (1 thread, seeded). Debian's /usr/bin/python3.
"""

import argparse
import json
import os
import sys

import cv2
import numpy as np
import torch

TOOLS = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(TOOLS)
sys.path.insert(0, TOOLS)

import make_test_models as fixtures  # noqa: E402  (TOLERANCE, SEED, write_json, model_section)
from saferpath_models import configs, golden, images, preprocess  # noqa: E402
from saferpath_models.training import dataset as ds  # noqa: E402
from saferpath_models.training import presets, report  # noqa: E402
from saferpath_models.training.nomad_module import NoMaDParts  # noqa: E402

INPUTS = "golden_inputs"


def inputs_folder(spacing: int) -> str:
    """The golden_inputs subfolder of the frames for models trained with this waypoint spacing."""
    return f"{INPUTS}/ws{spacing}"
GOAL_STEPS = 8
MODELS = ("gnm", "vint", "nomad")
NAV_KEYS = ["image_size", "context_size", "len_traj_pred", "learn_angle", "obs_encoding_size"]
NOMAD_KEYS = ["image_size", "context_size", "len_traj_pred", "learn_angle", "encoding_size", "num_diffusion_iters",
              "down_dims", "diffusion_step_embed_dim"]
GRAPHS = {"gnm": ("model.onnx",), "vint": ("model.onnx",), "nomad": ("encoder.onnx", "unet.onnx", "dist.onnx")}


class Error(RuntimeError):
    """A bad model folder, dataset or argument (exit status 2)."""


def read_json(path: str) -> dict:
    """A JSON file as a dict (Error if missing or malformed)."""
    if not os.path.isfile(path):
        raise Error(f"{path}: missing")
    try:
        with open(path) as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise Error(f"{path}: not valid JSON ({e})") from None


class Trained:
    """One train_sim.py output folder: metadata and the rebuilt, trained modules."""

    def __init__(self, folder: str):
        self.folder = os.path.abspath(folder)
        self.root = os.path.dirname(self.folder)
        manifest = read_json(os.path.join(self.folder, "manifest.json"))
        self.export = read_json(os.path.join(self.folder, "export.json"))
        self.metrics = read_json(os.path.join(self.folder, "metrics.json"))
        self.kind = manifest.get("model")
        if self.kind not in MODELS or self.export.get("model") != self.kind:
            raise Error(f"{self.folder}: manifest.json model {self.kind!r} / export.json model "
                        f"{self.export.get('model')!r} (expected the same one of {MODELS})")
        self.preset = manifest.get("preset")
        if self.preset not in presets.PRESETS or self.export.get("training", {}).get("preset", self.preset) != self.preset:
            raise Error(f"{self.folder}: preset {self.preset!r} in manifest.json, "
                        f"{self.export.get('training', {}).get('preset')!r} in export.json")
        args = self.metrics.get("arguments", {})
        self.spacing = args.get("waypoint_spacing")
        if not isinstance(self.spacing, int) or self.spacing < 1:
            raise Error(f"{self.folder}/metrics.json: arguments.waypoint_spacing must be a positive integer, "
                        f"got {self.spacing!r}")
        self.seed = int(manifest.get("seed", args.get("seed", 0)))
        missing = [f for f in ("best.pt",) + GRAPHS[self.kind] if not os.path.isfile(os.path.join(self.folder, f))]
        if missing:
            raise Error(f"{self.folder}: missing {', '.join(missing)}")

        # As train_sim.py: seeded build of the preset, best.pt into the module train_sim saved, eval, CPU.
        torch.manual_seed(self.seed)
        parts, self.cfg, _ = presets.build(self.kind, self.preset)
        if json.loads(json.dumps(self.cfg)) != manifest.get("config"):
            raise Error(f"{self.folder}: preset {self.preset!r} builds config {self.cfg}, manifest.json has "
                        f"{manifest.get('config')} (tools changed since training?)")
        module = NoMaDParts(parts) if self.kind == "nomad" else parts["model"]
        module.load_state_dict(torch.load(os.path.join(self.folder, "best.pt"), map_location="cpu"))
        module.to("cpu").eval()
        self.parts = module.parts() if self.kind == "nomad" else {"model": module}
        for m in self.parts.values():
            m.eval()
        self.num_samples = int(self.export.get("config", {}).get("num_samples", configs.FULL["nomad"]["num_samples"]))


def same_pixels(folder: str, data: str, doc: dict) -> bool:
    """True when every golden input PNG in ``folder`` holds exactly the pixels of its source frame in ``data``."""
    for out, src in list(doc["frames"].items()) + list(doc["goal"].items()):
        path = os.path.join(folder, out)
        if not os.path.isfile(path):
            return False
        if not np.array_equal(preprocess.read_rgb(path), preprocess.read_rgb(os.path.join(data, src))):
            return False
    return True


def prepare_inputs(data: str, root: str, spacing: int, context: int) -> dict:
    """Writes ROOT/golden_inputs/ws<spacing> (frames, goal.png, inputs.json); returns inputs.json's content."""
    name = ds.read_split(data, "test")[0]
    n = len(ds.load_trajectory(data, name)["position"])
    current = context * spacing
    goal = current + GOAL_STEPS * spacing
    if goal >= n:
        raise Error(f"{data}/{name}: {n} frames, the goal frame {goal} (= {context} * {spacing} + {GOAL_STEPS} * "
                    f"{spacing}) is past its end")
    frames = list(range(0, current + 1, spacing))
    doc = {"data_dir": os.path.abspath(data),
           "data_manifest_sha256": report.sha256_file(os.path.join(data, "manifest.json")),
           "trajectory": name, "trajectory_frames": n, "waypoint_spacing": spacing,
           "frames": {f"frame_{i}.png": f"{name}/{i}.jpg" for i in frames},
           "goal": {"goal.png": f"{name}/{goal}.jpg"},
           "written_by": "tools/write_sim_golden.py (RGB PNG, as saferpath_models.images.write_rgb)"}
    doc["folder"] = inputs_folder(spacing)
    folder = os.path.join(root, doc["folder"])
    record = os.path.join(folder, "inputs.json")
    if os.path.isfile(record):
        # The inputs are shared by every golden.json beside them, so a later run must see the very same
        # frames, pixel for pixel; the dataset folder may differ (a copy, or one regenerated with
        # perturbed-frame marks, whose manifest then differs). The record keeps naming the first.
        old = read_json(record)
        keys = ("trajectory", "waypoint_spacing", "frames", "goal")
        if any(old.get(k) != doc[k] for k in keys) or not same_pixels(folder, data, doc):
            raise Error(f"{record}: written for other inputs ({ {k: old.get(k) for k in keys[:3]} }, data "
                        f"{old.get('data_manifest_sha256')}) than this run needs "
                        f"({ {k: doc[k] for k in keys[:3]} }, data {doc['data_manifest_sha256']}; or the same "
                        f"frames with other pixels); the golden.json files beside it refer to them. Remove "
                        f"{folder} and rerun for every model of {root}")
        return old
    os.makedirs(folder, exist_ok=True)
    for out, src in list(doc["frames"].items()) + list(doc["goal"].items()):
        images.write_rgb(os.path.join(folder, out), preprocess.read_rgb(os.path.join(data, src)))
    fixtures.write_json(record, doc)
    return doc


def context_frames(t: Trained, inputs: dict):
    """The golden_inputs frames model ``t`` sees, oldest first, relative to the root."""
    names = list(inputs["frames"])
    c = t.cfg["context_size"]
    if c + 1 > len(names):
        raise Error(f"{t.folder}: context_size {c} needs {c + 1} frames, golden_inputs has {len(names)}")
    return [f"{inputs['folder']}/{f}" for f in names[-(c + 1):]]


def check_graph_shapes(t: Trained, graph: dict) -> None:
    """The golden.json graph section must agree with export.json's record of the exported graphs."""
    per_file = {GRAPHS[t.kind][0]: graph} if t.kind != "nomad" else graph
    for file, io in per_file.items():
        rec = t.export.get("graphs", {}).get(file, {})
        for side in ("inputs", "outputs"):
            want = {k: list(v) for k, v in io[side].items()}
            have = {k: list(v) for k, v in rec.get(side, {}).items()}
            if want != have:
                raise Error(f"{t.folder}/export.json: {file} {side} {have}, golden.json would say {want}")


def nav_doc(t: Trained, inputs: dict):
    """GNM / ViNT golden.json and checks (as make_test_models.make_nav)."""
    cfg, name = t.cfg, t.kind
    frames = context_frames(t, inputs)
    g = golden.nav_golden(t.parts["model"], cfg, t.root, frames, f"{inputs['folder']}/goal.png",
                          os.path.join(t.folder, "model.onnx"))
    doc = {
        "model": dict(fixtures.model_section(cfg, NAV_KEYS), size=t.preset, action_params=4 if cfg["learn_angle"] else 2),
        "graph": {"file": "model.onnx", "inputs": {"obs_img": [1, 3 * (cfg["context_size"] + 1)] + cfg["image_size"][::-1],
                                                   "goal_img": [1, 3] + cfg["image_size"][::-1]},
                  "outputs": {"dist": [1, 1], "action": [1, cfg["len_traj_pred"], 4 if cfg["learn_angle"] else 2]}},
        "inputs": {"frames": frames, "goal": f"{inputs['folder']}/goal.png"},
        "tolerance": fixtures.TOLERANCE[name],
        **g["outputs"],
    }
    check_graph_shapes(t, {k: doc["graph"][k] for k in ("inputs", "outputs")})
    checks = {k: g[k] for k in ("opencv_max_abs_diff", "pil_vs_inter_area", "sensitivity")}
    return doc, checks, g["opencv_max_abs_diff"] <= fixtures.TOLERANCE[name]


def nomad_doc(t: Trained, inputs: dict):
    """NoMaD golden.json and checks (as make_test_models.make_nomad)."""
    cfg, s = t.cfg, t.num_samples
    frames = context_frames(t, inputs)
    paths = {k: os.path.join(t.folder, f"{k}.onnx") for k in ("encoder", "unet", "dist")}
    g = golden.nomad_golden(t.parts, cfg, t.root, frames, f"{inputs['folder']}/goal.png", paths, s, fixtures.SEED)
    d, steps, n = cfg["encoding_size"], cfg["len_traj_pred"], cfg["num_diffusion_iters"]
    tol = {k: fixtures.TOLERANCE[k] for k in ("encoder", "dist", "unet", "ddpm")}
    doc = {
        "model": dict(fixtures.model_section(cfg, NOMAD_KEYS), size=t.preset, num_samples=s,
                      action_stats=g["action_stats"],
                      scheduler=f"DDPM squaredcos_cap_v2, clip_sample, epsilon, fixed_small; timesteps {n - 1}..0"),
        "graph": {
            "encoder.onnx": {"inputs": {"obs_img": [1, 3 * (cfg["context_size"] + 1)] + cfg["image_size"][::-1],
                                        "goal_img": [1, 3] + cfg["image_size"][::-1], "goal_mask": [1]},
                             "outputs": {"obsgoal_cond": [1, d]}},
            "unet.onnx": {"inputs": {"sample": [s, steps, 2], "timestep": [1], "global_cond": [s, d]},
                          "outputs": {"noise_pred": [s, steps, 2]}},
            "dist.onnx": {"inputs": {"obsgoal_cond": [1, d]}, "outputs": {"dist": [1, 1]}}},
        "inputs": {"frames": frames, "goal": f"{inputs['folder']}/goal.png", "goal_mask": [0, 1]},
        "tolerance": tol,
        **g["outputs"],
    }
    check_graph_shapes(t, doc["graph"])
    checks = {k: g[k] for k in ("opencv_max_abs_diff", "pil_vs_inter_area", "sensitivity")}
    diffs = g["opencv_max_abs_diff"]
    ok = (diffs["encoder"] <= tol["encoder"] and diffs["dist"] <= tol["dist"] and diffs["unet"] <= tol["unet"]
          and diffs["ddpm_waypoints"] <= tol["ddpm"])
    return doc, checks, ok


def key_structure(value):
    """Nested dict keys of a JSON value (lists and scalars collapse to None)."""
    return {k: key_structure(v) for k, v in value.items()} if isinstance(value, dict) else None


def check_fixture_keys(kind: str, doc: dict) -> None:
    """golden.json must have the committed fixture's keys (skipped where the fixture is absent)."""
    path = os.path.join(fixtures.default_out(), kind, "golden.json")
    if os.path.isfile(path):
        want = key_structure(read_json(path))
        if key_structure(doc) != want:
            raise RuntimeError(f"golden.json keys differ from {path}: {key_structure(doc)} vs {want}")


def main(argv=None) -> int:
    """Command line entry point."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("model_dirs", nargs="+", metavar="MODEL_DIR", help="train_sim.py output folder")
    p.add_argument("--data", required=True, help="the simulator dataset the models were trained on")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    cv2.setNumThreads(1)
    try:
        trained = [Trained(d) for d in args.model_dirs]
        roots = {}
        for t in trained:
            roots.setdefault(t.root, []).append(t)
        inputs = {}
        for root, group in roots.items():
            context = max([configs.FULL[m]["context_size"] for m in MODELS] + [t.cfg["context_size"] for t in group])
            for spacing in sorted({t.spacing for t in group}):
                inputs[(root, spacing)] = prepare_inputs(args.data, root, spacing, context)
    except (Error, ds.DatasetError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    ok = True
    for t in trained:
        try:
            doc, checks, passed = (nomad_doc if t.kind == "nomad" else nav_doc)(t, inputs[(t.root, t.spacing)])
        except Error as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
        check_fixture_keys(t.kind, doc)
        fixtures.write_json(os.path.join(t.folder, "golden.json"), doc)
        report.write_json(os.path.join(t.folder, "golden_checks.json"),
                          {"model": t.kind, "preset": t.preset, "root": t.root, "inputs": doc["inputs"],
                           "tolerance": doc["tolerance"], **checks, "passed": passed,
                           "versions": fixtures.versions()})
        print(f"{t.folder}/golden.json ({t.kind}, preset {t.preset}, frames {doc['inputs']['frames']}): "
              f"max |OpenCV - PyTorch| {checks['opencv_max_abs_diff']} (tolerance {doc['tolerance']}) "
              f"{'OK' if passed else 'FAILED'}")
        ok = ok and passed
    if not ok:
        print("error: at least one OpenCV output differs from PyTorch by more than its tolerance", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
