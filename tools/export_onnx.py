#!/usr/bin/python3
"""Exports GNM, ViNT, NoMaD and Depth-Anything-V2 to ONNX graphs that OpenCV 4.6 DNN runs correctly.

Checkpoint mode (one model per call): loads the official checkpoint into the upstream modules built
from a checkout of their public source, copies the weights into the export-safe re-creations
(tools/saferpath_models, strict key and shape checks), exports at opset 11, and verifies every graph
with cv2.dnn.readNetFromONNX against the upstream PyTorch modules on random inputs (both goal-mask
values, timesteps 9 and 0). Exits 1 if a difference exceeds atol + rtol * max|reference|.

  export_onnx.py gnm --checkpoint gnm_large.pth --visualnav-transformer ~/src/visualnav-transformer --out models
  export_onnx.py vint --checkpoint vint.pth --visualnav-transformer DIR [--efficientnet-pytorch DIR] --out models
  export_onnx.py nomad --checkpoint nomad.pth --visualnav-transformer DIR --diffusion-policy DIR
                 [--efficientnet-pytorch DIR] [--encoder-batch 1 --encoder-batch 9] [--num-samples 8] --out models
  export_onnx.py depth_anything_v2 --checkpoint depth_anything_v2_vits.pth --depth-anything-v2 DIR
                 [--encoder vits] [--depth-size 518 --depth-size 364x476] --out models

Random-weight mode (benchmarks; no checkpoint or checkout needed): full-size graphs with random
weights, verified against the re-creations' upstream formulation, plus per-forward medians of
PyTorch-CPU and OpenCV at 1 and 2 threads.

  export_onnx.py all --random-weights --full-size --depth-size 518 --depth-size 252 --out /work/models-full

Output: OUT/<model>/model.onnx (gnm, vint, depth_anything_v2; model_HxW.onnx when several depth
sizes are asked for), OUT/nomad/{encoder,unet,dist}.onnx (encoder_bN.onnx for batch N != 1), beside each
graph its TorchScript twin for the libtorch back end (model.torchscript, ...: traced from the upstream
formulation, frozen, verified against the same reference; saferpath_models/torchscript_io.py), and
OUT/<model>/export.json (hyper-parameters, tensor shapes, verification, timings).
"""

import argparse
import json
import os
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from saferpath_models import configs, cv_check, graphs, timing, torchscript_io, upstream, weights  # noqa: E402

MODELS = ("gnm", "vint", "nomad", "depth_anything_v2")
UNUSED_UPSTREAM = ("_fc.", "sa_layer.")
SEED = 0


def parse_hw(text: str):
    """"518" -> (518, 518); "364x476" -> (364, 476); both multiples of 14."""
    try:
        parts = [int(v) for v in text.lower().split("x")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"depth size {text!r}: expected N or HxW") from None
    hw = (parts[0], parts[0]) if len(parts) == 1 else tuple(parts)
    if len(hw) != 2 or any(v <= 0 or v % 14 for v in hw):
        raise argparse.ArgumentTypeError(f"depth size {text!r}: sides must be positive multiples of 14")
    return hw


def parse_args(argv):
    """Command line."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("models", nargs="+", choices=MODELS + ("all",), help="model(s) to export")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--checkpoint", help="official checkpoint (.pth) of the model")
    p.add_argument("--visualnav-transformer", help="checkout of robodhruv/visualnav-transformer (GNM, ViNT, NoMaD)")
    p.add_argument("--efficientnet-pytorch", help="checkout of lukemelas/EfficientNet-PyTorch, if the "
                                                  "efficientnet_pytorch package is not installed (ViNT, NoMaD)")
    p.add_argument("--diffusion-policy", help="checkout of real-stanford/diffusion_policy (NoMaD)")
    p.add_argument("--depth-anything-v2", help="checkout of DepthAnything/Depth-Anything-V2")
    p.add_argument("--encoder", default="vits", help="Depth-Anything-V2 variant (default: %(default)s)")
    p.add_argument("--depth-size", type=parse_hw, action="append",
                   help="Depth-Anything-V2 network input, N (square) or HxW, multiples of 14; repeatable "
                        "(default: 518)")
    p.add_argument("--encoder-batch", type=int, action="append",
                   help="NoMaD encoder batch size; repeatable (default: 1)")
    p.add_argument("--num-samples", type=int, default=8, help="NoMaD UNet batch = samples (default: %(default)s)")
    p.add_argument("--random-weights", action="store_true", help="random weights instead of a checkpoint")
    p.add_argument("--full-size", action="store_true", help="full-size networks (required with --random-weights)")
    p.add_argument("--atol", type=float, default=1e-4, help="absolute tolerance (default: %(default)s)")
    p.add_argument("--rtol", type=float, default=1e-5, help="relative tolerance (default: %(default)s)")
    p.add_argument("--no-timing", action="store_true", help="random-weight mode: skip the timings")
    p.add_argument("--timing-runs", type=int, default=20, help="timed forwards per measurement (default: %(default)s)")
    p.add_argument("--wait-idle", type=float, default=0.0,
                   help="before each measurement wait up to this many seconds for >= 90%% idle CPU (default: 0)")
    p.add_argument("--time-budget", type=float, default=40.0,
                   help="seconds per measurement; fewer runs (at least 5) for slow graphs (default: %(default)s)")
    args = p.parse_args(argv)
    if "all" in args.models:
        args.models = list(MODELS)
    if args.random_weights and not args.full_size:
        p.error("--random-weights needs --full-size (the reduced test models come from tools/make_test_models.py)")
    if not args.random_weights:
        if len(args.models) != 1:
            p.error("checkpoint mode exports one model per call")
        if not args.checkpoint:
            p.error(f"{args.models[0]}: --checkpoint is required (or --random-weights --full-size)")
        if not os.path.isfile(args.checkpoint):
            p.error(f"checkpoint not found: {args.checkpoint}")
    args.depth_size = args.depth_size or [(518, 518)]
    args.encoder_batch = args.encoder_batch or [1]
    return args


def depth_file(hw, count: int) -> str:
    """model.onnx for a single size, model_HxW.onnx otherwise."""
    return "model.onnx" if count == 1 else f"model_{hw[0]}x{hw[1]}.onnx"


def timings(spec, path: str, args) -> dict:
    """PyTorch (upstream formulation) and OpenCV per-forward medians at 1 and 2 threads, in ms."""
    first = timing.torch_median_ms(spec, 2, 1)
    runs = timing.runs_for(first, args.timing_runs, args.time_budget)
    inputs = spec.cases[0]
    result = {"runs": runs}
    for threads in (1, 2):
        for engine in ("pytorch", "opencv"):
            idle = timing.wait_for_idle(args.wait_idle) if args.wait_idle > 0 else timing.idle_fraction(0.2)
            result[f"cpu_idle_before_{engine}_{threads}t"] = round(idle, 3)
            result[f"{engine}_ms_{threads}t"] = (
                timing.torch_median_ms(spec, threads, runs) if engine == "pytorch"
                else cv_check.median_ms(path, inputs, spec.output_names, threads, runs))
    return result


def run_spec(spec, folder: str, reference, args, report: dict, label: str) -> bool:
    """Exports and verifies one graph (and times it in random-weight mode); prints one line."""
    spec.atol, spec.rtol = max(spec.atol, args.atol), args.rtol
    path = os.path.join(folder, spec.file)
    v = graphs.export_and_verify(spec, path, reference)
    entry = {"inputs": dict(spec.inputs), "outputs": dict(spec.outputs), "bytes": os.path.getsize(path),
             "opencv_vs_reference": v.cv_vs_reference, "export_module_vs_reference": v.torch_vs_reference,
             "opencv_vs_export_module": v.cv_vs_torch, "reference_max_abs": v.reference_max,
             "tolerance": v.tolerance, "passed": v.passed}
    print(f"{label}/{spec.file}: max |OpenCV - {'upstream' if not args.random_weights else 'PyTorch'}| = "
          f"{v.cv_vs_reference:.2e} (tolerance {v.tolerance:.2e}; export module vs reference "
          f"{v.torch_vs_reference:.2e}; outputs up to {v.reference_max:.3g}) {'OK' if v.passed else 'FAILED'}",
          flush=True)
    if args.random_weights and not args.no_timing:
        entry["timing"] = timings(spec, path, args)
        t = entry["timing"]
        busy = min(v for k, v in t.items() if k.startswith("cpu_idle")) < 0.9
        print(f"  per forward (median of {t['runs']}): PyTorch {t['pytorch_ms_1t']:.2f} ms (1 thread), "
              f"{t['pytorch_ms_2t']:.2f} ms (2 threads); OpenCV {t['opencv_ms_1t']:.2f} / {t['opencv_ms_2t']:.2f} ms"
              f"{'  [CPU was busy with other work: timings unreliable]' if busy else ''}", flush=True)
    twin = torchscript_io.export_and_verify(spec, os.path.join(folder, torchscript_io.torchscript_file(spec.file)),
                                            reference)
    entry["torchscript"] = twin
    print(f"{label}/{twin['file']}: max |libtorch - {'upstream' if not args.random_weights else 'PyTorch'}| = "
          f"{twin['torchscript_vs_reference']:.2e} (tolerance {twin['tolerance']:.2e}) "
          f"{'OK' if twin['passed'] else 'FAILED'}", flush=True)
    report[spec.file] = entry
    return v.passed and twin["passed"]


def prepare(name: str, args):
    """Modules (weights loaded or randomised), config and per-file references for model ``name``."""
    if args.random_weights:
        torch.manual_seed(SEED)
        parts, cfg = configs.build(name, "full", {"encoder": args.encoder} if name == "depth_anything_v2" else None)
        gen = torch.Generator().manual_seed(SEED + 1)
        for part in parts.values():
            weights.randomize_(part, gen)
        return parts, cfg, {}
    if name in ("gnm", "vint"):
        if name == "gnm":
            up, ycfg, ref = upstream.load_gnm(args.checkpoint, args.visualnav_transformer)
        else:
            up, ycfg, ref = upstream.load_vint(args.checkpoint, args.visualnav_transformer, args.efficientnet_pytorch)
        parts, cfg = configs.build(name, "full", ycfg)
        weights.copy_state_dict(parts["model"], up.state_dict(), UNUSED_UPSTREAM)
        return parts, cfg, {"model": ref}
    if name == "nomad":
        up, ycfg, refs = upstream.load_nomad(args.checkpoint, args.visualnav_transformer, args.diffusion_policy,
                                             args.efficientnet_pytorch)
        parts, cfg = configs.build(name, "full", ycfg)
        state = up.state_dict()
        for part, prefix in (("encoder", "vision_encoder."), ("unet", "noise_pred_net."), ("dist", "dist_pred_net.")):
            sub = {k[len(prefix):]: v for k, v in state.items() if k.startswith(prefix)}
            weights.copy_state_dict(parts[part], sub, UNUSED_UPSTREAM)
        return parts, cfg, refs
    up, ref = upstream.load_depth_anything_v2(args.checkpoint, args.depth_anything_v2, args.encoder)
    parts, cfg = configs.build(name, "full", {"encoder": args.encoder})
    weights.copy_state_dict(parts["model"], up.state_dict())
    return parts, cfg, {"model": ref}


def export_model(name: str, args) -> bool:
    """Exports, verifies (and times) every graph of model ``name``; writes export.json."""
    parts, cfg, refs = prepare(name, args)
    folder = os.path.join(args.out, name)
    os.makedirs(folder, exist_ok=True)
    rng = np.random.RandomState(SEED)
    report, ok = {}, True
    if name in ("gnm", "vint"):
        spec = graphs.nav_spec(parts["model"], cfg, rng)
        if args.random_weights:
            weights.calibrate_batchnorm_(parts["model"], graphs.calibration_batch(spec))
        ok = run_spec(spec, folder, refs.get("model"), args, report, name)
    elif name == "nomad":
        for spec in graphs.nomad_specs(parts, cfg, rng, args.encoder_batch, args.num_samples):
            kind = "encoder" if spec.file.startswith("encoder") else spec.file[:-len(".onnx")]
            ok = run_spec(spec, folder, refs.get(kind), args, report, name) and ok
    else:
        for hw in args.depth_size:
            spec = graphs.dav2_spec(parts["model"], hw, rng, depth_file(hw, len(args.depth_size)))
            ok = run_spec(spec, folder, refs.get("model"), args, report, name) and ok
    keep = {k: v for k, v in cfg.items() if k in configs.FULL[name] or k == "diffusion_step_embed_dim"}
    if name == "nomad":
        keep["num_samples"] = args.num_samples
    doc = {"model": name, "weights": "random" if args.random_weights else os.path.basename(args.checkpoint),
           "config": keep, "graphs": report, "all_passed": ok}
    with open(os.path.join(folder, "export.json"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    return ok


def main(argv=None) -> int:
    """Entry point: 0 = every graph verified, 1 = a verification failed, 2 = setup error."""
    args = parse_args(argv)
    ok = True
    for name in args.models:
        try:
            ok = export_model(name, args) and ok
        except (upstream.SetupError, ValueError) as e:
            print(f"error: {name}: {e}", file=sys.stderr)
            return 2
    if not ok:
        print("error: at least one graph does not match PyTorch within the tolerance", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
