"""GNM (visualnav-transformer ``gnm.py`` + ``modified_mobilenetv2.py``), width-parameterised.

Two MobileNetV2 feature stacks (torchvision's InvertedResidual and Conv2dNormActivation, as
upstream) with 3*(context+1) and 3*(context+2) input channels, compressed to obs/goal encodings and
fused by an MLP into a temporal distance and len_traj x (2 or 4) raw action values. The graph
outputs the RAW action (deltas and unnormalised cos/sin): the cumulative sum and the L2 normalisation
are left to the caller (OpenCV 4.6 computes CumSum on a non-last axis and ReduceL2 wrongly).
ReLU6 is ReLU6Safe.
"""

from typing import List, Optional, Sequence

import torch
import torch.nn as nn
from torchvision.models._utils import _make_divisible
from torchvision.models.mobilenetv2 import InvertedResidual
from torchvision.ops.misc import Conv2dNormActivation

from .rewrites import swap_relu6

MOBILENET_V2_SETTING = ((1, 16, 1, 1), (6, 24, 2, 2), (6, 32, 3, 2), (6, 64, 4, 2), (6, 96, 3, 1),
                        (6, 160, 3, 2), (6, 320, 1, 1))


def mobilenet_features(num_images: int, width_mult: float = 1.0,
                       setting: Sequence[Sequence[int]] = MOBILENET_V2_SETTING,
                       last_channel: int = 1280, round_nearest: int = 8):
    """MobileNetV2 ``features`` for a stack of ``num_images`` RGB images.

    Returns (nn.Sequential, number of output channels). Channel rounding as torchvision's; the last
    channel count is ``last_channel * max(1, width_mult)`` rounded (upstream: 1280).
    """
    input_channel = _make_divisible(32 * width_mult, round_nearest)
    last = _make_divisible(last_channel * max(1.0, width_mult), round_nearest)
    layers: List[nn.Module] = [Conv2dNormActivation(num_images * 3, input_channel, stride=2,
                                                    norm_layer=nn.BatchNorm2d, activation_layer=nn.ReLU6)]
    for t, c, n, s in setting:
        out = _make_divisible(c * width_mult, round_nearest)
        for i in range(n):
            layers.append(InvertedResidual(input_channel, out, s if i == 0 else 1, expand_ratio=t,
                                           norm_layer=nn.BatchNorm2d))
            input_channel = out
    layers.append(Conv2dNormActivation(input_channel, last, kernel_size=1, norm_layer=nn.BatchNorm2d,
                                       activation_layer=nn.ReLU6))
    features = nn.Sequential(*layers)
    swap_relu6(features)
    return features, last


def pooled(x: torch.Tensor) -> torch.Tensor:
    """Global average pooling to (B, C) (upstream BaseModel.flatten)."""
    x = nn.functional.adaptive_avg_pool2d(x, 1)
    return x.reshape(int(x.shape[0]), int(x.shape[1]))


class GNM(nn.Module):
    """GNM with upstream parameter names; forward(obs_img, goal_img) -> (dist (B,1), action_raw (B,T,P))."""

    def __init__(self, context_size: int = 5, len_traj_pred: int = 5, learn_angle: bool = True,
                 obs_encoding_size: int = 1024, goal_encoding_size: int = 1024, goal_hidden: int = 1024,
                 width_mult: float = 1.0, setting: Optional[Sequence[Sequence[int]]] = None,
                 last_channel: int = 1280, round_nearest: int = 8, head_hidden: Sequence[int] = (256, 32)):
        """Full size by default (gnm.yaml); smaller widths/stages for test models."""
        super().__init__()
        setting = MOBILENET_V2_SETTING if setting is None else setting
        self.context_size = context_size
        self.len_traj_pred = len_traj_pred
        self.num_action_params = 4 if learn_angle else 2
        self.obs_mobilenet, obs_ch = mobilenet_features(context_size + 1, width_mult, setting, last_channel,
                                                        round_nearest)
        self.compress_observation = nn.Sequential(nn.Linear(obs_ch, obs_encoding_size), nn.ReLU())
        self.goal_mobilenet, goal_ch = mobilenet_features(context_size + 2, width_mult, setting, last_channel,
                                                          round_nearest)
        self.compress_goal = nn.Sequential(nn.Linear(goal_ch, goal_hidden), nn.ReLU(),
                                           nn.Linear(goal_hidden, goal_encoding_size), nn.ReLU())
        h1, h2 = head_hidden
        self.linear_layers = nn.Sequential(nn.Linear(obs_encoding_size + goal_encoding_size, h1), nn.ReLU(),
                                           nn.Linear(h1, h2), nn.ReLU())
        self.dist_predictor = nn.Sequential(nn.Linear(h2, 1))
        self.action_predictor = nn.Sequential(nn.Linear(h2, len_traj_pred * self.num_action_params))

    def forward(self, obs_img: torch.Tensor, goal_img: torch.Tensor):
        """obs_img (B, 3(context+1), H, W), goal_img (B, 3, H, W) -> dist (B, 1), raw action (B, T, P)."""
        obs = self.compress_observation(pooled(self.obs_mobilenet(obs_img)))
        goal = self.compress_goal(pooled(self.goal_mobilenet(torch.cat([obs_img, goal_img], dim=1))))
        z = self.linear_layers(torch.cat([obs, goal], dim=1))
        action = self.action_predictor(z).reshape(int(z.shape[0]), self.len_traj_pred, self.num_action_params)
        return self.dist_predictor(z), action

