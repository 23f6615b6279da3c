#!/usr/bin/python3
"""Builds the reduced-width ("xtiny") random-weight test networks and writes the committed fixtures.

Writes, under the output folder (default: tests/fixtures/models of this repository):
  images/           synthetic 160x120 frame_0..5.png, goal.png, depth_input.png (84x64), topomap/0..4.png
  gnm/, vint/       model.onnx, model.torchscript + golden.json
  nomad/            encoder, unet, dist (.onnx and .torchscript) + golden.json
  depth_anything_v2/ model.onnx, model.torchscript + golden.json
  bad/              wrong_io.onnx (input "x", output "y"), not_onnx.onnx (text), no_interface.torchscript
  checks.json       versions, file sizes, every OpenCV-vs-PyTorch difference
Every graph goes through the same export path as tools/export_onnx.py and is verified with
cv2.dnn on random inputs and on the golden inputs, its TorchScript twin (torchscript_io: traced from the
upstream formulation, frozen) against PyTorch eager; the script exits 1 if any check fails.
Deterministic: fixed torch and numpy seeds. Run with Debian's /usr/bin/python3 (see tools/README.md).
"""

import argparse
import json
import os
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from saferpath_models import configs, golden, graphs, images, onnx_io, torchscript_io, weights  # noqa: E402

SEED = 5
FRAMES = [f"frame_{i}.png" for i in range(6)]
IMAGE_WH = (160, 120)
DEPTH_WH = (84, 64)
DEPTH_INPUT_SIZE = 56
NUM_SAMPLES = 8
TOLERANCE = {"gnm": 1e-4, "vint": 1e-4, "encoder": 1e-4, "dist": 1e-4, "unet": 1e-3, "ddpm": 1e-3,
             "depth_raw": 1e-4, "depth_normalized": 1e-4}
MODEL_SEEDS = {"gnm": 1, "vint": 2, "nomad": 3, "depth_anything_v2": 4}


def default_out() -> str:
    """tests/fixtures/models of the repository holding this script."""
    return os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "fixtures", "models")


def write_images(out: str) -> str:
    """Writes the synthetic fixture images; returns the image folder."""
    folder = os.path.join(out, "images")
    os.makedirs(os.path.join(folder, "topomap"), exist_ok=True)
    for i, name in enumerate(FRAMES):
        images.write_rgb(os.path.join(folder, name), images.synthetic_image(i, *IMAGE_WH, seed=SEED))
    images.write_rgb(os.path.join(folder, "goal.png"), images.synthetic_image(9, *IMAGE_WH, seed=SEED + 1))
    images.write_rgb(os.path.join(folder, "depth_input.png"), images.synthetic_depth_scene(*DEPTH_WH, seed=SEED))
    for i in range(5):
        images.write_rgb(os.path.join(folder, "topomap", f"{i}.png"),
                         images.synthetic_image(i + 3, *IMAGE_WH, seed=SEED + 2))
    return folder


def build_xtiny(name: str):
    """The xtiny modules of ``name`` with seeded random weights."""
    torch.manual_seed(SEED * 100 + MODEL_SEEDS[name])
    parts, cfg = configs.build(name, "xtiny")
    gen = torch.Generator().manual_seed(SEED * 1000 + MODEL_SEEDS[name])
    for part in parts.values():
        weights.randomize_(part, gen)
    return parts, cfg


def verify_all(specs, folder: str, report: dict, prefix: str) -> bool:
    """Exports and verifies each spec into ``folder``; records the results; returns True if all passed."""
    ok = True
    for spec in specs:
        path = os.path.join(folder, spec.file)
        v = graphs.export_and_verify(spec, path)
        report[f"{prefix}/{spec.file}"] = {
            "random_inputs_cv_vs_pytorch": v.cv_vs_reference, "export_module_vs_upstream_form": v.torch_vs_reference,
            "tolerance": v.tolerance, "passed": v.passed, "bytes": os.path.getsize(path),
            "nodes": onnx_io.count_nodes(path), "params": sum(p.numel() for p in spec.module.parameters()),
            "opencv_output_shapes": [list(s) for s in v.cv_shapes]}
        print(f"{prefix}/{spec.file}: {report[f'{prefix}/{spec.file}']}")
        ok = ok and v.passed
        ts = torchscript_io.export_and_verify(spec, os.path.join(folder, torchscript_io.torchscript_file(spec.file)))
        report[f"{prefix}/{ts['file']}"] = ts
        print(f"{prefix}/{ts['file']}: {ts}")
        ok = ok and ts["passed"]
    return ok


def model_section(cfg: dict, keys) -> dict:
    """The hyper-parameters of ``cfg`` named in ``keys``."""
    return {k: cfg[k] for k in keys}


def make_nav(name: str, out: str, image_dir: str, report: dict) -> bool:
    """GNM or ViNT fixture."""
    parts, cfg = build_xtiny(name)
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    rng = np.random.RandomState(SEED)
    spec = graphs.nav_spec(parts["model"], cfg, rng)
    weights.calibrate_batchnorm_(parts["model"], graphs.calibration_batch(spec))
    ok = verify_all([spec], folder, report, name)
    g = golden.nav_golden(parts["model"], cfg, image_dir, FRAMES, "goal.png", os.path.join(folder, "model.onnx"))
    keys = ["image_size", "context_size", "len_traj_pred", "learn_angle", "obs_encoding_size"]
    doc = {
        "model": dict(model_section(cfg, keys), size="xtiny", action_params=4 if cfg["learn_angle"] else 2),
        "graph": {"file": "model.onnx", "inputs": {"obs_img": [1, 3 * (cfg["context_size"] + 1)] + cfg["image_size"][::-1],
                                                   "goal_img": [1, 3] + cfg["image_size"][::-1]},
                  "outputs": {"dist": [1, 1], "action": [1, cfg["len_traj_pred"], 4 if cfg["learn_angle"] else 2]}},
        "inputs": {"frames": [f"images/{f}" for f in FRAMES], "goal": "images/goal.png"},
        "tolerance": TOLERANCE[name],
        **g["outputs"],
    }
    write_json(os.path.join(folder, "golden.json"), doc)
    report[f"{name}/golden"] = {k: g[k] for k in ("opencv_max_abs_diff", "pil_vs_inter_area", "sensitivity")}
    return ok and g["opencv_max_abs_diff"] <= TOLERANCE[name]


def make_nomad(out: str, image_dir: str, report: dict) -> bool:
    """NoMaD fixture (three graphs, one golden.json)."""
    parts, cfg = build_xtiny("nomad")
    folder = os.path.join(out, "nomad")
    os.makedirs(folder, exist_ok=True)
    rng = np.random.RandomState(SEED)
    ok = verify_all(graphs.nomad_specs(parts, cfg, rng, num_samples=NUM_SAMPLES, unet_atol=TOLERANCE["unet"]),
                    folder, report, "nomad")
    paths = {k: os.path.join(folder, f"{k}.onnx") for k in ("encoder", "unet", "dist")}
    frames = FRAMES[-(cfg["context_size"] + 1):]
    g = golden.nomad_golden(parts, cfg, image_dir, frames, "goal.png", paths, NUM_SAMPLES, SEED)
    d, t = cfg["encoding_size"], cfg["len_traj_pred"]
    keys = ["image_size", "context_size", "len_traj_pred", "learn_angle", "encoding_size", "num_diffusion_iters",
            "down_dims", "diffusion_step_embed_dim"]
    doc = {
        "model": dict(model_section(cfg, keys), size="xtiny", num_samples=NUM_SAMPLES, action_stats=g["action_stats"],
                      scheduler="DDPM squaredcos_cap_v2, clip_sample, epsilon, fixed_small; timesteps 9..0"),
        "graph": {
            "encoder.onnx": {"inputs": {"obs_img": [1, 3 * (cfg["context_size"] + 1)] + cfg["image_size"][::-1],
                                        "goal_img": [1, 3] + cfg["image_size"][::-1], "goal_mask": [1]},
                             "outputs": {"obsgoal_cond": [1, d]}},
            "unet.onnx": {"inputs": {"sample": [NUM_SAMPLES, t, 2], "timestep": [1], "global_cond": [NUM_SAMPLES, d]},
                          "outputs": {"noise_pred": [NUM_SAMPLES, t, 2]}},
            "dist.onnx": {"inputs": {"obsgoal_cond": [1, d]}, "outputs": {"dist": [1, 1]}}},
        "inputs": {"frames": [f"images/{f}" for f in frames], "goal": "images/goal.png", "goal_mask": [0, 1]},
        "tolerance": {k: TOLERANCE[k] for k in ("encoder", "dist", "unet", "ddpm")},
        **g["outputs"],
    }
    write_json(os.path.join(folder, "golden.json"), doc)
    report["nomad/golden"] = {k: g[k] for k in ("opencv_max_abs_diff", "pil_vs_inter_area", "sensitivity")}
    diffs = g["opencv_max_abs_diff"]
    return (ok and diffs["encoder"] <= TOLERANCE["encoder"] and diffs["dist"] <= TOLERANCE["dist"]
            and diffs["unet"] <= TOLERANCE["unet"] and diffs["ddpm_waypoints"] <= TOLERANCE["ddpm"])


def make_dav2(out: str, image_dir: str, report: dict) -> bool:
    """Depth-Anything-V2 fixture."""
    parts, cfg = build_xtiny("depth_anything_v2")
    folder = os.path.join(out, "depth_anything_v2")
    os.makedirs(folder, exist_ok=True)
    rng = np.random.RandomState(SEED)
    model = parts["model"]
    ok = verify_all([graphs.dav2_spec(model, cfg["input_hw"], rng)], folder, report, "depth_anything_v2")
    g = golden.dav2_golden(model, image_dir, "depth_input.png", DEPTH_INPUT_SIZE, os.path.join(folder, "model.onnx"))
    if g["outputs"]["network_input_hw"] != list(cfg["input_hw"]):
        raise RuntimeError(f"size rule gives {g['outputs']['network_input_hw']}, graph exported for {cfg['input_hw']}")
    h, w = cfg["input_hw"]
    doc = {
        "model": {"size": "xtiny", "input_size": DEPTH_INPUT_SIZE, "patch": 14, **{k: v for k, v in
                  configs.XTINY_DAV2.items() if k != "layers"}, "intermediate_layers": list(configs.XTINY_DAV2["layers"])},
        "graph": {"file": "model.onnx", "inputs": {"image": [1, 3, h, w]}, "outputs": {"depth": [1, h, w]}},
        "inputs": {"image": "images/depth_input.png"},
        "preprocessing": ("RGB uint8 -> float32 / 255 -> cv2.resize((w, h), INTER_CUBIC) with (h, w) from upstream's "
                          "keep-aspect lower_bound rule (scale = max(input_size/H, input_size/W); each side np.round'ed "
                          "to a multiple of 14, ceil'ed instead if below input_size) -> ImageNet mean/std -> CHW"),
        "postprocessing": ("depth_raw [h][w] -> cv2.resize(depth_raw, (84, 64), interpolation=cv2.INTER_LINEAR) -> "
                           "(d - min) / (max - min) over the whole map (zeros if max == min)"),
        "tolerance": {"depth_raw": TOLERANCE["depth_raw"], "depth_normalized": TOLERANCE["depth_normalized"]},
        **g["outputs"],
    }
    write_json(os.path.join(folder, "golden.json"), doc)
    report["depth_anything_v2/golden"] = {k: g[k] for k in ("opencv_max_abs_diff", "depth_raw_range", "sensitivity")}
    diffs = g["opencv_max_abs_diff"]
    return ok and diffs["depth_raw"] <= TOLERANCE["depth_raw"] and diffs["depth_normalized"] <= TOLERANCE["depth_normalized"]


def make_bad(out: str) -> None:
    """A valid graph with the wrong tensor names (x -> y), a text file named .onnx and a TorchScript file
    without SaferPath's interface record."""
    folder = os.path.join(out, "bad")
    os.makedirs(folder, exist_ok=True)
    onnx_io.export(torch.nn.ReLU(), [torch.zeros(1, 3, 64, 85)], ["x"], ["y"], os.path.join(folder, "wrong_io.onnx"))
    with open(os.path.join(folder, "not_onnx.onnx"), "w") as f:
        f.write("This is a text file, not an ONNX model (fixture for the loader's error message).\n")
    torch.jit.save(torch.jit.trace(torch.nn.ReLU(), torch.zeros(1, 3, 4, 4)), os.path.join(folder, "no_interface.torchscript"))


def write_json(path: str, doc: dict) -> None:
    """Writes ``doc`` with one top-level key per line (values compact), floats as repr of float32 values."""
    lines = [f" {json.dumps(k)}: {json.dumps(v, separators=(', ', ': '))}" for k, v in doc.items()]
    with open(path, "w") as f:
        f.write("{\n" + ",\n".join(lines) + "\n}\n")


def versions() -> dict:
    """Versions of the libraries that made the fixtures."""
    import cv2
    import onnx
    import torchvision
    return {"torch": torch.__version__, "torchvision": torchvision.__version__, "onnx": onnx.__version__,
            "opencv": cv2.__version__, "numpy": np.__version__, "opset": onnx_io.OPSET}


def main() -> int:
    """Command line entry point."""
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=default_out(), help="output folder (default: %(default)s)")
    args = parser.parse_args()
    torch.set_num_threads(1)
    os.makedirs(args.out, exist_ok=True)
    image_dir = write_images(args.out)
    report = {}
    ok = make_nav("gnm", args.out, image_dir, report)
    ok = make_nav("vint", args.out, image_dir, report) and ok
    ok = make_nomad(args.out, image_dir, report) and ok
    ok = make_dav2(args.out, image_dir, report) and ok
    make_bad(args.out)
    sizes = {}
    for root, _, files in os.walk(args.out):
        for f in sorted(files):
            rel = os.path.relpath(os.path.join(root, f), args.out)
            if rel not in ("README.md", "checks.json"):
                sizes[rel] = os.path.getsize(os.path.join(root, f))
    with open(os.path.join(args.out, "checks.json"), "w") as f:
        json.dump({"versions": versions(), "tolerance": TOLERANCE, "checks": report, "all_passed": ok,
                   "bytes": dict(sorted(sizes.items()))}, f, indent=1)
        f.write("\n")
    print(f"total fixture bytes: {sum(sizes.values())}; all checks passed: {ok}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
