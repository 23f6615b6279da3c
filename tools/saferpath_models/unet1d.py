"""NoMaD's noise-prediction network: diffusion_policy's ConditionalUnet1D (FiLM bias only).

Upstream parameter names (diffusion_step_encoder.1/.3, down_modules.i.j, mid_modules.i,
up_modules.i.j, final_conv.0/.1, blocks.k.block.0/.1, cond_encoder.1, residual_conv, conv).
Export-safe form (docs/models.md §7 rows 11, 14, 16): the timestep (1,) is broadcast to the batch and
multiplied by the frequencies as MatMuls against constants; the FiLM bias is broadcast over time as
``embed (B,C,1) @ ones (1,T)``; ConvTranspose1d runs as conv_transpose2d on a (B,C,1,T) view.
"""

import math
from typing import Sequence

import torch
import torch.nn as nn
import torch.nn.functional as F

from .rewrites import Rewritable


class SinusoidalPosEmb(nn.Module, Rewritable):
    """Diffusion-step embedding: [sin(t f), cos(t f)], f_i = exp(-i ln(10000) / (dim/2 - 1))."""

    def __init__(self, dim: int):
        """``dim`` = number of output channels (half sin, half cos)."""
        super().__init__()
        half = dim // 2
        freqs = torch.exp(torch.arange(half) * -(math.log(10000) / (half - 1)))
        self.register_buffer("freqs_row", freqs.reshape(1, half), persistent=False)

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        """Export path: t (B, 1); reference path: t (B,). Returns (B, dim)."""
        if self.reference:
            emb = t[:, None] * self.freqs_row[0][None, :]
        else:
            emb = torch.matmul(t, self.freqs_row)
        return torch.cat((emb.sin(), emb.cos()), dim=-1)


class Conv1dBlock(nn.Module):
    """Conv1d -> GroupNorm -> Mish (``block.0``, ``block.1``)."""

    def __init__(self, inp: int, out: int, kernel_size: int, n_groups: int = 8):
        """Same padding for odd kernels."""
        super().__init__()
        self.block = nn.Sequential(nn.Conv1d(inp, out, kernel_size, padding=kernel_size // 2),
                                   nn.GroupNorm(n_groups, out), nn.Mish())

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, inp, T) -> (B, out, T)."""
        return self.block(x)


class ConditionalResidualBlock1D(nn.Module, Rewritable):
    """Two Conv1dBlocks with a FiLM bias from the conditioning vector in between, plus a residual."""

    def __init__(self, inp: int, out: int, cond_dim: int, kernel_size: int, n_groups: int):
        """1x1 residual conv when the channel count changes."""
        super().__init__()
        self.blocks = nn.ModuleList([Conv1dBlock(inp, out, kernel_size, n_groups),
                                     Conv1dBlock(out, out, kernel_size, n_groups)])
        self.cond_encoder = nn.Sequential(nn.Mish(), nn.Linear(cond_dim, out))
        self.residual_conv = nn.Conv1d(inp, out, 1) if inp != out else nn.Identity()

    def forward(self, x: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        """x (B, inp, T), cond (B, cond_dim) -> (B, out, T)."""
        out = self.blocks[0](x)
        embed = self.cond_encoder(cond)
        batch, channels, horizon = (int(s) for s in out.shape)
        if self.reference:
            out = out + embed.unsqueeze(-1)
        else:
            ones = torch.ones(1, horizon, dtype=out.dtype)
            out = out + torch.matmul(embed.reshape(batch, channels, 1), ones)
        return self.blocks[1](out) + self.residual_conv(x)


class Downsample1d(nn.Module):
    """Conv1d(dim, dim, 3, stride 2, padding 1) (``conv``)."""

    def __init__(self, dim: int):
        """Halves the horizon."""
        super().__init__()
        self.conv = nn.Conv1d(dim, dim, 3, 2, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, C, T) -> (B, C, T/2)."""
        return self.conv(x)


class Upsample1d(nn.Module, Rewritable):
    """ConvTranspose1d(dim, dim, 4, stride 2, padding 1) (``conv``); exported as a 2-D transposed conv."""

    def __init__(self, dim: int):
        """Doubles the horizon."""
        super().__init__()
        self.conv = nn.ConvTranspose1d(dim, dim, 4, 2, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, C, T) -> (B, C, 2T)."""
        if self.reference:
            return self.conv(x)
        batch, channels, horizon = (int(s) for s in x.shape)
        y = F.conv_transpose2d(x.reshape(batch, channels, 1, horizon), self.conv.weight.unsqueeze(2),
                               self.conv.bias, stride=(1, 2), padding=(0, 1))
        return y.reshape(batch, int(y.shape[1]), int(y.shape[3]))


class ConditionalUnet1D(nn.Module, Rewritable):
    """forward(sample (B,T,input_dim), timestep (1,) or (B,) float, global_cond (B,G)) -> noise_pred (B,T,input_dim).

    The exported graph takes one timestep (1,) for the whole batch; training passes one per sample.
    """

    def __init__(self, input_dim: int = 2, global_cond_dim: int = 256, diffusion_step_embed_dim: int = 256,
                 down_dims: Sequence[int] = (64, 128, 256), kernel_size: int = 3, n_groups: int = 8,
                 final_n_groups: int = 8):
        """As upstream with cond_predict_scale False; final_conv's GroupNorm keeps upstream's default 8 groups."""
        super().__init__()
        dims = [input_dim] + list(down_dims)
        dsed = diffusion_step_embed_dim
        cond_dim = dsed + global_cond_dim
        self.diffusion_step_encoder = nn.Sequential(SinusoidalPosEmb(dsed), nn.Linear(dsed, dsed * 4), nn.Mish(),
                                                    nn.Linear(dsed * 4, dsed))
        in_out = list(zip(dims[:-1], dims[1:]))

        def block(a, b):
            return ConditionalResidualBlock1D(a, b, cond_dim, kernel_size, n_groups)

        mid = dims[-1]
        self.mid_modules = nn.ModuleList([block(mid, mid), block(mid, mid)])
        self.down_modules = nn.ModuleList([
            nn.ModuleList([block(a, b), block(b, b), Downsample1d(b) if i < len(in_out) - 1 else nn.Identity()])
            for i, (a, b) in enumerate(in_out)])
        self.up_modules = nn.ModuleList([
            nn.ModuleList([block(b * 2, a), block(a, a), Upsample1d(a)]) for a, b in reversed(in_out[1:])])
        self.final_conv = nn.Sequential(Conv1dBlock(down_dims[0], down_dims[0], kernel_size, final_n_groups),
                                        nn.Conv1d(down_dims[0], input_dim, 1))

    def step_features(self, timestep: torch.Tensor, batch: int) -> torch.Tensor:
        """Diffusion-step embedding: one timestep (1,) broadcast to the batch (the exported form), or
        one timestep per sample (B,) (training) -> (B, dsed)."""
        per_sample = int(timestep.numel()) == batch and batch > 1
        if self.reference:
            t = timestep.reshape(-1).to(torch.float32)
            t = t if per_sample else t.expand(batch)
        elif per_sample:
            t = timestep.reshape(batch, 1).to(torch.float32)
        else:
            t = torch.matmul(timestep.reshape(1, 1), torch.ones(1, batch)).reshape(batch, 1)
        return self.diffusion_step_encoder(t)

    def forward(self, sample: torch.Tensor, timestep: torch.Tensor, global_cond: torch.Tensor) -> torch.Tensor:
        """Predicts the noise of ``sample`` at diffusion step ``timestep`` under ``global_cond``."""
        batch, horizon, channels = (int(v) for v in sample.shape)
        cond = torch.cat([self.step_features(timestep, batch), global_cond], dim=-1)
        # An explicit Reshape first: the graph then also accepts the sample as a 2-D (B, T*C) blob,
        # which is how OpenCV's Python binding has to pass it (it reads a 3-D array's last axis as channels).
        x = sample.reshape(batch, horizon, channels).transpose(1, 2)
        skips = []
        for res1, res2, down in self.down_modules:
            x = res2(res1(x, cond), cond)
            skips.append(x)
            x = down(x)
        for module in self.mid_modules:
            x = module(x, cond)
        for res1, res2, up in self.up_modules:
            x = torch.cat((x, skips.pop()), dim=1)
            x = up(res2(res1(x, cond), cond))
        return self.final_conv(x).transpose(1, 2)
