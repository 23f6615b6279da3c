"""The exported graphs: tensor interfaces, random test inputs, export and verification.

Interfaces (float32, NCHW, fixed shapes; the contract of tests/fixtures/models/README.md):
gnm / vint ``model.onnx``: obs_img [B,3(context+1),H,W], goal_img [B,3,H,W] -> dist [B,1], action [B,T,P]
(raw head output). nomad ``encoder.onnx``: obs_img, goal_img, goal_mask [B] -> obsgoal_cond [B,D];
``unet.onnx``: sample [S,T,2], timestep [1], global_cond [S,D] -> noise_pred [S,T,2]; ``dist.onnx``:
obsgoal_cond [1,D] -> dist [1,1]. depth_anything_v2 ``model.onnx``: image [1,3,h,w] -> depth [1,h,w].
"""

from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
import torch
import torch.nn as nn

from . import cv_check, onnx_io
from .rewrites import reference_mode

Case = Dict[str, np.ndarray]


@dataclass
class GraphSpec:
    """One ONNX graph: file name, module, named inputs/outputs with shapes, test cases, tolerance."""

    file: str
    module: nn.Module
    inputs: List[Tuple[str, Tuple[int, ...]]]
    outputs: List[Tuple[str, Tuple[int, ...]]]
    cases: List[Case] = field(default_factory=list)
    atol: float = 1e-4
    rtol: float = 1e-5

    @property
    def input_names(self) -> List[str]:
        """Input tensor names in call order."""
        return [n for n, _ in self.inputs]

    @property
    def output_names(self) -> List[str]:
        """Output tensor names in return order."""
        return [n for n, _ in self.outputs]


def random_image_batch(rng: np.random.RandomState, shape) -> np.ndarray:
    """Standard-normal float32 tensor (ImageNet-normalised images are roughly N(0, 1))."""
    return rng.standard_normal(shape).astype(np.float32)


def nav_spec(model: nn.Module, cfg: Dict, rng: np.random.RandomState, batch: int = 1) -> GraphSpec:
    """GNM / ViNT graph with two random cases."""
    w, h = cfg["image_size"]
    obs = (batch, 3 * (cfg["context_size"] + 1), h, w)
    goal = (batch, 3, h, w)
    params = 4 if cfg["learn_angle"] else 2
    cases = [{"obs_img": random_image_batch(rng, obs), "goal_img": random_image_batch(rng, goal)} for _ in range(2)]
    return GraphSpec("model.onnx", model, [("obs_img", obs), ("goal_img", goal)],
                     [("dist", (batch, 1)), ("action", (batch, cfg["len_traj_pred"], params))], cases)


def encoder_file(batch: int) -> str:
    """encoder.onnx for batch 1, encoder_b{N}.onnx otherwise."""
    return "encoder.onnx" if batch == 1 else f"encoder_b{batch}.onnx"


def nomad_specs(parts: Dict[str, nn.Module], cfg: Dict, rng: np.random.RandomState, encoder_batches=(1,),
                num_samples: int = 8, unet_atol: float = 1e-4) -> List[GraphSpec]:
    """NoMaD encoder(s) (cases: goal_mask 0 and 1), UNet (cases: timestep 9 and 0) and distance head."""
    w, h = cfg["image_size"]
    d, t = cfg["encoding_size"], cfg["len_traj_pred"]
    specs = []
    for b in encoder_batches:
        obs, goal = (b, 3 * (cfg["context_size"] + 1), h, w), (b, 3, h, w)
        cases = [{"obs_img": random_image_batch(rng, obs), "goal_img": random_image_batch(rng, goal),
                  "goal_mask": np.full((b,), m, np.float32)} for m in (0.0, 1.0)]
        specs.append(GraphSpec(encoder_file(b), parts["encoder"], [("obs_img", obs), ("goal_img", goal),
                                                                   ("goal_mask", (b,))],
                               [("obsgoal_cond", (b, d))], cases))
    s = num_samples
    last_step = cfg["num_diffusion_iters"] - 1
    cases = [{"sample": rng.standard_normal((s, t, 2)).astype(np.float32),
              "timestep": np.array([k], np.float32),
              "global_cond": rng.standard_normal((s, d)).astype(np.float32)} for k in (last_step, 0)]
    specs.append(GraphSpec("unet.onnx", parts["unet"], [("sample", (s, t, 2)), ("timestep", (1,)),
                                                        ("global_cond", (s, d))],
                           [("noise_pred", (s, t, 2))], cases, atol=unet_atol))
    cases = [{"obsgoal_cond": rng.standard_normal((1, d)).astype(np.float32)} for _ in range(2)]
    specs.append(GraphSpec("dist.onnx", parts["dist"], [("obsgoal_cond", (1, d))], [("dist", (1, 1))], cases))
    return specs


def dav2_spec(model: nn.Module, hw: Sequence[int], rng: np.random.RandomState, file: str = "model.onnx") -> GraphSpec:
    """Depth-Anything-V2 graph for a fixed (h, w); fixes the model's input size."""
    h, w = int(hw[0]), int(hw[1])
    model.fix_input_size(h, w)
    cases = [{"image": random_image_batch(rng, (1, 3, h, w))}]
    return GraphSpec(file, model, [("image", (1, 3, h, w))], [("depth", (1, h, w))], cases)


def example_tensors(spec: GraphSpec) -> List[torch.Tensor]:
    """The first test case as tensors, in input order."""
    return [torch.from_numpy(spec.cases[0][n]) for n in spec.input_names]


def calibration_batch(spec: GraphSpec, count: int = 8, seed: int = 0) -> List[torch.Tensor]:
    """``count`` random N(0, 1) samples per input, batched (for BatchNorm calibration of random weights)."""
    rng = np.random.RandomState(seed)
    return [torch.from_numpy(random_image_batch(rng, (count,) + tuple(shape[1:]))) for _, shape in spec.inputs]


def torch_forward(module: nn.Module, spec: GraphSpec, case: Case) -> List[np.ndarray]:
    """Runs ``module`` on a case (no grad) and returns its outputs as float32 arrays."""
    with torch.no_grad():
        out = module(*[torch.from_numpy(case[n]) for n in spec.input_names])
    out = out if isinstance(out, (tuple, list)) else (out,)
    return [o.detach().numpy().astype(np.float32) for o in out]


def reference_forward(spec: GraphSpec, case: Case) -> List[np.ndarray]:
    """The module's upstream formulation (every rewrite switched off)."""
    with reference_mode(spec.module):
        return torch_forward(spec.module, spec, case)


def max_abs(a: np.ndarray, b: np.ndarray) -> float:
    """max |a - b| after reshaping a to b's shape."""
    return float(np.max(np.abs(np.asarray(a).reshape(b.shape) - b)))


@dataclass
class Verification:
    """Worst differences over all cases and outputs of one graph."""

    cv_vs_torch: float
    torch_vs_reference: float
    cv_vs_reference: float
    reference_max: float
    tolerance: float
    cv_shapes: List[Tuple[int, ...]]

    @property
    def passed(self) -> bool:
        """True when OpenCV matches the reference within the tolerance."""
        return self.cv_vs_reference <= self.tolerance


def export_and_verify(spec: GraphSpec, path: str,
                      reference: Optional[Callable[[GraphSpec, Case], List[np.ndarray]]] = None) -> Verification:
    """Exports ``spec`` to ``path``, then compares OpenCV, the export module and the reference on every case.

    ``reference`` defaults to reference_forward. The tolerance is atol + rtol * max |reference|.
    """
    onnx_io.export(spec.module, example_tensors(spec), spec.input_names, spec.output_names, path)
    reference = reference or reference_forward
    net = cv_check.load(path)
    worst = [0.0, 0.0, 0.0, 0.0]
    shapes = []
    for case in spec.cases:
        ours = torch_forward(spec.module, spec, case)
        ref = reference(spec, case)
        cv = cv_check.forward(net, case, spec.output_names)
        shapes = [tuple(c.shape) for c in cv]
        for o, r, c in zip(ours, ref, cv):
            worst = [max(worst[0], max_abs(c, o)), max(worst[1], max_abs(o, r)), max(worst[2], max_abs(c, r)),
                     max(worst[3], float(np.max(np.abs(r))))]
    return Verification(worst[0], worst[1], worst[2], worst[3], spec.atol + spec.rtol * worst[3], shapes)
