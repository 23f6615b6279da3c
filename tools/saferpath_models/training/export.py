"""Export of the trained networks through the verified path of tools/export_onnx.py (graphs.export_and_verify).

Each graph is exported at opset 11 and run with cv2.dnn (OpenCV 4.6, as the C++ plugins) on the random
cases of graphs.nav_spec / graphs.nomad_specs plus one real validation sample, and compared with the
trained network's upstream formulation in PyTorch. Files: gnm/vint model.onnx; nomad encoder.onnx
(batch 1), unet.onnx (batch num_samples), dist.onnx; export.json as export_onnx.py writes it, with the
values the C++ plugin parameters must take.
"""

import json
import os
from typing import Dict, Optional

import numpy as np
import torch
import torch.nn as nn

from .. import graphs
from ..configs import FULL
from ..ddpm import ACTION_MAX, ACTION_MIN
from .dataset import normalize_images

SEED = 0


def plugin_parameters(name: str, cfg: Dict, metric_scale: float, num_samples: int) -> Dict:
    """The C++ plugin parameters matching the exported graphs (docs/configuration.md names)."""
    p = {"image_width": int(cfg["image_size"][0]), "image_height": int(cfg["image_size"][1]),
         "context_size": int(cfg["context_size"]), "waypoints": int(cfg["len_traj_pred"]),
         "metric_scale": float(metric_scale)}
    if name == "nomad":
        p.update({"num_samples": int(num_samples), "diffusion_steps": int(cfg["num_diffusion_iters"]),
                  "action_min": ACTION_MIN.tolist(), "action_max": ACTION_MAX.tolist()})
    return p


def real_nav_case(sample) -> Dict[str, np.ndarray]:
    """One (obs, goal) of the dataset, normalised as the C++ side does, batch 1."""
    obs = normalize_images(torch.from_numpy(np.ascontiguousarray(sample[0]))[None]).numpy()
    goal = normalize_images(torch.from_numpy(np.ascontiguousarray(sample[1]))[None]).numpy()
    return {"obs_img": obs.astype(np.float32), "goal_img": goal.astype(np.float32)}


def export_trained(name: str, parts: Dict[str, nn.Module], cfg: Dict, folder: str, metric_scale: float,
                   num_samples: int = 8, atol: float = 1e-4, rtol: float = 1e-5, real_sample=None,
                   extra: Optional[Dict] = None, log=print) -> Dict:
    """Exports and verifies every graph into ``folder``; writes export.json; returns its content."""
    os.makedirs(folder, exist_ok=True)
    for m in parts.values():
        m.eval()
    rng = np.random.RandomState(SEED)
    if name in ("gnm", "vint"):
        specs = [graphs.nav_spec(parts["model"], cfg, rng)]
    else:
        specs = graphs.nomad_specs(parts, cfg, rng, (1,), num_samples)
    if real_sample is not None:
        case = real_nav_case(real_sample)
        for spec in specs:
            if spec.file == "model.onnx":
                spec.cases.append(case)
            elif spec.file == "encoder.onnx":
                spec.cases += [dict(case, goal_mask=np.array([m], np.float32)) for m in (0.0, 1.0)]
    report, ok = {}, True
    for spec in specs:
        spec.atol, spec.rtol = max(spec.atol, atol), rtol
        path = os.path.join(folder, spec.file)
        v = graphs.export_and_verify(spec, path)
        report[spec.file] = {"inputs": dict(spec.inputs), "outputs": dict(spec.outputs), "bytes": os.path.getsize(path),
                             "opencv_vs_reference": v.cv_vs_reference,
                             "export_module_vs_reference": v.torch_vs_reference,
                             "opencv_vs_export_module": v.cv_vs_torch, "reference_max_abs": v.reference_max,
                             "tolerance": v.tolerance, "passed": v.passed}
        log(f"{name}/{spec.file}: max |OpenCV - PyTorch| = {v.cv_vs_reference:.2e} (tolerance {v.tolerance:.2e}; "
            f"outputs up to {v.reference_max:.3g}) {'OK' if v.passed else 'FAILED'}")
        ok = ok and v.passed
    keep = {k: v for k, v in cfg.items() if k in FULL[name] or k == "diffusion_step_embed_dim"}
    if name == "nomad":
        keep["num_samples"] = num_samples
        keep["action_stats"] = {"min": ACTION_MIN.tolist(), "max": ACTION_MAX.tolist()}
    doc = {"model": name, "weights": "trained on the simulator dataset (tools/train_sim.py, best.pt)",
           "config": keep, "metric_scale": metric_scale,
           "plugin_parameters": plugin_parameters(name, cfg, metric_scale, num_samples),
           "graphs": report, "all_passed": ok}
    doc.update(extra or {})
    with open(os.path.join(folder, "export.json"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    return doc
