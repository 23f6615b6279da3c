"""ViNT (visualnav-transformer ``vint.py`` + ``self_attention.py``), width-parameterised.

Tokens: each of the context+1 frames through a shared 3-channel EfficientNet, the newest frame plus
the goal through a 6-channel EfficientNet, each compressed to the encoding size; sinusoidal
positions; a pre-norm transformer (explicit attention, InstanceNorm LayerNorm); an MLP over the
flattened tokens; distance and RAW action heads (cumsum / normalisation left to the caller).
"""

from typing import Sequence

import torch
import torch.nn as nn
import torch.nn.functional as F

from .attention import PositionalEncoding, SafeEncoder
from .efficientnet import B0_BLOCKS, B0_HEAD, B0_STEM, BlockSpec, EfficientNetEncoder


def compressor(features: int, encoding: int) -> nn.Module:
    """Linear(features, encoding), or Identity when the sizes agree (as upstream)."""
    return nn.Identity() if features == encoding else nn.Linear(features, encoding)


def frame_tokens(encoder: nn.Module, compress: nn.Module, obs_img: torch.Tensor, frames: int, dim: int):
    """Encodes each RGB frame of the stack (B, 3*frames, H, W) -> tokens (B, frames, dim), oldest first."""
    batch = int(obs_img.shape[0])
    stacked = torch.cat(torch.split(obs_img, 3, dim=1), dim=0)
    enc = compress(encoder(stacked))
    return enc.reshape(frames, batch, dim).transpose(0, 1)


class MultiLayerDecoder(nn.Module):
    """Positional encoding, transformer and ReLU MLP over the flattened tokens (upstream names)."""

    def __init__(self, embed_dim: int, seq_len: int, output_layers: Sequence[int], nhead: int, num_layers: int,
                 ff_dim_factor: int):
        """Layer sizes: seq_len*embed_dim -> embed_dim -> output_layers..."""
        super().__init__()
        self.positional_encoding = PositionalEncoding(embed_dim, max_seq_len=seq_len)
        self.sa_decoder = SafeEncoder(num_layers, embed_dim, nhead, ff_dim_factor * embed_dim)
        sizes = [seq_len * embed_dim, embed_dim] + list(output_layers)
        self.output_layers = nn.ModuleList([nn.Linear(a, b) for a, b in zip(sizes[:-1], sizes[1:])])

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, S, D) tokens -> (B, output_layers[-1])."""
        x = self.sa_decoder(self.positional_encoding(x))
        x = x.reshape(int(x.shape[0]), -1)
        for layer in self.output_layers:
            x = F.relu(layer(x))
        return x


class ViNT(nn.Module):
    """ViNT with upstream parameter names; forward(obs_img, goal_img) -> (dist (B,1), action_raw (B,T,P))."""

    def __init__(self, context_size: int = 5, len_traj_pred: int = 5, learn_angle: bool = True,
                 obs_encoding_size: int = 512, mha_num_attention_heads: int = 4, mha_num_attention_layers: int = 4,
                 mha_ff_dim_factor: int = 4, blocks: Sequence[BlockSpec] = B0_BLOCKS, stem: int = B0_STEM,
                 head: int = B0_HEAD, output_layers: Sequence[int] = (256, 128, 64, 32)):
        """Full size by default (vint.yaml, late_fusion False); smaller EfficientNet/decoder for test models."""
        super().__init__()
        self.context_size = context_size
        self.len_traj_pred = len_traj_pred
        self.num_action_params = 4 if learn_angle else 2
        self.dim = obs_encoding_size
        self.obs_encoder = EfficientNetEncoder(3, blocks, stem, head)
        self.goal_encoder = EfficientNetEncoder(6, blocks, stem, head)
        self.compress_obs_enc = compressor(head, obs_encoding_size)
        self.compress_goal_enc = compressor(head, obs_encoding_size)
        self.decoder = MultiLayerDecoder(obs_encoding_size, context_size + 2, output_layers, mha_num_attention_heads,
                                         mha_num_attention_layers, mha_ff_dim_factor)
        self.dist_predictor = nn.Sequential(nn.Linear(output_layers[-1], 1))
        self.action_predictor = nn.Sequential(nn.Linear(output_layers[-1], len_traj_pred * self.num_action_params))

    def forward(self, obs_img: torch.Tensor, goal_img: torch.Tensor):
        """obs_img (B, 3(context+1), H, W), goal_img (B, 3, H, W) -> dist (B, 1), raw action (B, T, P)."""
        batch = int(obs_img.shape[0])
        newest = obs_img[:, 3 * self.context_size:, :, :]
        goal = self.compress_goal_enc(self.goal_encoder(torch.cat([newest, goal_img], dim=1)))
        obs = frame_tokens(self.obs_encoder, self.compress_obs_enc, obs_img, self.context_size + 1, self.dim)
        tokens = torch.cat([obs, goal.reshape(batch, 1, self.dim)], dim=1)
        z = self.decoder(tokens)
        action = self.action_predictor(z).reshape(batch, self.len_traj_pred, self.num_action_params)
        return self.dist_predictor(z), action
