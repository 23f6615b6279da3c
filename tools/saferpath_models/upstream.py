"""Loading the official checkpoints into the upstream modules, from checkouts of their public source.

visualnav-transformer (GNM, ViNT, NoMaD; needs ``efficientnet_pytorch`` for ViNT/NoMaD and
diffusion_policy + ``einops`` for NoMaD) and Depth-Anything-V2. Each loader returns the upstream
module (eval mode), its configuration, and a function giving the upstream outputs in the layout of
the exported graphs (the verification reference). Errors are ``SetupError`` with a message that
says what is missing and how to get it.
"""

import importlib
import os
import sys
from typing import Callable, Dict, List, Tuple

import numpy as np
import torch

from .depth_anything_v2 import VARIANTS


class SetupError(Exception):
    """A missing file, checkout or Python package, or an unusable checkpoint."""


def require_file(path: str, what: str) -> None:
    """Raises SetupError if ``path`` is not a file."""
    if not path or not os.path.isfile(path):
        raise SetupError(f"{what} not found: {path!r}")


def require_checkout(root: str, marker: str, what: str, option: str) -> None:
    """Raises SetupError unless ``root`` is a checkout containing ``marker``."""
    if not root:
        raise SetupError(f"{what} checkout needed: pass {option} DIR")
    if not os.path.isfile(os.path.join(root, marker)):
        raise SetupError(f"{option} {root!r} is not a {what} checkout (no {marker})")


def import_module(name: str, hint: str):
    """Imports ``name`` or raises SetupError with ``hint``."""
    try:
        return importlib.import_module(name)
    except ImportError as e:
        raise SetupError(f"cannot import {name} ({e}); {hint}") from e


def add_path(path: str) -> None:
    """Puts ``path`` first on sys.path (once)."""
    if path and path not in sys.path:
        sys.path.insert(0, path)


def visualnav_config(visualnav: str, model: str) -> Dict:
    """train/config/<model>.yaml of a visualnav-transformer checkout as a dict."""
    import yaml
    path = os.path.join(visualnav, "train", "config", f"{model}.yaml")
    require_file(path, f"{model} training config")
    with open(path) as f:
        return yaml.safe_load(f)


def setup_visualnav(visualnav: str, efficientnet: str, need_efficientnet: bool) -> None:
    """Makes ``vint_train`` (and efficientnet_pytorch) importable."""
    require_checkout(visualnav, "train/vint_train/models/gnm/gnm.py", "visualnav-transformer", "--visualnav-transformer")
    add_path(os.path.join(visualnav, "train"))
    if efficientnet:
        require_checkout(efficientnet, "efficientnet_pytorch/model.py", "EfficientNet-PyTorch", "--efficientnet-pytorch")
        add_path(efficientnet)
    if need_efficientnet:
        import_module("efficientnet_pytorch", "pip install efficientnet_pytorch, or pass --efficientnet-pytorch "
                                              "with a checkout of lukemelas/EfficientNet-PyTorch")


def torch_load(path: str):
    """torch.load on the CPU with a SetupError naming the file on failure."""
    require_file(path, "checkpoint")
    try:
        return torch.load(path, map_location="cpu")
    except Exception as e:  # unpickling errors have many types
        raise SetupError(f"cannot load checkpoint {path}: {e}") from e


def pickled_state_dict(path: str) -> Dict[str, torch.Tensor]:
    """GNM/ViNT checkpoints: a dict whose "model" is a pickled module (maybe DataParallel)."""
    ckpt = torch_load(path)
    if not isinstance(ckpt, dict) or "model" not in ckpt:
        raise SetupError(f"{path}: expected a dict with key 'model' (a GNM/ViNT checkpoint)")
    model = ckpt["model"]
    model = getattr(model, "module", model)
    return model.state_dict()


def load_into(module: torch.nn.Module, state: Dict[str, torch.Tensor], what: str) -> torch.nn.Module:
    """load_state_dict(strict=False) as upstream does, but reports what did not match; eval mode."""
    result = module.load_state_dict(state, strict=False)
    if result.missing_keys:
        raise SetupError(f"{what}: checkpoint lacks {len(result.missing_keys)} parameters, e.g. "
                         f"{result.missing_keys[:5]}")
    if result.unexpected_keys:
        print(f"note: {what}: {len(result.unexpected_keys)} checkpoint entries unused by the upstream model, "
              f"e.g. {result.unexpected_keys[:3]}")
    return module.eval()


def raw_action_hook(model: torch.nn.Module) -> List[torch.Tensor]:
    """Captures (a clone of) the action head output before upstream's in-place cumsum/normalise."""
    captured: List[torch.Tensor] = []
    model.action_predictor.register_forward_hook(lambda m, i, o: captured.append(o.detach().clone()))
    return captured


def nav_reference(model: torch.nn.Module, len_traj: int, params: int) -> Callable:
    """Upstream GNM/ViNT outputs as the graph gives them: (dist, raw action (B, T, P))."""
    captured = raw_action_hook(model)

    def run(spec, case) -> List[np.ndarray]:
        captured.clear()
        with torch.no_grad():
            dist, _ = model(torch.from_numpy(case["obs_img"]), torch.from_numpy(case["goal_img"]))
        action = captured[-1].reshape(-1, len_traj, params)
        return [dist.numpy().astype(np.float32), action.numpy().astype(np.float32)]

    return run


def load_gnm(checkpoint: str, visualnav: str) -> Tuple[torch.nn.Module, Dict, Callable]:
    """Upstream GNM from gnm_large.pth, built from train/config/gnm.yaml as deployment does."""
    setup_visualnav(visualnav, "", False)
    cfg = visualnav_config(visualnav, "gnm")
    gnm = import_module("vint_train.models.gnm.gnm", "check the visualnav-transformer checkout")
    model = gnm.GNM(cfg["context_size"], cfg["len_traj_pred"], cfg["learn_angle"], cfg["obs_encoding_size"],
                    cfg["goal_encoding_size"])
    load_into(model, pickled_state_dict(checkpoint), "GNM")
    return model, cfg, nav_reference(model, cfg["len_traj_pred"], 4 if cfg["learn_angle"] else 2)


def load_vint(checkpoint: str, visualnav: str, efficientnet: str) -> Tuple[torch.nn.Module, Dict, Callable]:
    """Upstream ViNT from vint.pth, built from train/config/vint.yaml as deployment does."""
    setup_visualnav(visualnav, efficientnet, True)
    cfg = visualnav_config(visualnav, "vint")
    vint = import_module("vint_train.models.vint.vint", "check the visualnav-transformer checkout")
    model = vint.ViNT(context_size=cfg["context_size"], len_traj_pred=cfg["len_traj_pred"],
                      learn_angle=cfg["learn_angle"], obs_encoder=cfg["obs_encoder"],
                      obs_encoding_size=cfg["obs_encoding_size"], late_fusion=cfg["late_fusion"],
                      mha_num_attention_heads=cfg["mha_num_attention_heads"],
                      mha_num_attention_layers=cfg["mha_num_attention_layers"],
                      mha_ff_dim_factor=cfg["mha_ff_dim_factor"])
    load_into(model, pickled_state_dict(checkpoint), "ViNT")
    return model, cfg, nav_reference(model, cfg["len_traj_pred"], 4 if cfg["learn_angle"] else 2)


def load_nomad(checkpoint: str, visualnav: str, diffusion_policy: str,
               efficientnet: str) -> Tuple[torch.nn.Module, Dict, Dict[str, Callable]]:
    """Upstream NoMaD (vision encoder with GroupNorm, ConditionalUnet1D, DenseNetwork) from nomad.pth."""
    setup_visualnav(visualnav, efficientnet, True)
    require_checkout(diffusion_policy, "diffusion_policy/model/diffusion/conditional_unet1d.py", "diffusion_policy",
                     "--diffusion-policy")
    add_path(diffusion_policy)
    import_module("einops", "pip install einops (diffusion_policy's ConditionalUnet1D imports it)")
    cfg = visualnav_config(visualnav, "nomad")
    nv = import_module("vint_train.models.nomad.nomad_vint", "check the visualnav-transformer checkout")
    nm = import_module("vint_train.models.nomad.nomad", "check the visualnav-transformer checkout")
    unet = import_module("diffusion_policy.model.diffusion.conditional_unet1d", "check the diffusion_policy checkout")
    encoder = nv.replace_bn_with_gn(nv.NoMaD_ViNT(
        obs_encoding_size=cfg["encoding_size"], context_size=cfg["context_size"],
        mha_num_attention_heads=cfg["mha_num_attention_heads"],
        mha_num_attention_layers=cfg["mha_num_attention_layers"], mha_ff_dim_factor=cfg["mha_ff_dim_factor"]))
    model = nm.NoMaD(vision_encoder=encoder,
                     noise_pred_net=unet.ConditionalUnet1D(input_dim=2, global_cond_dim=cfg["encoding_size"],
                                                           down_dims=cfg["down_dims"],
                                                           cond_predict_scale=cfg["cond_predict_scale"]),
                     dist_pred_net=nm.DenseNetwork(embedding_dim=cfg["encoding_size"]))
    state = torch_load(checkpoint)
    if isinstance(state, dict) and "model" in state and not torch.is_tensor(state["model"]):
        raise SetupError(f"{checkpoint}: expected NoMaD's raw state_dict, found a pickled-module checkpoint")
    load_into(model, state, "NoMaD")

    def t(case, name):
        return torch.from_numpy(case[name])

    def encoder_ref(spec, case):
        with torch.no_grad():
            out = model.vision_encoder(t(case, "obs_img"), t(case, "goal_img"), input_goal_mask=t(case, "goal_mask"))
        return [out.numpy()]

    def unet_ref(spec, case):
        with torch.no_grad():
            out = model.noise_pred_net(sample=t(case, "sample"), timestep=t(case, "timestep"),
                                       global_cond=t(case, "global_cond"))
        return [out.numpy()]

    def dist_ref(spec, case):
        with torch.no_grad():
            return [model.dist_pred_net(t(case, "obsgoal_cond")).numpy()]

    refs = {"encoder": encoder_ref, "unet": unet_ref, "dist": dist_ref}
    return model, cfg, refs


def load_depth_anything_v2(checkpoint: str, checkout: str, encoder: str) -> Tuple[torch.nn.Module, Callable]:
    """Upstream DepthAnythingV2(encoder) with the checkpoint's raw state_dict."""
    require_checkout(checkout, "depth_anything_v2/dpt.py", "Depth-Anything-V2", "--depth-anything-v2")
    if encoder not in VARIANTS:
        raise SetupError(f"encoder {encoder!r} not supported; choose from {sorted(VARIANTS)}")
    add_path(checkout)
    dpt = import_module("depth_anything_v2.dpt", "check the Depth-Anything-V2 checkout")
    _, _, _, _, features, out_channels = VARIANTS[encoder]
    model = dpt.DepthAnythingV2(encoder=encoder, features=features, out_channels=list(out_channels))
    try:
        model.load_state_dict(torch_load(checkpoint), strict=True)
    except RuntimeError as e:
        raise SetupError(f"{checkpoint} does not fit Depth-Anything-V2 {encoder}: {str(e)[:400]}") from e
    model.eval()

    def ref(spec, case):
        with torch.no_grad():
            return [model(torch.from_numpy(case["image"])).numpy()]

    return model, ref
