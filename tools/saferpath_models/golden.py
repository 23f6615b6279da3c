"""Golden input/output pairs from real (synthetic) images, computed by PyTorch and checked with OpenCV.

The golden outputs are the upstream formulation (``reference_mode``) of each re-created network,
fed with the C++ preprocessing of the fixture images. Each function also runs the exported graph in
OpenCV on the same inputs and returns the worst difference, the difference in model outputs
between upstream's PIL-bicubic preprocessing and the C++ cv2 INTER_AREA preprocessing, and how much
the outputs move under typical preprocessing mistakes (so a test on these fixtures can catch them).
"""

import os
from typing import Dict, List

import numpy as np
import torch

from . import cv_check, preprocess
from .ddpm import ACTION_MAX, ACTION_MIN, DDPM, waypoints_from_naction
from .rewrites import reference_mode


def to_list(a: np.ndarray):
    """float32 array -> nested lists of Python floats, each the shortest decimal that reads back as
    the same float32."""
    a = np.asarray(a, dtype=np.float32)
    if a.ndim == 0:
        return float(str(a))
    return np.vectorize(float, otypes=[object])(a.astype(str)).tolist()


def reference(module: torch.nn.Module, *inputs: np.ndarray) -> List[np.ndarray]:
    """Upstream-formulation PyTorch outputs of ``module`` as float32 arrays."""
    with torch.no_grad(), reference_mode(module):
        out = module(*[torch.from_numpy(np.asarray(i, dtype=np.float32)) for i in inputs])
    out = out if isinstance(out, (tuple, list)) else (out,)
    return [o.numpy().astype(np.float32) for o in out]


def nav_postprocess(action_raw: np.ndarray) -> np.ndarray:
    """(T, 4) raw head output -> cumsum of columns 0-1, L2-normalised columns 2-3 (as upstream)."""
    out = np.array(action_raw, dtype=np.float64)
    out[:, :2] = np.cumsum(out[:, :2], axis=0)
    if out.shape[1] == 4:
        out[:, 2:] /= np.maximum(np.linalg.norm(out[:, 2:], axis=1, keepdims=True), 1e-12)
    return out.astype(np.float32)


def swap_rb(stack: np.ndarray) -> np.ndarray:
    """(1, 3k, H, W) frame stack with every frame's R and B channels exchanged (a BGR mistake)."""
    _, c, h, w = stack.shape
    return np.ascontiguousarray(stack.reshape(1, c // 3, 3, h, w)[:, :, ::-1].reshape(1, c, h, w))


def reverse_frames(stack: np.ndarray) -> np.ndarray:
    """(1, 3k, H, W) frame stack with the frame order reversed (newest first: an ordering mistake)."""
    _, c, h, w = stack.shape
    return np.ascontiguousarray(stack.reshape(1, c // 3, 3, h, w)[:, ::-1].reshape(1, c, h, w))


def largest_change(a: List[np.ndarray], b: List[np.ndarray]) -> float:
    """max |a_i - b_i| over paired outputs."""
    return max(float(np.abs(x - y).max()) for x, y in zip(a, b))


def nav_golden(model, cfg: Dict, image_dir: str, frames: List[str], goal: str, onnx_path: str) -> Dict:
    """GNM / ViNT: dist, raw action and waypoints for the frame stack and the goal image."""
    size = cfg["image_size"]
    obs = preprocess.stack([preprocess.nav_input(preprocess.read_rgb(os.path.join(image_dir, f)), size)
                            for f in frames])
    goal_img = preprocess.stack([preprocess.nav_input(preprocess.read_rgb(os.path.join(image_dir, goal)), size)])
    dist, action = reference(model, obs, goal_img)
    sensitivity = {"bgr_frames": largest_change([dist, action], reference(model, swap_rb(obs), goal_img)),
                   "reversed_frames": largest_change([dist, action], reference(model, reverse_frames(obs), goal_img)),
                   "bgr_goal": largest_change([dist, action], reference(model, obs, swap_rb(goal_img)))}
    cv_dist, cv_action = cv_check.run(onnx_path, {"obs_img": obs, "goal_img": goal_img}, ["dist", "action"])
    pil_obs = preprocess.stack([preprocess.nav_input_pil(os.path.join(image_dir, f), size) for f in frames])
    pil_goal = preprocess.stack([preprocess.nav_input_pil(os.path.join(image_dir, goal), size)])
    pil_dist, pil_action = reference(model, pil_obs, pil_goal)
    return {
        "outputs": {"dist": to_list(dist.reshape(-1)[0]), "action_raw": to_list(action[0]),
                    "waypoints": to_list(nav_postprocess(action[0]))},
        "opencv_max_abs_diff": max(float(np.abs(cv_dist.reshape(dist.shape) - dist).max()),
                                   float(np.abs(cv_action.reshape(action.shape) - action).max())),
        "pil_vs_inter_area": {"dist": float(np.abs(pil_dist - dist).max()),
                              "action_raw": float(np.abs(pil_action - action).max())},
        "sensitivity": sensitivity,
    }


def nomad_golden(parts, cfg: Dict, image_dir: str, frames: List[str], goal: str, paths: Dict[str, str],
                 num_samples: int, seed: int) -> Dict:
    """NoMaD: encoder outputs for both goal masks, distance, one UNet check and one full DDPM run.

    The DDPM run uses goal mask 0, x_init ~ N(0, 1) and the noises z added at t = 9..1 from a
    numpy RandomState(seed). It is repeated with OpenCV's encoder and UNet to measure how far a
    C++ run may drift.
    """
    size = cfg["image_size"]
    obs = preprocess.stack([preprocess.nav_input(preprocess.read_rgb(os.path.join(image_dir, f)), size)
                            for f in frames])
    goal_img = preprocess.stack([preprocess.nav_input(preprocess.read_rgb(os.path.join(image_dir, goal)), size)])
    enc, unet, dist = parts["encoder"], parts["unet"], parts["dist"]
    cond = {m: reference(enc, obs, goal_img, np.array([m], np.float32))[0] for m in (0.0, 1.0)}
    cv_cond = {m: cv_check.run(paths["encoder"], {"obs_img": obs, "goal_img": goal_img,
                                                  "goal_mask": np.array([m], np.float32)}, ["obsgoal_cond"])[0]
               for m in (0.0, 1.0)}
    d0 = reference(dist, cond[0.0])[0]
    mask0 = np.array([0.0], np.float32)
    sensitivity = {"bgr_frames": largest_change([cond[0.0]], reference(enc, swap_rb(obs), goal_img, mask0)),
                   "reversed_frames": largest_change([cond[0.0]], reference(enc, reverse_frames(obs), goal_img, mask0)),
                   "bgr_goal": largest_change([cond[0.0]], reference(enc, obs, swap_rb(goal_img), mask0)),
                   "goal_mask": largest_change([cond[0.0]], [cond[1.0]])}
    cv_d0 = cv_check.run(paths["dist"], {"obsgoal_cond": cond[0.0]}, ["dist"])[0]

    rng = np.random.RandomState(seed)
    t_len, dim = cfg["len_traj_pred"], cfg["encoding_size"]
    check_sample = rng.standard_normal((num_samples, t_len, 2)).astype(np.float32)
    check_cond = rng.standard_normal((num_samples, dim)).astype(np.float32)
    check_t = cfg["num_diffusion_iters"] - 1
    check_pred = reference(unet, check_sample, np.array([check_t], np.float32), check_cond)[0]
    cv_unet = cv_check.load(paths["unet"])

    def cv_noise(x, t, c):
        return cv_check.forward(cv_unet, {"sample": x, "timestep": np.array([t], np.float32), "global_cond": c},
                                ["noise_pred"])[0].reshape(x.shape)

    cv_check_pred = cv_noise(check_sample, check_t, check_cond)

    sched = DDPM(cfg["num_diffusion_iters"])
    x_init = rng.standard_normal((num_samples, t_len, 2)).astype(np.float32)
    z = rng.standard_normal((sched.steps - 1, num_samples, t_len, 2)).astype(np.float32)
    g = np.repeat(cond[0.0], num_samples, axis=0)
    naction = sched.sample(lambda x, t: reference(unet, x, np.array([t], np.float32), g)[0], x_init, z)
    cv_g = np.repeat(cv_cond[0.0], num_samples, axis=0)
    cv_naction = sched.sample(lambda x, t: cv_noise(x, t, cv_g), x_init, z)

    pil_obs = preprocess.stack([preprocess.nav_input_pil(os.path.join(image_dir, f), size) for f in frames])
    pil_goal = preprocess.stack([preprocess.nav_input_pil(os.path.join(image_dir, goal), size)])
    pil_cond = reference(enc, pil_obs, pil_goal, np.array([0.0], np.float32))[0]
    return {
        "outputs": {
            "obsgoal_cond_mask0": to_list(cond[0.0][0]), "obsgoal_cond_mask1": to_list(cond[1.0][0]),
            "dist_mask0": to_list(d0.reshape(-1)[0]),
            "unet_check": {"sample": to_list(check_sample), "timestep": check_t, "global_cond": to_list(check_cond),
                           "noise_pred": to_list(check_pred)},
            "ddpm": {"goal_mask": 0, "x_init": to_list(x_init), "z": to_list(z),
                     "naction": to_list(naction), "waypoints": to_list(waypoints_from_naction(naction))},
        },
        "opencv_max_abs_diff": {
            "encoder": max(float(np.abs(cv_cond[m].reshape(cond[m].shape) - cond[m]).max()) for m in cond),
            "dist": float(np.abs(cv_d0.reshape(d0.shape) - d0).max()),
            "unet": float(np.abs(cv_check_pred - check_pred).max()),
            "ddpm_naction": float(np.abs(cv_naction - naction).max()),
            "ddpm_waypoints": float(np.abs(waypoints_from_naction(cv_naction) - waypoints_from_naction(naction)).max()),
        },
        "pil_vs_inter_area": {"obsgoal_cond_mask0": float(np.abs(pil_cond - cond[0.0]).max()),
                              "dist_mask0": float(np.abs(reference(dist, pil_cond)[0] - d0).max())},
        "action_stats": {"min": ACTION_MIN.tolist(), "max": ACTION_MAX.tolist()},
        "sensitivity": sensitivity,
    }


def dav2_golden(model, image_dir: str, image: str, input_size: int, onnx_path: str) -> Dict:
    """Depth-Anything-V2: network input size, raw depth and the resized, min-max normalised depth."""
    rgb = preprocess.read_rgb(os.path.join(image_dir, image))
    x = preprocess.dav2_input(rgb, input_size)
    raw = reference(model, x)[0][0]
    cv_raw = cv_check.run(onnx_path, {"image": x}, ["depth"])[0].reshape(raw.shape)
    norm = preprocess.dav2_postprocess(raw, rgb.shape[:2])
    cv_norm = preprocess.dav2_postprocess(cv_raw, rgb.shape[:2])
    return {
        "outputs": {"network_input_hw": list(x.shape[2:]), "depth_raw": to_list(raw),
                    "depth_normalized": to_list(norm)},
        "opencv_max_abs_diff": {"depth_raw": float(np.abs(cv_raw - raw).max()),
                                "depth_normalized": float(np.abs(cv_norm - norm).max())},
        "depth_raw_range": [float(raw.min()), float(raw.max())],
        "sensitivity": {"bgr_image": float(np.abs(reference(model, swap_rb(x))[0][0] - raw).max())},
    }
