"""Explicit multi-head attention and a pre-norm transformer encoder layer that OpenCV 4.6 imports.

torch 1.13's nn.MultiheadAttention exports its packed in-projection as unflatten/unsqueeze/
transpose/squeeze followed by Gather, which OpenCV 4.6 rejects (docs/models.md §7 row 2), and its fused
fast path cannot be exported under no_grad (row 20). Here q, k and v are Linear layers on slices of
the same packed weight, the scores are a 4-D MatMul, and masking is an additive float bias.
"""

import math

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from .rewrites import LayerNormSafe, Rewritable


def explicit_attention(x, qkv_weight, qkv_bias, out_proj: nn.Linear, num_heads: int, bias=None):
    """Multi-head self-attention on tokens x (B, S, D) with a packed (3D, D) in-projection.

    ``bias`` is an optional additive score bias (B, H, S, S) (large negative = masked key).
    Returns the out-projected attention output (B, S, D).
    """
    batch, seq, dim = (int(s) for s in x.shape)
    head_dim = dim // num_heads
    q = F.linear(x, qkv_weight[:dim], qkv_bias[:dim])
    k = F.linear(x, qkv_weight[dim:2 * dim], qkv_bias[dim:2 * dim])
    v = F.linear(x, qkv_weight[2 * dim:], qkv_bias[2 * dim:])
    q = q.reshape(batch, seq, num_heads, head_dim).permute(0, 2, 1, 3) * (1.0 / math.sqrt(head_dim))
    k = k.reshape(batch, seq, num_heads, head_dim).permute(0, 2, 3, 1)
    v = v.reshape(batch, seq, num_heads, head_dim).permute(0, 2, 1, 3)
    scores = torch.matmul(q, k)
    if bias is not None:
        scores = scores + bias
    weights = torch.softmax(scores, dim=-1)
    out = torch.matmul(weights, v).permute(0, 2, 1, 3).reshape(batch, seq, dim)
    return out_proj(out)


class SafeEncoderLayer(nn.TransformerEncoderLayer, Rewritable):
    """nn.TransformerEncoderLayer (pre-norm, GELU, batch-first) with an export-safe forward.

    Parameter names are those of nn.TransformerEncoderLayer (self_attn.in_proj_weight, linear1,
    norm1, ...), so upstream weights load unchanged. The reference path is torch's own forward.
    """

    def __init__(self, d_model: int, nhead: int, dim_feedforward: int):
        """Creates the layer like upstream: activation gelu, batch_first, norm_first, dropout inactive in eval."""
        super().__init__(d_model=d_model, nhead=nhead, dim_feedforward=dim_feedforward,
                         activation="gelu", batch_first=True, norm_first=True)
        eps = self.norm1.eps
        self.norm1 = LayerNormSafe(d_model, eps=eps)
        self.norm2 = LayerNormSafe(d_model, eps=eps)
        self.nhead = nhead

    def forward(self, src, src_mask=None, src_key_padding_mask=None, attn_bias=None):
        """Runs the layer on (B, S, D) tokens.

        Export path: ``attn_bias`` (B, H, S, S) float or None. Reference path: torch's forward with
        the boolean ``src_key_padding_mask`` (B, S) (True = ignored key).
        """
        if self.reference:
            return super().forward(src, src_mask=src_mask, src_key_padding_mask=src_key_padding_mask)
        attn = self.self_attn
        x = src + explicit_attention(self.norm1(src), attn.in_proj_weight, attn.in_proj_bias,
                                     attn.out_proj, self.nhead, attn_bias)
        return x + self.linear2(F.gelu(self.linear1(self.norm2(x))))


class SafeEncoder(nn.Module):
    """A stack of SafeEncoderLayer with nn.TransformerEncoder's parameter names (``layers.i``)."""

    def __init__(self, num_layers: int, d_model: int, nhead: int, dim_feedforward: int):
        """Creates ``num_layers`` independent layers."""
        super().__init__()
        self.layers = nn.ModuleList(
            [SafeEncoderLayer(d_model, nhead, dim_feedforward) for _ in range(num_layers)])

    def forward(self, x, src_key_padding_mask=None, attn_bias=None):
        """Runs the layers in order; masks as in SafeEncoderLayer.forward."""
        for layer in self.layers:
            x = layer(x, src_key_padding_mask=src_key_padding_mask, attn_bias=attn_bias)
        return x


def sinusoidal_position_table(d_model: int, length: int) -> torch.Tensor:
    """The ViNT/NoMaD positional encoding (1, length, d_model): sin on even, cos on odd channels,
    div = exp(-2i ln(10000) / d_model)."""
    table = torch.zeros(length, d_model)
    pos = torch.arange(0, length, dtype=torch.float).unsqueeze(1)
    div = torch.exp(torch.arange(0, d_model, 2).float() * (-math.log(10000.0) / d_model))
    table[:, 0::2] = torch.sin(pos * div)
    table[:, 1::2] = torch.cos(pos * div)
    return table.unsqueeze(0)


class PositionalEncoding(nn.Module):
    """Adds the fixed sinusoidal table (buffer ``pos_enc``, as upstream) to (B, S, D) tokens."""

    def __init__(self, d_model: int, max_seq_len: int):
        """Registers the (1, max_seq_len, d_model) table."""
        super().__init__()
        self.register_buffer("pos_enc", sinusoidal_position_table(d_model, max_seq_len))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Returns x + table[:, :S], the table repeated over the batch in the graph (OpenCV 4.6 cannot
        broadcast a (1, S, D) constant over a larger batch)."""
        batch, seq = int(x.shape[0]), int(x.shape[1])
        table = np.tile(self.pos_enc[:, :seq, :].detach().numpy(), (batch, 1, 1))
        return x + torch.from_numpy(table)  # from numpy: a constant of the traced graph
