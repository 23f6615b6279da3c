"""Hyper-parameters of the full-size networks (upstream configs) and of the "xtiny" test networks.

``build(name, size, overrides)`` returns the re-created module(s) for "gnm", "vint", "nomad" or
"depth_anything_v2" and the dictionary of hyper-parameters the C++ plugins need. Full size follows
visualnav-transformer's train/config/*.yaml and Depth-Anything-V2's ``vits``; ``overrides`` takes
the keys of those yaml files (from a checkout) to replace the defaults.
"""

from typing import Dict, Tuple

import torch.nn as nn

from .depth_anything_v2 import VARIANTS, DepthAnythingV2
from .efficientnet import BlockSpec
from .gnm import GNM
from .nomad import DenseNetwork, NoMaDEncoder
from .unet1d import ConditionalUnet1D
from .vint import ViNT

FULL = {
    "gnm": {"image_size": [85, 64], "context_size": 5, "len_traj_pred": 5, "learn_angle": True,
            "obs_encoding_size": 1024, "goal_encoding_size": 1024},
    "vint": {"image_size": [85, 64], "context_size": 5, "len_traj_pred": 5, "learn_angle": True,
             "obs_encoding_size": 512, "mha_num_attention_heads": 4, "mha_num_attention_layers": 4,
             "mha_ff_dim_factor": 4, "late_fusion": False},
    "nomad": {"image_size": [96, 96], "context_size": 3, "len_traj_pred": 8, "learn_angle": False,
              "encoding_size": 256, "mha_num_attention_heads": 4, "mha_num_attention_layers": 4,
              "mha_ff_dim_factor": 4, "down_dims": [64, 128, 256], "cond_predict_scale": False,
              "num_diffusion_iters": 10, "num_samples": 8},
    "depth_anything_v2": {"encoder": "vits", "input_hw": [518, 518]},
}

# Reduced-width test networks: same operator types and tensor interfaces (docs/models.md "xtiny").
XTINY_EFFNET = {"blocks": (BlockSpec(3, 1, 1, 8, 8, 1), BlockSpec(5, 2, 2, 8, 16, 2)), "stem": 8, "head": 16}
XTINY = {
    "gnm": dict(FULL["gnm"], obs_encoding_size=8, goal_encoding_size=8),
    "vint": dict(FULL["vint"], obs_encoding_size=8, mha_num_attention_heads=2, mha_num_attention_layers=1),
    "nomad": dict(FULL["nomad"], encoding_size=16, mha_num_attention_heads=2, mha_num_attention_layers=1,
                  down_dims=[8, 8, 8]),
    "depth_anything_v2": {"encoder": "xtiny", "input_hw": [56, 70]},
}
XTINY_DAV2 = {"embed_dim": 16, "depth": 4, "num_heads": 2, "layers": (0, 1, 2, 3), "features": 4,
              "out_channels": (4, 8, 8, 16), "img_size": 56, "head_features_2": 4}


def check_supported(name: str, cfg: Dict) -> None:
    """Raises ValueError for configurations the re-creations do not cover."""
    if name == "vint" and cfg.get("late_fusion"):
        raise ValueError("ViNT with late_fusion is not supported by the export re-creation")
    if name == "nomad" and cfg.get("cond_predict_scale"):
        raise ValueError("NoMaD with cond_predict_scale is not supported by the export re-creation")
    if name == "nomad" and cfg.get("vision_encoder", "nomad_vint") != "nomad_vint":
        raise ValueError(f"NoMaD vision encoder {cfg['vision_encoder']!r} is not supported (nomad_vint only)")
    if name == "vint" and cfg.get("obs_encoder", "efficientnet-b0") != "efficientnet-b0":
        raise ValueError(f"ViNT obs_encoder {cfg['obs_encoder']!r} is not supported (efficientnet-b0 only)")
    if name == "depth_anything_v2" and cfg["encoder"] not in VARIANTS and cfg["encoder"] != "xtiny":
        raise ValueError(f"Depth-Anything-V2 encoder {cfg['encoder']!r} is not supported "
                         f"(choose from {sorted(VARIANTS)})")


def construct_navigation(name: str, cfg: Dict, extra: Dict, unet_extra: Dict = None) -> Dict[str, nn.Module]:
    """The modules of navigation model ``name`` ("gnm", "vint", "nomad") from its upstream-style
    hyper-parameters ``cfg`` and constructor extras (widths, stages, EfficientNet blocks; for NoMaD
    ``unet_extra`` of the U-Net). NoMaD also records ``diffusion_step_embed_dim`` in ``cfg``.
    Modules are in training mode."""
    if name == "gnm":
        return {"model": GNM(cfg["context_size"], cfg["len_traj_pred"], cfg["learn_angle"],
                             cfg["obs_encoding_size"], cfg["goal_encoding_size"], **extra)}
    if name == "vint":
        return {"model": ViNT(cfg["context_size"], cfg["len_traj_pred"], cfg["learn_angle"],
                              cfg["obs_encoding_size"], cfg["mha_num_attention_heads"],
                              cfg["mha_num_attention_layers"], cfg["mha_ff_dim_factor"], **extra)}
    if name != "nomad":
        raise ValueError(f"unknown navigation model {name!r}")
    unet_extra = unet_extra or {}
    d = cfg["encoding_size"]
    cfg["diffusion_step_embed_dim"] = unet_extra.get("diffusion_step_embed_dim", 256)
    return {
        "encoder": NoMaDEncoder(cfg["context_size"], d, cfg["mha_num_attention_heads"],
                                cfg["mha_num_attention_layers"], cfg["mha_ff_dim_factor"], **extra),
        "unet": ConditionalUnet1D(input_dim=2, global_cond_dim=d, down_dims=cfg["down_dims"], **unet_extra),
        "dist": DenseNetwork(d),
    }


def build(name: str, size: str, overrides: Dict = None) -> Tuple[Dict[str, nn.Module], Dict]:
    """Builds the modules of model ``name`` at ``size`` ("full" or "xtiny").

    Returns ({part: module}, hyper-parameters). Parts: gnm/vint -> "model"; nomad -> "encoder",
    "unet", "dist"; depth_anything_v2 -> "model". Modules are in eval mode.
    """
    cfg = dict((FULL if size == "full" else XTINY)[name])
    cfg.update(overrides or {})
    check_supported(name, cfg)
    tiny = size == "xtiny"
    if name == "gnm":
        parts = construct_navigation(name, cfg, dict(goal_hidden=8, width_mult=0.25, setting=((1, 16, 1, 1), (2, 24, 2, 2)),
                                                      last_channel=16, head_hidden=(8, 8)) if tiny else {})
    elif name == "vint":
        parts = construct_navigation(name, cfg, dict(XTINY_EFFNET, output_layers=(16, 8, 8, 8)) if tiny else {})
    elif name == "nomad":
        parts = construct_navigation(name, cfg, dict(XTINY_EFFNET, gn_features_per_group=4) if tiny else {},
                                     dict(diffusion_step_embed_dim=8, n_groups=4) if tiny else {})
    else:
        if cfg["encoder"] == "xtiny":
            kwargs = dict(XTINY_DAV2)
        else:
            embed, depth, heads, layers, features, out_channels = VARIANTS[cfg["encoder"]]
            kwargs = dict(embed_dim=embed, depth=depth, num_heads=heads, layers=layers, features=features,
                          out_channels=out_channels)
        parts = {"model": DepthAnythingV2(**kwargs)}
    for m in parts.values():
        m.eval()
    return parts, cfg
