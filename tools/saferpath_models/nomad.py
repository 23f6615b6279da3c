"""NoMaD's vision encoder (``nomad_vint.py``) and distance head (``nomad.py`` DenseNetwork).

The encoder is ViNT's token scheme with GroupNorm EfficientNets and a goal mask (1 = goal token
ignored, 0 = goal used), followed by a masked average over the tokens. Export-safe form
(docs/models.md §7 rows 3, 4, 14): the mask is a float input (B,); the attention bias is
``MatMul(mask (B,1), const (1, H*S*S))`` reshaped to (B, H, S, S) with -1e9 on the goal key; the
pooling weights (divided by S) are ``mask @ const + const`` and the pooling is a (B,1,S) x (B,S,D)
MatMul (OpenCV 4.6 drops a scalar Mul that follows that MatMul, so the 1/S is in the weights). The
reference path is upstream's boolean key-padding mask and index_select of the pooling table.
"""

from typing import Sequence

import torch
import torch.nn as nn

from .attention import PositionalEncoding, SafeEncoder
from .efficientnet import B0_BLOCKS, B0_HEAD, B0_STEM, BlockSpec, EfficientNetEncoder
from .rewrites import Rewritable
from .vint import compressor, frame_tokens

MASKED_SCORE = -1e9


class NoMaDEncoder(nn.Module, Rewritable):
    """NoMaD_ViNT: forward(obs_img, goal_img, goal_mask (B,) float) -> obsgoal_cond (B, D)."""

    def __init__(self, context_size: int = 3, obs_encoding_size: int = 256, mha_num_attention_heads: int = 4,
                 mha_num_attention_layers: int = 4, mha_ff_dim_factor: int = 4,
                 blocks: Sequence[BlockSpec] = B0_BLOCKS, stem: int = B0_STEM, head: int = B0_HEAD,
                 gn_features_per_group: int = 16):
        """Full size by default (nomad.yaml); GroupNorm with C // gn_features_per_group groups."""
        super().__init__()
        self.context_size = context_size
        self.dim = obs_encoding_size
        self.heads = mha_num_attention_heads
        self.seq = context_size + 2
        self.obs_encoder = EfficientNetEncoder(3, blocks, stem, head, "gn", gn_features_per_group)
        self.goal_encoder = EfficientNetEncoder(6, blocks, stem, head, "gn", gn_features_per_group)
        self.compress_obs_enc = compressor(head, obs_encoding_size)
        self.compress_goal_enc = compressor(head, obs_encoding_size)
        self.positional_encoding = PositionalEncoding(obs_encoding_size, max_seq_len=self.seq)
        self.sa_encoder = SafeEncoder(mha_num_attention_layers, obs_encoding_size, mha_num_attention_heads,
                                      mha_ff_dim_factor * obs_encoding_size)
        s = self.seq
        bias = torch.zeros(self.heads, s, s)
        bias[:, :, s - 1] = MASKED_SCORE
        self.register_buffer("mask_bias_row", bias.reshape(1, -1), persistent=False)
        delta = torch.full((1, s), s / (s - 1) - 1.0)
        delta[0, s - 1] = -1.0
        self.register_buffer("pool_delta_row", delta / s, persistent=False)
        self.register_buffer("pool_base_row", torch.full((1, s), 1.0 / s), persistent=False)

    def tokens(self, obs_img: torch.Tensor, goal_img: torch.Tensor) -> torch.Tensor:
        """Observation tokens (oldest first) then the obs+goal token, plus positions: (B, S, D)."""
        batch = int(obs_img.shape[0])
        newest = obs_img[:, 3 * self.context_size:, :, :]
        goal = self.compress_goal_enc(self.goal_encoder(torch.cat([newest, goal_img], dim=1)))
        obs = frame_tokens(self.obs_encoder, self.compress_obs_enc, obs_img, self.context_size + 1, self.dim)
        return self.positional_encoding(torch.cat([obs, goal.reshape(batch, 1, self.dim)], dim=1))

    def forward(self, obs_img: torch.Tensor, goal_img: torch.Tensor, goal_mask: torch.Tensor) -> torch.Tensor:
        """obs_img (B, 3(context+1), H, W), goal_img (B, 3, H, W), goal_mask (B,) in {0, 1} -> (B, D)."""
        x = self.tokens(obs_img, goal_img)
        batch, s = int(x.shape[0]), self.seq
        if self.reference:
            return self.reference_pool(x, goal_mask)
        mask = goal_mask.reshape(batch, 1)
        bias = torch.matmul(mask, self.mask_bias_row).reshape(batch, self.heads, s, s)
        x = self.sa_encoder(x, attn_bias=bias)
        weights = torch.matmul(mask, self.pool_delta_row) + self.pool_base_row
        return torch.matmul(weights.reshape(batch, 1, s), x).reshape(batch, self.dim)

    def reference_pool(self, x: torch.Tensor, goal_mask: torch.Tensor) -> torch.Tensor:
        """Upstream formulation: boolean key padding mask, index_select'ed pooling weights, mean."""
        s = self.seq
        no_mask = torch.zeros((1, s), dtype=torch.bool)
        goal_masked = no_mask.clone()
        goal_masked[:, -1] = True
        all_masks = torch.cat([no_mask, goal_masked], dim=0)
        pool_table = torch.cat([1 - no_mask.float(), (1 - goal_masked.float()) * (s / (s - 1))], dim=0)
        index = goal_mask.long()
        x = self.sa_encoder(x, src_key_padding_mask=torch.index_select(all_masks, 0, index))
        x = x * torch.index_select(pool_table, 0, index).unsqueeze(-1)
        return torch.mean(x, dim=1)


class DenseNetwork(nn.Module):
    """NoMaD distance head: D -> D/4 (ReLU) -> D/16 (ReLU) -> 1 (parameter names ``network.i``)."""

    def __init__(self, embedding_dim: int = 256):
        """Requires embedding_dim >= 16 (a 0-wide layer otherwise)."""
        super().__init__()
        if embedding_dim // 16 < 1:
            raise ValueError(f"DenseNetwork needs embedding_dim >= 16, got {embedding_dim}")
        self.embedding_dim = embedding_dim
        self.network = nn.Sequential(nn.Linear(embedding_dim, embedding_dim // 4), nn.ReLU(),
                                     nn.Linear(embedding_dim // 4, embedding_dim // 16), nn.ReLU(),
                                     nn.Linear(embedding_dim // 16, 1))

    def forward(self, obsgoal_cond: torch.Tensor) -> torch.Tensor:
        """(B, D) -> temporal distance (B, 1)."""
        return self.network(obsgoal_cond.reshape(-1, self.embedding_dim))
