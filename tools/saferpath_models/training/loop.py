"""Training and validation loops (upstream train_utils.py train / evaluate / train_nomad / evaluate_nomad).

The networks run in their upstream formulation (``reference_mode``: torch's transformer layer with its
dropout, boolean key-padding mask) while training and validating; the export-safe forward is the
same function (checked at export). ``Task`` holds the model-specific parts: a training step
returning the losses, and a validation pass returning averaged metrics and ``val_total`` (the
checkpoint-selection criterion: upstream's total_loss for GNM/ViNT; alpha * gc_dist_loss + (1 - alpha)
* diffusion loss under random goal masking, with the EMA weights, for NoMaD).
"""

import math
import statistics
import time
from typing import Callable, Dict, List, Optional

import numpy as np
import torch
import torch.nn as nn
from torch.utils.data import DataLoader

from ..rewrites import reference_mode
from . import labels, losses
from .dataset import normalize_images
from .diffusion import EMA, NoiseSchedule
from .nomad_module import NoMaDParts


def mean_dicts(rows: List[Dict[str, float]]) -> Dict[str, float]:
    """Key-wise mean of per-batch metric dicts (upstream Logger.average)."""
    keys = rows[0].keys() if rows else []
    return {k: float(np.mean([r[k] for r in rows if k in r])) for k in keys}


def to_floats(d: Dict[str, torch.Tensor]) -> Dict[str, float]:
    """Tensor metrics -> Python floats."""
    return {k: float(v.detach()) for k, v in d.items()}


class NavTask:
    """GNM / ViNT."""

    def __init__(self, model: nn.Module, cfg: Dict, alpha: float, device):
        """``cfg`` needs learn_angle."""
        self.model, self.cfg, self.alpha, self.device = model, cfg, alpha, device

    def modules(self) -> nn.Module:
        """The module whose parameters are trained."""
        return self.model

    def forward(self, obs, goal):
        """Normalised images -> (dist (B,1), post-processed action (B,T,P))."""
        dist, raw = self.model(obs, goal)
        return dist, losses.nav_postprocess(raw)

    def step_losses(self, batch) -> Dict[str, torch.Tensor]:
        """Losses of one training batch."""
        obs, goal, action, distance, _, mask = batch
        dist, pred = self.forward(normalize_images(obs).to(self.device), normalize_images(goal).to(self.device))
        return losses.nav_losses(dist, pred, distance.to(self.device), action.to(self.device), mask.to(self.device),
                                 self.alpha, self.cfg["learn_angle"])

    def after_step(self) -> None:
        """Nothing (no EMA upstream for GNM/ViNT)."""

    @torch.no_grad()
    def validate(self, loader: DataLoader) -> Dict[str, float]:
        """Averaged upstream losses and cosine metrics; val_total = total_loss."""
        self.model.eval()
        rows = [to_floats(self.step_losses(b)) for b in loader]
        self.model.train()
        out = mean_dicts(rows)
        out["val_total"] = out["total_loss"]
        return out

    def eval_state(self) -> Dict[str, torch.Tensor]:
        """Weights to keep for the best checkpoint."""
        return {k: v.detach().clone() for k, v in self.model.state_dict().items()}


class NomadTask:
    """NoMaD: goal masking, diffusion noise prediction, distance head, EMA (power 0.75)."""

    def __init__(self, net: NoMaDParts, cfg: Dict, alpha: float, goal_mask_prob: float, device, seed: int,
                 sample_batches: int = 1):
        """``cfg`` needs num_diffusion_iters and len_traj_pred."""
        self.net, self.cfg, self.alpha, self.device = net, cfg, alpha, device
        self.goal_mask_prob = min(max(goal_mask_prob, 0.0), 1.0)
        self.schedule = NoiseSchedule(int(cfg["num_diffusion_iters"]))
        self.ema = EMA(net)
        self.seed = seed
        self.sample_batches = sample_batches

    def modules(self) -> nn.Module:
        """The trained module (the EMA copy is derived)."""
        return self.net

    def naction(self, action: torch.Tensor) -> torch.Tensor:
        """Cumulative normalised waypoints (B, T, 2) -> per-step deltas mapped to [-1, 1] (ACTION_STATS)."""
        return torch.as_tensor(labels.normalize_deltas(labels.deltas(action.numpy())), dtype=torch.float32)

    def diffusion_terms(self, net: NoMaDParts, obs, goal, goal_mask, naction, generator=None):
        """Conditioning, predicted and true noise for one batch."""
        cond = net.vision_encoder(obs, goal, goal_mask)
        noise = torch.randn(naction.shape, generator=generator).to(self.device)
        t = torch.randint(0, self.schedule.steps, (naction.shape[0],), generator=generator).to(self.device)
        noisy = self.schedule.add_noise(naction.to(self.device), noise, t)
        return cond, net.noise_pred_net(noisy, t.to(torch.float32), cond), noise

    def step_losses(self, batch) -> Dict[str, torch.Tensor]:
        """Losses of one training batch (upstream train_nomad)."""
        obs, goal, action, distance, _, mask = batch
        obs, goal = normalize_images(obs).to(self.device), normalize_images(goal).to(self.device)
        goal_mask = (torch.rand((obs.shape[0],)) < self.goal_mask_prob).to(torch.float32).to(self.device)
        cond, noise_pred, noise = self.diffusion_terms(self.net, obs, goal, goal_mask, self.naction(action))
        dist_pred = self.net.dist_pred_net(cond)
        return losses.nomad_losses(noise_pred, noise, dist_pred, distance.to(self.device), mask.to(self.device),
                                   goal_mask, self.alpha)

    def after_step(self) -> None:
        """EMA update (upstream: after every optimiser step)."""
        self.ema.step(self.net)

    def sample_actions(self, net: NoMaDParts, cond: torch.Tensor, horizon: int, rng) -> torch.Tensor:
        """One DDPM sample per row of ``cond`` -> cumulative waypoints (B, T, 2) in normalised units."""
        def noise_fn(x, t):
            out = net.noise_pred_net(torch.from_numpy(x).to(self.device), torch.tensor([float(t)]).to(self.device),
                                     cond)
            return out.cpu().numpy()

        nact = self.schedule.sample(noise_fn, (int(cond.shape[0]), horizon, 2), rng)
        return torch.as_tensor(np.cumsum(labels.unnormalize_deltas(nact), axis=1), dtype=torch.float32)

    @torch.no_grad()
    def validate(self, loader: DataLoader) -> Dict[str, float]:
        """Upstream evaluate_nomad with the EMA weights: diffusion MSE under random / no / full goal masking,
        the goal-conditioned distance loss, and on the first ``sample_batches`` batches the sampled-trajectory
        metrics of _compute_losses_nomad. Seeded: every pass draws the same noise."""
        with reference_mode(self.ema.averaged):
            return self._validate(self.ema.averaged, loader)

    def _validate(self, net: NoMaDParts, loader: DataLoader) -> Dict[str, float]:
        """validate() on ``net``."""
        gen = torch.Generator().manual_seed(self.seed + 7)
        rng = np.random.RandomState(self.seed + 11)
        rows = []
        for i, (obs, goal, action, distance, _, mask) in enumerate(loader):
            obs, goal = normalize_images(obs).to(self.device), normalize_images(goal).to(self.device)
            b = obs.shape[0]
            cond_goal = net.vision_encoder(obs, goal, torch.zeros(b).to(self.device))
            cond_masked = net.vision_encoder(obs, goal, torch.ones(b).to(self.device))
            rand = (torch.rand((b,), generator=gen) < self.goal_mask_prob).to(self.device)
            cond_rand = torch.where(rand[:, None], cond_masked, cond_goal)
            naction = self.naction(action).to(self.device)
            noise = torch.randn(naction.shape, generator=gen).to(self.device)
            t = torch.randint(0, self.schedule.steps, (b,), generator=gen).to(self.device)
            noisy = self.schedule.add_noise(naction, noise, t)
            row = {}
            for tag, cond in (("random_mask", cond_rand), ("no_mask", cond_goal), ("goal_mask", cond_masked)):
                pred = net.noise_pred_net(noisy, t.to(torch.float32), cond)
                row[f"diffusion_loss_{tag}"] = float(torch.mean((pred - noise) ** 2))
            dist = net.dist_pred_net(cond_goal).squeeze(-1)
            row["gc_dist_loss"] = float(torch.mean((dist - distance.to(self.device).float()) ** 2))
            if i < self.sample_batches:
                horizon = int(self.cfg["len_traj_pred"])
                uc = self.sample_actions(net, cond_masked, horizon, rng)
                gc = self.sample_actions(net, cond_goal, horizon, rng)
                row.update(to_floats(losses.nomad_sample_metrics(uc, gc, dist[:, None].cpu(), action, distance,
                                                                 mask)))
            rows.append(row)
        out = mean_dicts(rows)
        out["val_total"] = self.alpha * out["gc_dist_loss"] + (1 - self.alpha) * out["diffusion_loss_random_mask"]
        return out

    def eval_state(self) -> Dict[str, torch.Tensor]:
        """The EMA weights (what upstream evaluates and deploys)."""
        return {k: v.detach().clone() for k, v in self.ema.state_dict().items()}


class Budget:
    """Stops on an epoch count, a total step count or a wall-clock budget."""

    def __init__(self, max_minutes: Optional[float], max_steps: Optional[int]):
        """None = no limit."""
        self.start = time.monotonic()
        self.max_s = None if max_minutes is None else max_minutes * 60.0
        self.max_steps = max_steps

    def elapsed(self) -> float:
        """Seconds since the start."""
        return time.monotonic() - self.start

    def exhausted(self, steps: int) -> Optional[str]:
        """The reason to stop, or None."""
        if self.max_steps is not None and steps >= self.max_steps:
            return "max_steps"
        if self.max_s is not None and self.elapsed() >= self.max_s:
            return "max_minutes"
        return None


def train(task, train_set, train_loader_fn: Callable[[int], DataLoader], val_loader: DataLoader,
          optimizer: torch.optim.Optimizer, lr_at: Callable[[int], float], epochs: int, budget: Budget,
          steps_per_epoch: Optional[int], log: Callable[[str], None], log_every: int = 20) -> Dict:
    """Runs epochs of training with a validation after each; keeps the best validation state.

    Returns {"epochs": [...], "best": {...}, "best_state": state dict, "stopped_by", "steps", "step_times"}.
    """
    model = task.modules()
    model.train()
    history, step_times, step_losses = [], [], []
    best = {"val_total": math.inf, "epoch": None, "step": None}
    best_state = None
    steps, stopped = 0, "epochs"
    base_lrs = [g["lr"] for g in optimizer.param_groups]
    with reference_mode(model):
        for epoch in range(epochs):
            train_set.set_epoch(epoch)
            rows = []
            for i, batch in enumerate(train_loader_fn(epoch)):
                if steps_per_epoch is not None and i >= steps_per_epoch:
                    break
                reason = budget.exhausted(steps)
                if reason:
                    stopped = reason
                    break
                factor = lr_at(steps)
                for g, lr in zip(optimizer.param_groups, base_lrs):
                    g["lr"] = lr * factor
                t0 = time.perf_counter()
                out = task.step_losses(batch)
                optimizer.zero_grad(set_to_none=True)
                out["total_loss"].backward()
                optimizer.step()
                task.after_step()
                step_times.append(time.perf_counter() - t0)
                row = to_floats(out)
                if not all(math.isfinite(v) for v in row.values()):
                    raise FloatingPointError(f"epoch {epoch} step {i}: non-finite loss {row}")
                rows.append(row)
                step_losses.append(row["total_loss"])
                steps += 1
                if log_every and steps % log_every == 0:
                    log(f"epoch {epoch} step {steps}: total {row['total_loss']:.4g} "
                        f"({step_times[-1]:.2f} s/step, lr {optimizer.param_groups[0]['lr']:.3g}, "
                        f"{budget.elapsed() / 60:.1f} min)")
            if not rows:
                break
            with torch.no_grad():
                val = task.validate(val_loader)
            entry = {"epoch": epoch, "steps": steps, "lr": optimizer.param_groups[0]["lr"],
                     "elapsed_s": round(budget.elapsed(), 2), "train": mean_dicts(rows), "val": val}
            history.append(entry)
            log(f"epoch {epoch}: train total {entry['train']['total_loss']:.4g}, val total {val['val_total']:.4g} "
                f"({steps} steps, {budget.elapsed() / 60:.1f} min)")
            if val["val_total"] < best["val_total"]:
                best = {"val_total": val["val_total"], "epoch": epoch, "step": steps, "val": val}
                best_state = task.eval_state()
            if stopped != "epochs":
                break
    return {"epochs": history, "best": best, "best_state": best_state, "stopped_by": stopped, "steps": steps,
            "step_times": step_times, "step_losses": step_losses,
            "step_time_median_s": statistics.median(step_times) if step_times else None}
