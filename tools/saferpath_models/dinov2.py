"""DINOv2 ViT backbone of Depth-Anything-V2 (``dinov2.py``, ``dinov2_layers``), width-parameterised.

Patch size 14, pre-norm blocks with LayerScale (init 1.0), LayerNorm eps 1e-6, exact GELU MLP,
intermediate outputs normalised by the final norm with the class token dropped. Export-safe form
(docs/models.md §7 rows 5, 13, 17): the class token is ``tokens[:, :1] * 0 + cls_token`` (no Expand), the
LayerNorms and LayerScales work on 2-D views, and the position embedding is interpolated once, at
export time, for the fixed input size (no bicubic Resize in the graph). Parameter names follow
upstream (cls_token, pos_embed, mask_token, patch_embed.proj, blocks.i.{norm1,attn.qkv,attn.proj,
ls1.gamma,norm2,mlp.fc1,mlp.fc2,ls2.gamma}, norm).
"""

import math
from typing import Sequence

import torch
import torch.nn as nn
import torch.nn.functional as F

from .attention import explicit_attention
from .rewrites import LayerNormSafe, LayerScaleSafe, Rewritable

PATCH = 14


class Attention(nn.Module, Rewritable):
    """DINOv2 attention (packed ``qkv`` Linear with bias, ``proj``)."""

    def __init__(self, dim: int, num_heads: int):
        """Head dim = dim / num_heads."""
        super().__init__()
        self.num_heads = num_heads
        self.qkv = nn.Linear(dim, dim * 3)
        self.proj = nn.Linear(dim, dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, N, C) -> (B, N, C)."""
        if not self.reference:
            return explicit_attention(x, self.qkv.weight, self.qkv.bias, self.proj, self.num_heads)
        b, n, c = x.shape
        qkv = self.qkv(x).reshape(b, n, 3, self.num_heads, c // self.num_heads).permute(2, 0, 3, 1, 4)
        q, k, v = qkv[0] * (c // self.num_heads) ** -0.5, qkv[1], qkv[2]
        attn = (q @ k.transpose(-2, -1)).softmax(dim=-1)
        return self.proj((attn @ v).transpose(1, 2).reshape(b, n, c))


class Mlp(nn.Module):
    """fc1 -> GELU (exact) -> fc2."""

    def __init__(self, dim: int, hidden: int):
        """Hidden width = mlp_ratio * dim upstream."""
        super().__init__()
        self.fc1 = nn.Linear(dim, hidden)
        self.fc2 = nn.Linear(hidden, dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, N, C) -> (B, N, C)."""
        return self.fc2(F.gelu(self.fc1(x)))


class Block(nn.Module):
    """x + ls1(attn(norm1(x))), then + ls2(mlp(norm2(x)))."""

    def __init__(self, dim: int, num_heads: int, mlp_ratio: float = 4.0):
        """LayerNorm eps 1e-6 and LayerScale init 1.0, as Depth-Anything-V2 builds DINOv2."""
        super().__init__()
        self.norm1 = LayerNormSafe(dim, eps=1e-6)
        self.attn = Attention(dim, num_heads)
        self.ls1 = LayerScaleSafe(dim)
        self.norm2 = LayerNormSafe(dim, eps=1e-6)
        self.mlp = Mlp(dim, int(dim * mlp_ratio))
        self.ls2 = LayerScaleSafe(dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, N, C) -> (B, N, C)."""
        x = x + self.ls1(self.attn(self.norm1(x)))
        return x + self.ls2(self.mlp(self.norm2(x)))


class PatchEmbed(nn.Module):
    """Conv patchify (``proj``) and flatten to (B, N, D)."""

    def __init__(self, dim: int):
        """14x14 stride-14 conv."""
        super().__init__()
        self.proj = nn.Conv2d(3, dim, kernel_size=PATCH, stride=PATCH)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) -> (B, H/14 * W/14, D)."""
        x = self.proj(x)
        b, d, gh, gw = (int(s) for s in x.shape)
        return x.reshape(b, d, gh * gw).transpose(1, 2)


class DinoVisionTransformer(nn.Module, Rewritable):
    """The ViT; ``intermediate(x, layers)`` returns the normalised patch tokens of the chosen blocks."""

    def __init__(self, img_size: int = 518, embed_dim: int = 384, depth: int = 12, num_heads: int = 6,
                 mlp_ratio: float = 4.0, interpolate_offset: float = 0.1):
        """Position embedding for an img_size/14 square grid (upstream: 518 -> 37x37)."""
        super().__init__()
        grid = img_size // PATCH
        self.interpolate_offset = interpolate_offset
        self.patch_embed = PatchEmbed(embed_dim)
        self.cls_token = nn.Parameter(torch.zeros(1, 1, embed_dim))
        self.pos_embed = nn.Parameter(torch.zeros(1, grid * grid + 1, embed_dim))
        self.mask_token = nn.Parameter(torch.zeros(1, embed_dim))
        self.blocks = nn.ModuleList([Block(embed_dim, num_heads, mlp_ratio) for _ in range(depth)])
        self.norm = LayerNormSafe(embed_dim, eps=1e-6)
        self.fixed_pos_embed = None

    def interpolated_pos_embed(self, h: int, w: int) -> torch.Tensor:
        """Upstream interpolate_pos_encoding for an (h, w) input: bicubic, scale (h0+0.1, w0+0.1)/sqrt(N)."""
        n = int(self.pos_embed.shape[1]) - 1
        gh, gw = h // PATCH, w // PATCH
        if gh * gw == n and gh == gw:
            return self.pos_embed
        dim = int(self.pos_embed.shape[-1])
        side = int(math.sqrt(n))
        patch = self.pos_embed[:, 1:].float().reshape(1, side, side, dim).permute(0, 3, 1, 2)
        sy = (gh + self.interpolate_offset) / math.sqrt(n)
        sx = (gw + self.interpolate_offset) / math.sqrt(n)
        patch = F.interpolate(patch, scale_factor=(sy, sx), mode="bicubic", antialias=False)
        assert (int(patch.shape[-2]), int(patch.shape[-1])) == (gh, gw)
        patch = patch.permute(0, 2, 3, 1).reshape(1, -1, dim)
        return torch.cat((self.pos_embed[:, :1], patch), dim=1)

    def fix_input_size(self, h: int, w: int) -> None:
        """Precomputes the position embedding for an (h, w) input; export uses it as a constant."""
        with torch.no_grad():
            self.fixed_pos_embed = self.interpolated_pos_embed(h, w).detach().clone()

    def tokens(self, x: torch.Tensor) -> torch.Tensor:
        """Class token + patch tokens + position embedding: (B, 1 + N, D)."""
        h, w = int(x.shape[-2]), int(x.shape[-1])
        p = self.patch_embed(x)
        if self.reference:
            t = torch.cat((self.cls_token.expand(p.shape[0], -1, -1), p), dim=1)
            return t + self.interpolated_pos_embed(h, w)
        if self.fixed_pos_embed is None or int(self.fixed_pos_embed.shape[1]) != int(p.shape[1]) + 1:
            raise RuntimeError(f"call fix_input_size({h}, {w}) before exporting")
        cls = p[:, :1] * 0.0 + self.cls_token
        return torch.cat((cls, p), dim=1) + self.fixed_pos_embed

    def intermediate(self, x: torch.Tensor, layers: Sequence[int]):
        """Normalised patch tokens (B, N, D) after each block index in ``layers``."""
        t = self.tokens(x)
        out = []
        for i, blk in enumerate(self.blocks):
            t = blk(t)
            if i in layers:
                out.append(self.norm(t)[:, 1:])
        return out
