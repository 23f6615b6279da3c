"""Random test weights and copying of upstream state_dicts into the re-creations."""

from typing import Dict, Iterable

import torch
import torch.nn as nn

from .depth_anything_v2 import DepthAnythingV2
from .rewrites import LayerScaleSafe

NORM_TYPES = (nn.BatchNorm2d, nn.GroupNorm, nn.LayerNorm)
LINEAR_TYPES = (nn.Linear, nn.Conv1d, nn.Conv2d, nn.ConvTranspose1d, nn.ConvTranspose2d)


def fan_in(m: nn.Module) -> float:
    """Inputs feeding one output of a Linear, Conv or ConvTranspose layer."""
    w = m.weight
    if isinstance(m, (nn.ConvTranspose1d, nn.ConvTranspose2d)):
        strides = 1
        for s in m.stride:
            strides *= s
        return w.shape[0] * w[0, 0].numel() / strides
    return w[0].numel()


def randomize_(model: nn.Module, generator: torch.Generator) -> None:
    """Gives ``model`` random, pairwise distinct weights that keep the signal alive (in place).

    Linear/conv weights ~ N(0, 1 / fan_in) and biases ~ N(0, 0.1), so deep random stacks do
    not collapse to a constant output; every other parameter gets a small perturbation (so no two
    parameters are bit-identical); random norm statistics and affines, random LayerScales; for
    Depth-Anything-V2 a last conv with bias 0.5 and positive weights so that the final ReLU neither
    zeroes nor flattens the depth map (cf. docs/models.md "Random weights"). BatchNorm statistics are best
    set afterwards from data with ``calibrate_batchnorm_``.
    """
    def normal(t, std):
        return torch.randn(t.shape, generator=generator) * std

    def uniform(t, lo, hi):
        return lo + (hi - lo) * torch.rand(t.shape, generator=generator)

    with torch.no_grad():
        for p in model.parameters():
            p.add_(normal(p, 0.02))
        for m in model.modules():
            if isinstance(m, LINEAR_TYPES):
                m.weight.copy_(normal(m.weight, (1.0 / fan_in(m)) ** 0.5))
                if m.bias is not None:
                    m.bias.copy_(normal(m.bias, 0.1))
            if isinstance(m, nn.MultiheadAttention):
                m.in_proj_weight.copy_(normal(m.in_proj_weight, (1.0 / m.embed_dim) ** 0.5))
                m.in_proj_bias.copy_(normal(m.in_proj_bias, 0.1))
            if isinstance(m, NORM_TYPES) and getattr(m, "weight", None) is not None:
                m.weight.copy_(uniform(m.weight, 0.5, 1.5))
                m.bias.copy_(normal(m.bias, 0.1))
            if isinstance(m, nn.BatchNorm2d):
                m.running_mean.copy_(normal(m.running_mean, 0.1))
                m.running_var.copy_(uniform(m.running_var, 0.5, 1.5))
            if isinstance(m, LayerScaleSafe):
                m.gamma.copy_(uniform(m.gamma, 0.5, 1.5))
        if isinstance(model, DepthAnythingV2):
            last = model.depth_head.scratch.output_conv2[2]
            last.weight.abs_()
            last.bias.fill_(0.5)


def calibrate_batchnorm_(model: nn.Module, inputs) -> None:
    """Sets every BatchNorm's running statistics to those of one forward on ``inputs`` (tensors), so
    that random deep stacks stay normalised in eval mode."""
    bns = [m for m in model.modules() if isinstance(m, nn.BatchNorm2d)]
    if not bns:
        return
    for bn in bns:
        bn.reset_running_stats()
        bn.momentum = None
        bn.train()
    with torch.no_grad():
        model(*inputs)
        for bn in bns:
            bn.eval()
            bn.momentum = 0.01


def copy_state_dict(target: nn.Module, state: Dict[str, torch.Tensor], ignored_prefixes: Iterable[str] = ()):
    """Loads an upstream ``state`` into ``target`` with strict key and shape checks.

    Keys starting with one of ``ignored_prefixes`` (upstream parameters the deployment never uses,
    e.g. EfficientNet ``_fc`` or the template ``sa_layer``) are dropped. Raises ValueError naming
    missing, unexpected or mis-shaped keys. Returns the list of dropped keys.
    """
    ignored_prefixes = tuple(ignored_prefixes)
    dropped = [k for k in state if any(k.startswith(p) or f".{p}" in k for p in ignored_prefixes)]
    kept = {k: v for k, v in state.items() if k not in dropped}
    own = target.state_dict()
    missing = sorted(set(own) - set(kept))
    unexpected = sorted(set(kept) - set(own))
    shapes = sorted(k for k in set(own) & set(kept) if tuple(own[k].shape) != tuple(kept[k].shape))
    problems = []
    if missing:
        problems.append(f"missing in checkpoint: {missing[:8]}{' ...' if len(missing) > 8 else ''}")
    if unexpected:
        problems.append(f"unexpected in checkpoint: {unexpected[:8]}{' ...' if len(unexpected) > 8 else ''}")
    if shapes:
        problems.append("shape mismatch: " + ", ".join(
            f"{k} {tuple(kept[k].shape)} vs {tuple(own[k].shape)}" for k in shapes[:8]))
    if problems:
        raise ValueError("; ".join(problems))
    target.load_state_dict(kept, strict=True)
    return dropped
