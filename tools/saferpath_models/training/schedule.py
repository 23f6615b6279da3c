"""Optimiser and learning-rate schedule as upstream's train.py reads train/config/*.yaml.

gnm.yaml: Adam(lr 7e-4, betas (0.9, 0.98)), no scheduler. vint.yaml: AdamW(lr 5e-4), cosine over the
epochs after a 4-epoch warm-up. nomad.yaml: AdamW(lr 1e-4), the same schedule. Here the schedule is
evaluated per step (linear warm-up from 0, then cosine to 0 at the end of the last epoch), and the
warm-up is capped at a fifth of all steps so that short runs still train.
"""

import math

import torch

# train/config/{gnm,vint,nomad}.yaml (+ defaults.yaml): optimiser, schedule, loss weights, label ranges.
UPSTREAM = {
    "gnm": {"optimizer": "adam", "lr": 7e-4, "scheduler": None, "warmup_epochs": 0, "epochs": 30, "batch_size": 400,
            "alpha": 0.5, "distance": {"min_dist_cat": 0, "max_dist_cat": 20},
            "action": {"min_dist_cat": 2, "max_dist_cat": 10}},
    "vint": {"optimizer": "adamw", "lr": 5e-4, "scheduler": "cosine", "warmup_epochs": 4, "epochs": 100,
             "batch_size": 256, "alpha": 0.5, "distance": {"min_dist_cat": 0, "max_dist_cat": 20},
             "action": {"min_dist_cat": 0, "max_dist_cat": 10}},
    "nomad": {"optimizer": "adamw", "lr": 1e-4, "scheduler": "cosine", "warmup_epochs": 4, "epochs": 100,
              "batch_size": 256, "alpha": 1e-4, "goal_mask_prob": 0.5,
              "distance": {"min_dist_cat": 0, "max_dist_cat": 20}, "action": {"min_dist_cat": 3, "max_dist_cat": 20}},
}


def make_optimizer(params, kind: str, lr: float) -> torch.optim.Optimizer:
    """Adam with upstream's betas (0.9, 0.98), or AdamW with torch defaults (as upstream)."""
    if kind == "adam":
        return torch.optim.Adam(params, lr=lr, betas=(0.9, 0.98))
    if kind == "adamw":
        return torch.optim.AdamW(params, lr=lr)
    raise ValueError(f"unknown optimizer {kind!r}")


def lr_factor(step: int, total_steps: int, warmup_steps: int, scheduler) -> float:
    """Multiplier of the base learning rate at ``step`` (0-based)."""
    if warmup_steps > 0 and step < warmup_steps:
        return (step + 1) / warmup_steps
    if scheduler != "cosine":
        return 1.0
    span = max(1, total_steps - warmup_steps)
    progress = min(1.0, (step - warmup_steps) / span)
    return 0.5 * (1.0 + math.cos(math.pi * progress))


def warmup_steps_for(warmup_epochs: float, steps_per_epoch: int, total_steps: int) -> int:
    """Warm-up length in steps, at most total_steps // 5."""
    return int(min(warmup_epochs * steps_per_epoch, total_steps // 5))


# How often (optimiser steps) a budget-fitted schedule re-estimates its length.
REFIT_EVERY = 25


def steps_within_budget(steps_done: int, elapsed_s: float, budget_s: float, use: float = 0.95) -> int:
    """Total steps that fit in ``budget_s`` at the mean time per step so far (``use`` of the time left).

    Never fewer than ``steps_done + 1``: the schedule's end stays ahead of the current step."""
    per_step = max(elapsed_s / max(steps_done, 1), 1e-6)
    left = max(0.0, budget_s - elapsed_s)
    return steps_done + max(1, int(use * left / per_step))
