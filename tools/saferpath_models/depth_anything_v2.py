"""Depth-Anything-V2 (``dpt.py``, ``util/blocks.py``): DINOv2 backbone + DPT head, width-parameterised.

use_bn False and use_clstoken False, as every released relative-depth model. Bilinear resizes use
align_corners=True with explicit output sizes. The output (B, H, W) is ReLU'd relative inverse depth;
the channel axis is removed with a reshape (no Squeeze, docs/models.md §7 row 10).
"""

from typing import Sequence

import torch
import torch.nn as nn
import torch.nn.functional as F

from .dinov2 import PATCH, DinoVisionTransformer

# Variants as Depth-Anything-V2 configures them (docs/official-code.md §B.1): (embed, depth, heads, layers, features, out_channels).
VARIANTS = {
    "vits": (384, 12, 6, (2, 5, 8, 11), 64, (48, 96, 192, 384)),
    "vitb": (768, 12, 12, (2, 5, 8, 11), 128, (96, 192, 384, 768)),
    "vitl": (1024, 24, 16, (4, 11, 17, 23), 256, (256, 512, 1024, 1024)),
}


def resize(x: torch.Tensor, h: int, w: int) -> torch.Tensor:
    """Bilinear resize with align_corners=True to an explicit (h, w)."""
    return F.interpolate(x, size=(h, w), mode="bilinear", align_corners=True)


class ResidualConvUnit(nn.Module):
    """x + conv2(relu(conv1(relu(x))))."""

    def __init__(self, features: int):
        """Two 3x3 convs with bias."""
        super().__init__()
        self.conv1 = nn.Conv2d(features, features, 3, 1, 1)
        self.conv2 = nn.Conv2d(features, features, 3, 1, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Same shape in and out."""
        return self.conv2(F.relu(self.conv1(F.relu(x)))) + x


class FeatureFusionBlock(nn.Module):
    """Adds the refined skip, refines, upsamples to ``size`` (or 2x) and projects (``out_conv``)."""

    def __init__(self, features: int):
        """resConfUnit1 refines the skip input, resConfUnit2 the sum."""
        super().__init__()
        self.out_conv = nn.Conv2d(features, features, 1)
        self.resConfUnit1 = ResidualConvUnit(features)
        self.resConfUnit2 = ResidualConvUnit(features)

    def forward(self, x: torch.Tensor, skip=None, size=None) -> torch.Tensor:
        """``size`` None means twice the input size."""
        if skip is not None:
            x = x + self.resConfUnit1(skip)
        x = self.resConfUnit2(x)
        h, w = size if size is not None else (2 * int(x.shape[2]), 2 * int(x.shape[3]))
        return self.out_conv(resize(x, h, w))


class DPTHead(nn.Module):
    """DPT decoder over four intermediate token maps (upstream parameter names)."""

    def __init__(self, in_channels: int, features: int, out_channels: Sequence[int], head_features_2: int = 32):
        """Projections, 4x/2x/1x/0.5x resampling, scratch convs, four fusion blocks, output convs."""
        super().__init__()
        self.projects = nn.ModuleList([nn.Conv2d(in_channels, c, 1) for c in out_channels])
        self.resize_layers = nn.ModuleList([
            nn.ConvTranspose2d(out_channels[0], out_channels[0], 4, 4, 0),
            nn.ConvTranspose2d(out_channels[1], out_channels[1], 2, 2, 0),
            nn.Identity(),
            nn.Conv2d(out_channels[3], out_channels[3], 3, 2, 1)])
        scratch = nn.Module()
        for i, c in enumerate(out_channels):
            setattr(scratch, f"layer{i + 1}_rn", nn.Conv2d(c, features, 3, 1, 1, bias=False))
        for i in range(1, 5):
            setattr(scratch, f"refinenet{i}", FeatureFusionBlock(features))
        scratch.output_conv1 = nn.Conv2d(features, features // 2, 3, 1, 1)
        scratch.output_conv2 = nn.Sequential(nn.Conv2d(features // 2, head_features_2, 3, 1, 1), nn.ReLU(),
                                             nn.Conv2d(head_features_2, 1, 1), nn.ReLU())
        self.scratch = scratch

    def forward(self, tokens, gh: int, gw: int) -> torch.Tensor:
        """tokens: four (B, gh*gw, C) maps -> (B, 1, 14 gh, 14 gw)."""
        maps = []
        for i, x in enumerate(tokens):
            b, _, c = (int(s) for s in x.shape)
            x = x.permute(0, 2, 1).reshape(b, c, gh, gw)
            maps.append(self.resize_layers[i](self.projects[i](x)))
        s = self.scratch
        l1, l2, l3, l4 = s.layer1_rn(maps[0]), s.layer2_rn(maps[1]), s.layer3_rn(maps[2]), s.layer4_rn(maps[3])
        p4 = s.refinenet4(l4, size=tuple(int(v) for v in l3.shape[2:]))
        p3 = s.refinenet3(p4, l3, size=tuple(int(v) for v in l2.shape[2:]))
        p2 = s.refinenet2(p3, l2, size=tuple(int(v) for v in l1.shape[2:]))
        p1 = s.refinenet1(p2, l1)
        out = resize(s.output_conv1(p1), gh * PATCH, gw * PATCH)
        return s.output_conv2(out)


class DepthAnythingV2(nn.Module):
    """forward(image (B,3,H,W), H and W multiples of 14) -> relative inverse depth (B, H, W)."""

    def __init__(self, embed_dim: int = 384, depth: int = 12, num_heads: int = 6,
                 layers: Sequence[int] = (2, 5, 8, 11), features: int = 64,
                 out_channels: Sequence[int] = (48, 96, 192, 384), img_size: int = 518, head_features_2: int = 32):
        """Defaults: the ``vits`` model (Depth-Anything-V2-Small)."""
        super().__init__()
        self.layers = tuple(layers)
        self.pretrained = DinoVisionTransformer(img_size, embed_dim, depth, num_heads)
        self.depth_head = DPTHead(embed_dim, features, out_channels, head_features_2)

    def fix_input_size(self, h: int, w: int) -> None:
        """Fixes the network input size (precomputes the position embedding)."""
        self.pretrained.fix_input_size(h, w)

    def forward(self, image: torch.Tensor) -> torch.Tensor:
        """Depth head output after the final ReLU, channel axis removed."""
        b, _, h, w = (int(s) for s in image.shape)
        gh, gw = h // PATCH, w // PATCH
        depth = F.relu(self.depth_head(self.pretrained.intermediate(image, self.layers), gh, gw))
        return depth.reshape(b, h, w)
