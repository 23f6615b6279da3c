"""Training side of NoMaD's diffusion: forward noising with the squaredcos_cap_v2 schedule (the same
betas as ../ddpm.py, which holds the sampler the C++ plugin mirrors) and the EMA of the weights.

add_noise (diffusers DDPMScheduler.add_noise): x_t = sqrt(abar_t) x_0 + sqrt(1 - abar_t) eps.
EMA (diffusers 0.11 EMAModel, power 0.75 as upstream's train_eval_loop_nomad, inv_gamma 1,
min 0, max 0.9999): decay_k = 0 for k <= 1, else 1 - (1 + (k - 1))^-power clamped, where k counts
the EMA updates made so far; parameters ema = decay ema + (1 - decay) p; buffers copied.
"""

import copy
from typing import Callable, Dict

import numpy as np
import torch
import torch.nn as nn

from ..ddpm import DDPM


class NoiseSchedule:
    """Forward process of the DDPM used for training (num_train_timesteps = num_diffusion_iters)."""

    def __init__(self, steps: int):
        """Schedule with ``steps`` timesteps."""
        self.ddpm = DDPM(steps)
        self.steps = steps
        abar = torch.as_tensor(self.ddpm.alphas_cumprod, dtype=torch.float32)
        self.sqrt_abar = abar.sqrt()
        self.sqrt_one_minus_abar = (1.0 - abar).sqrt()

    def add_noise(self, x0: torch.Tensor, noise: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        """x_t for per-sample timesteps ``t`` (B,) long."""
        shape = (-1,) + (1,) * (x0.dim() - 1)
        a = self.sqrt_abar.to(x0.device)[t].reshape(shape)
        b = self.sqrt_one_minus_abar.to(x0.device)[t].reshape(shape)
        return a * x0 + b * noise

    def sample(self, noise_fn: Callable[[np.ndarray, int], np.ndarray], shape, rng: np.random.RandomState) -> np.ndarray:
        """Reverse process t = steps-1 .. 0 from N(0, I) with seeded noise (the C++ sampler's formulas)."""
        x_init = rng.standard_normal(shape)
        z = rng.standard_normal((self.steps - 1,) + tuple(shape))
        return self.ddpm.sample(noise_fn, x_init, z)


class EMA:
    """Exponential moving average of a module's weights (diffusers 0.11 EMAModel semantics)."""

    def __init__(self, model: nn.Module, power: float = 0.75, inv_gamma: float = 1.0, min_value: float = 0.0,
                 max_value: float = 0.9999):
        """Copies ``model`` as the averaged model (eval mode, no gradients)."""
        self.averaged = copy.deepcopy(model).eval()
        self.averaged.requires_grad_(False)
        self.power, self.inv_gamma, self.min_value, self.max_value = power, inv_gamma, min_value, max_value
        self.updates = 0
        self.decay = 0.0

    def decay_at(self, k: int) -> float:
        """Decay used for update number ``k`` (0-based)."""
        step = max(0, k - 1)
        if step <= 0:
            return 0.0
        value = 1 - (1 + step / self.inv_gamma) ** -self.power
        return max(self.min_value, min(value, self.max_value))

    @torch.no_grad()
    def step(self, model: nn.Module) -> None:
        """One EMA update from ``model``."""
        self.decay = self.decay_at(self.updates)
        ema_params = dict(self.averaged.named_parameters())
        for name, p in model.named_parameters():
            e = ema_params[name]
            if p.requires_grad:
                e.mul_(self.decay).add_(p.detach(), alpha=1 - self.decay)
            else:
                e.copy_(p.detach())
        ema_buffers = dict(self.averaged.named_buffers())
        for name, b in model.named_buffers():
            ema_buffers[name].copy_(b)
        self.updates += 1

    def state_dict(self) -> Dict[str, torch.Tensor]:
        """The averaged weights."""
        return self.averaged.state_dict()
