"""The upstream objectives (train/vint_train/training/train_utils.py), re-implemented.

GNM / ViNT (_compute_losses): dist_loss = MSE(dist_pred, distance); action_loss = masked mean of the
per-sample MSE over (T, P), reduced as mean(l * mask) / (mean(mask) + 1e-2); total = alpha * 1e-2 *
dist_loss + (1 - alpha) * action_loss. Logged metrics: cosine similarity of the (x, y) columns per
waypoint and of the flattened trajectory (and the same for the (cos, sin) columns when learn_angle),
reduced with the same mask.

The action prediction compared with the label is the upstream model output: the raw head with a
cumulative sum over the (dx, dy) columns and L2-normalised (cos, sin) columns (the exported graphs
output the raw head and the C++ side does this post-processing).

NoMaD (train_nomad): diffusion_loss = masked MSE(noise_pred, noise); dist_loss over the samples whose
goal is not masked; loss = alpha * dist_loss + (1 - alpha) * diffusion_loss.
"""

from typing import Dict

import torch
import torch.nn.functional as F


def masked_mean(per_sample: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Upstream action_reduce: mean over non-batch axes, then mean(l * mask) / (mean(mask) + 1e-2)."""
    while per_sample.dim() > 1:
        per_sample = per_sample.mean(dim=-1)
    return (per_sample * mask).mean() / (mask.mean() + 1e-2)


def nav_postprocess(raw: torch.Tensor) -> torch.Tensor:
    """Raw head (B, T, P) -> cumsum of (dx, dy), L2-normalised (cos, sin) (upstream GNM/ViNT forward)."""
    pos = torch.cumsum(raw[:, :, :2], dim=1)
    if raw.shape[-1] == 2:
        return pos
    return torch.cat([pos, F.normalize(raw[:, :, 2:], dim=-1)], dim=-1)


def nav_losses(dist_pred: torch.Tensor, action_pred: torch.Tensor, dist_label: torch.Tensor,
               action_label: torch.Tensor, mask: torch.Tensor, alpha: float, learn_angle: bool) -> Dict[str, torch.Tensor]:
    """GNM/ViNT losses and metrics; ``action_pred`` already post-processed."""
    out = {"dist_loss": F.mse_loss(dist_pred.squeeze(-1), dist_label.float())}
    out["action_loss"] = masked_mean(F.mse_loss(action_pred, action_label, reduction="none"), mask)
    out["action_waypts_cos_sim"] = masked_mean(
        F.cosine_similarity(action_pred[:, :, :2], action_label[:, :, :2], dim=-1), mask)
    out["multi_action_waypts_cos_sim"] = masked_mean(
        F.cosine_similarity(action_pred[:, :, :2].flatten(1), action_label[:, :, :2].flatten(1), dim=-1), mask)
    if learn_angle:
        out["action_orien_cos_sim"] = masked_mean(
            F.cosine_similarity(action_pred[:, :, 2:], action_label[:, :, 2:], dim=-1), mask)
        out["multi_action_orien_cos_sim"] = masked_mean(
            F.cosine_similarity(action_pred[:, :, 2:].flatten(1), action_label[:, :, 2:].flatten(1), dim=-1), mask)
    out["total_loss"] = alpha * 1e-2 * out["dist_loss"] + (1 - alpha) * out["action_loss"]
    return out


def nomad_losses(noise_pred: torch.Tensor, noise: torch.Tensor, dist_pred: torch.Tensor, dist_label: torch.Tensor,
                 action_mask: torch.Tensor, goal_mask: torch.Tensor, alpha: float) -> Dict[str, torch.Tensor]:
    """NoMaD training losses. ``goal_mask`` (B,) float, 1 = goal masked.

    The distance loss is the per-sample squared error averaged over the unmasked samples,
    mean(e * (1 - m)) / (mean(1 - m) + 1e-2). (Upstream writes the same reduction around an
    already-averaged F.mse_loss, so there the mask only rescales the batch mean; see tools/README.md.)
    """
    unmasked = 1.0 - goal_mask
    dist_err = (dist_pred.squeeze(-1) - dist_label.float()) ** 2
    out = {"dist_loss": (dist_err * unmasked).mean() / (unmasked.mean() + 1e-2),
           "diffusion_loss": masked_mean(F.mse_loss(noise_pred, noise, reduction="none"), action_mask)}
    out["total_loss"] = alpha * out["dist_loss"] + (1 - alpha) * out["diffusion_loss"]
    return out


def nomad_sample_metrics(uc_actions: torch.Tensor, gc_actions: torch.Tensor, gc_distance: torch.Tensor,
                         action_label: torch.Tensor, dist_label: torch.Tensor, mask: torch.Tensor) -> Dict[str, torch.Tensor]:
    """Upstream _compute_losses_nomad on sampled trajectories (goal-masked "uc", goal-conditioned "gc")."""
    out = {"gc_dist_loss": F.mse_loss(gc_distance.squeeze(-1), dist_label.float())}
    for tag, act in (("uc", uc_actions), ("gc", gc_actions)):
        out[f"{tag}_action_loss"] = masked_mean(F.mse_loss(act, action_label, reduction="none"), mask)
        out[f"{tag}_action_waypts_cos_sim"] = masked_mean(
            F.cosine_similarity(act[:, :, :2], action_label[:, :, :2], dim=-1), mask)
        out[f"{tag}_multi_action_waypts_cos_sim"] = masked_mean(
            F.cosine_similarity(act[:, :, :2].flatten(1), action_label[:, :, :2].flatten(1), dim=-1), mask)
    return out
