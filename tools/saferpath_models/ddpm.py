"""NoMaD's DDPM sampler and action post-processing, written from docs/official-code.md §G.5/§G.6 (float64).

diffusers DDPMScheduler(num_train_timesteps=10, beta_schedule="squaredcos_cap_v2", clip_sample=True,
prediction_type="epsilon", variance_type="fixed_small"), 10 inference steps t = 9..0:
    x0_hat = clip((x_t - sqrt(1 - abar_t) eps) / sqrt(abar_t), -1, 1)
    mu = sqrt(abar_{t-1}) beta_t / (1 - abar_t) x0_hat + sqrt(alpha_t) (1 - abar_{t-1}) / (1 - abar_t) x_t
    x_{t-1} = mu + sigma_t z  (t > 0),  sigma_t^2 = max((1 - abar_{t-1}) / (1 - abar_t) beta_t, 1e-20)
with abar_{-1} = 1.
"""

import math
from typing import Callable, Sequence

import numpy as np

ACTION_MIN = np.array([-2.5, -4.0])
ACTION_MAX = np.array([5.0, 4.0])


def squaredcos_cap_v2_betas(steps: int, max_beta: float = 0.999) -> np.ndarray:
    """beta_i = min(1 - abar((i+1)/T) / abar(i/T), max_beta), abar(t) = cos^2((t + 0.008) / 1.008 * pi / 2)."""
    def abar(t):
        return math.cos((t + 0.008) / 1.008 * math.pi / 2) ** 2

    return np.array([min(1 - abar((i + 1) / steps) / abar(i / steps), max_beta) for i in range(steps)])


class DDPM:
    """The schedule and one reverse step; coefficients in float64."""

    def __init__(self, steps: int = 10):
        """Schedule for ``steps`` training (= inference) timesteps."""
        self.steps = steps
        self.betas = squaredcos_cap_v2_betas(steps)
        self.alphas = 1.0 - self.betas
        self.alphas_cumprod = np.cumprod(self.alphas)

    def coefficients(self, t: int):
        """(beta_t, abar_t, coef_x0, coef_xt, sigma_t) for timestep t."""
        abar_t = self.alphas_cumprod[t]
        abar_prev = self.alphas_cumprod[t - 1] if t > 0 else 1.0
        beta = self.betas[t]
        coef_x0 = math.sqrt(abar_prev) * beta / (1 - abar_t)
        coef_xt = math.sqrt(self.alphas[t]) * (1 - abar_prev) / (1 - abar_t)
        sigma = math.sqrt(max((1 - abar_prev) / (1 - abar_t) * beta, 1e-20)) if t > 0 else 0.0
        return beta, abar_t, coef_x0, coef_xt, sigma

    def step(self, eps: np.ndarray, t: int, x: np.ndarray, z: np.ndarray = None) -> np.ndarray:
        """x_{t-1} from x_t and the predicted noise; ``z`` is the added noise (ignored at t = 0)."""
        _, abar_t, coef_x0, coef_xt, sigma = self.coefficients(t)
        x0 = np.clip((x - math.sqrt(1 - abar_t) * eps) / math.sqrt(abar_t), -1.0, 1.0)
        mean = coef_x0 * x0 + coef_xt * x
        return mean + sigma * z if t > 0 else mean

    def sample(self, noise_fn: Callable[[np.ndarray, int], np.ndarray], x_init: np.ndarray,
               z: Sequence[np.ndarray]) -> np.ndarray:
        """Runs t = steps-1 .. 0 from x_init; z[i] is the noise added at t = steps-1-i (steps-1 arrays)."""
        x = np.asarray(x_init, dtype=np.float64)
        for i, t in enumerate(range(self.steps - 1, -1, -1)):
            eps = np.asarray(noise_fn(x.astype(np.float32), t), dtype=np.float64)
            x = self.step(eps, t, x, z[i] if t > 0 else None)
        return x


def unnormalize_deltas(naction: np.ndarray) -> np.ndarray:
    """(..., 2) normalised per-step deltas in [-1, 1] -> deltas with ACTION_STATS min/max."""
    return (naction + 1.0) / 2.0 * (ACTION_MAX - ACTION_MIN) + ACTION_MIN


def waypoints_from_naction(naction: np.ndarray) -> np.ndarray:
    """(S, T, 2) sampler output -> cumulative waypoints (S, T, 2) in normalised (waypoint-spacing) units."""
    return np.cumsum(unnormalize_deltas(naction), axis=1)
