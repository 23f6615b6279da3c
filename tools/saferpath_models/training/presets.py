"""Network sizes for training: "full" (upstream train/config/*.yaml), "cpu" (a narrower, shallower
variant that trains within an hour on two cores) and "tiny" (smoke tests).

The "cpu" EfficientNet is efficientnet-b0 scaled by width 0.35 and depth 0.34 with efficientnet_pytorch's
rounding rules (channels to multiples of 8, repeats rounded up: stem 16, stages 8/8/16/32/40/64/112 x
1/1/1/2/2/2/1 blocks, head 448); every preset keeps the upstream
token scheme, tensor interfaces and parameter names, so the export path and the C++ plugins are
unchanged.
"""

import math
from typing import Dict, Tuple

import torch.nn as nn

from ..configs import FULL, XTINY_EFFNET, construct_navigation
from ..efficientnet import B0_BLOCKS, B0_HEAD, B0_STEM, BlockSpec

PRESETS = ("full", "cpu", "tiny")


def round_filters(filters: int, width: float, divisor: int = 8) -> int:
    """efficientnet_pytorch's channel rounding for a width multiplier."""
    f = filters * width
    new = max(divisor, int(f + divisor / 2) // divisor * divisor)
    if new < 0.9 * f:
        new += divisor
    return int(new)


def scaled_b0(width: float, depth: float) -> Dict:
    """efficientnet-b0 block specs, stem and head scaled by width and depth coefficients."""
    blocks = tuple(BlockSpec(b.kernel, b.stride, b.expand, round_filters(b.in_channels, width),
                             round_filters(b.out_channels, width), int(math.ceil(depth * b.repeats)), b.se_ratio)
                   for b in B0_BLOCKS)
    return {"blocks": blocks, "stem": round_filters(B0_STEM, width), "head": round_filters(B0_HEAD, width)}


CPU_EFFNET = scaled_b0(0.35, 0.34)
TINY_EFFNET = dict(XTINY_EFFNET)

# Hyper-parameter overrides (keys of the upstream yaml) and constructor extras per preset.
CONFIG = {
    "gnm": {"full": {}, "cpu": {"obs_encoding_size": 512, "goal_encoding_size": 512},
            "tiny": {"obs_encoding_size": 16, "goal_encoding_size": 16}},
    "vint": {"full": {}, "cpu": {"obs_encoding_size": 128},
             "tiny": {"obs_encoding_size": 16, "mha_num_attention_heads": 2, "mha_num_attention_layers": 1}},
    "nomad": {"full": {}, "cpu": {"encoding_size": 128, "mha_num_attention_layers": 2, "down_dims": [32, 64, 128]},
              "tiny": {"encoding_size": 16, "mha_num_attention_heads": 2, "mha_num_attention_layers": 1,
                       "down_dims": [8, 8, 8]}},
}
EXTRA = {
    "gnm": {"full": {}, "cpu": {"width_mult": 0.5, "goal_hidden": 512},
            "tiny": {"goal_hidden": 16, "width_mult": 0.25, "setting": ((1, 16, 1, 1), (2, 24, 2, 2)),
                     "last_channel": 16, "head_hidden": (16, 8)}},
    "vint": {"full": {}, "cpu": dict(CPU_EFFNET), "tiny": dict(TINY_EFFNET, output_layers=(16, 8, 8, 8))},
    "nomad": {"full": {}, "cpu": dict(CPU_EFFNET, gn_features_per_group=8),
              "tiny": dict(TINY_EFFNET, gn_features_per_group=4)},
}
UNET_EXTRA = {"full": {}, "cpu": {"diffusion_step_embed_dim": 128}, "tiny": {"diffusion_step_embed_dim": 8, "n_groups": 4}}


def describe_effnet(extra: Dict) -> Dict:
    """JSON-friendly summary of an EfficientNet override (block specs as lists)."""
    out = {k: v for k, v in extra.items() if k not in ("blocks",)}
    if "blocks" in extra:
        out["blocks"] = [[b.kernel, b.stride, b.expand, b.in_channels, b.out_channels, b.repeats, b.se_ratio]
                         for b in extra["blocks"]]
    if "setting" in out:
        out["setting"] = [list(s) for s in out["setting"]]
    if "head_hidden" in out:
        out["head_hidden"] = list(out["head_hidden"])
    if "output_layers" in out:
        out["output_layers"] = list(out["output_layers"])
    return out


def build(name: str, preset: str) -> Tuple[Dict[str, nn.Module], Dict, Dict]:
    """Modules ({"model"} or {"encoder", "unet", "dist"}), upstream-style config, JSON description of the sizes."""
    if name not in CONFIG:
        raise ValueError(f"unknown model {name!r}")
    if preset not in PRESETS:
        raise ValueError(f"unknown preset {preset!r} (choose from {PRESETS})")
    cfg = dict(FULL[name])
    cfg.update(CONFIG[name][preset])
    extra = EXTRA[name][preset]
    sizes = {"preset": preset, "overrides": dict(CONFIG[name][preset]), "constructor_extra": describe_effnet(extra)}
    parts = construct_navigation(name, cfg, extra, UNET_EXTRA[preset] if name == "nomad" else None)
    if name == "nomad":
        sizes["unet_extra"] = dict(UNET_EXTRA[preset])
    sizes["parameters"] = {k: sum(p.numel() for p in m.parameters()) for k, m in parts.items()}
    sizes["parameters_total"] = sum(sizes["parameters"].values())
    return parts, cfg, sizes


def count(parts: Dict[str, nn.Module]) -> int:
    """Total parameter count."""
    return sum(p.numel() for m in parts.values() for p in m.parameters())


