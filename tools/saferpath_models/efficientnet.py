"""EfficientNet as built by ``efficientnet_pytorch``'s ``EfficientNet.from_name``, width-parameterised.

Facts reproduced (docs/official-code.md §G.3): TF-style static "SAME" padding computed for a 224x224 input
whatever the real input size (ZeroPad2d before each conv, asymmetric for stride 2), swish
activations, squeeze-excitation with max(1, int(in * ratio)) channels, BatchNorm eps 1e-3 (or
GroupNorm, for NoMaD), identity skip when stride 1 and in == out. Parameter names follow
``efficientnet_pytorch`` (_conv_stem, _bn0, _blocks.i._expand_conv, ..., _conv_head, _bn1).

Training-only regularisation as efficientnet-b0's global parameters (dropout 0.2 on the pooled
features, as upstream's ViNT/NoMaD encoders apply ``_dropout``; drop-connect 0.2 * i / blocks before
each identity skip). Both are inactive in eval mode, so the exported graphs do not change.
"""

import math
from dataclasses import dataclass
from typing import List, Sequence

import torch
import torch.nn as nn
import torch.nn.functional as F


@dataclass(frozen=True)
class BlockSpec:
    """One stage of MBConv blocks: kernel, stride, expand ratio, in/out channels, repeats, SE ratio."""

    kernel: int
    stride: int
    expand: int
    in_channels: int
    out_channels: int
    repeats: int
    se_ratio: float = 0.25


# efficientnet-b0 (width and depth coefficients 1.0): r1_k3_s11_e1_i32_o16, r2_k3_s22_e6_i16_o24,
# r2_k5_s22_e6_i24_o40, r3_k3_s22_e6_i40_o80, r3_k5_s11_e6_i80_o112, r4_k5_s22_e6_i112_o192,
# r1_k3_s11_e6_i192_o320; stem 32, head 1280.
B0_BLOCKS = (
    BlockSpec(3, 1, 1, 32, 16, 1),
    BlockSpec(3, 2, 6, 16, 24, 2),
    BlockSpec(5, 2, 6, 24, 40, 2),
    BlockSpec(3, 2, 6, 40, 80, 3),
    BlockSpec(5, 1, 6, 80, 112, 3),
    BlockSpec(5, 2, 6, 112, 192, 4),
    BlockSpec(3, 1, 6, 192, 320, 1),
)
B0_STEM = 32
B0_HEAD = 1280
PADDING_IMAGE_SIZE = 224


def drop_connect(x: torch.Tensor, rate: float) -> torch.Tensor:
    """Drops whole samples of a residual branch with probability ``rate`` (training only), rescaling the rest."""
    keep = 1.0 - rate
    mask = torch.floor(keep + torch.rand((x.shape[0], 1, 1, 1), dtype=x.dtype, device=x.device))
    return x / keep * mask


def swish(x: torch.Tensor) -> torch.Tensor:
    """x * sigmoid(x) (what MemoryEfficientSwish exports to)."""
    return x * torch.sigmoid(x)


class StaticSameConv2d(nn.Conv2d):
    """Conv2d preceded by the TF "SAME" zero padding computed once for a given input size."""

    def __init__(self, in_channels, out_channels, kernel_size, stride=1, image_size=PADDING_IMAGE_SIZE,
                 **kwargs):
        """Creates the conv; the padding is that of SAME mode for an ``image_size`` square input."""
        super().__init__(in_channels, out_channels, kernel_size, stride, **kwargs)
        ih = iw = image_size
        kh, kw = self.weight.shape[-2:]
        sh, sw = self.stride
        pad_h = max((math.ceil(ih / sh) - 1) * sh + kh - ih, 0)
        pad_w = max((math.ceil(iw / sw) - 1) * sw + kw - iw, 0)
        self.pads = (pad_w // 2, pad_w - pad_w // 2, pad_h // 2, pad_h - pad_h // 2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Zero-pads (left, right, top, bottom) and convolves without further padding."""
        if any(self.pads):
            x = F.pad(x, self.pads, mode="constant", value=0.0)
        return F.conv2d(x, self.weight, self.bias, self.stride, 0, self.dilation, self.groups)


def make_norm(channels: int, norm: str, gn_features_per_group: int) -> nn.Module:
    """BatchNorm2d (eps 1e-3, EfficientNet) or GroupNorm with C // features_per_group groups (NoMaD)."""
    if norm == "bn":
        return nn.BatchNorm2d(channels, eps=1e-3, momentum=0.01)
    if norm == "gn":
        groups = channels // gn_features_per_group
        if groups < 1:
            raise ValueError(f"GroupNorm: {channels} channels give 0 groups of {gn_features_per_group}")
        return nn.GroupNorm(groups, channels)
    raise ValueError(f"unknown norm {norm!r}")


class MBConvBlock(nn.Module):
    """Mobile inverted bottleneck with squeeze-excitation, as efficientnet_pytorch's MBConvBlock."""

    def __init__(self, kernel, stride, expand, inp, out, se_ratio, image_size, norm, gn_fpg):
        """Creates the block for an input of ``image_size`` (square, for the static padding)."""
        super().__init__()
        hidden = inp * expand
        self.expand = expand
        if expand != 1:
            self._expand_conv = StaticSameConv2d(inp, hidden, 1, bias=False, image_size=image_size)
            self._bn0 = make_norm(hidden, norm, gn_fpg)
        self._depthwise_conv = StaticSameConv2d(hidden, hidden, kernel, stride, groups=hidden, bias=False,
                                                image_size=image_size)
        self._bn1 = make_norm(hidden, norm, gn_fpg)
        squeezed = max(1, int(inp * se_ratio))
        self._se_reduce = nn.Conv2d(hidden, squeezed, 1)
        self._se_expand = nn.Conv2d(squeezed, hidden, 1)
        self._project_conv = StaticSameConv2d(hidden, out, 1, bias=False, image_size=image_size)
        self._bn2 = make_norm(out, norm, gn_fpg)
        self.skip = stride == 1 and inp == out
        self.drop_connect_rate = 0.0

    def forward(self, inputs: torch.Tensor) -> torch.Tensor:
        """expand -> depthwise -> SE -> project (+ identity skip)."""
        x = inputs
        if self.expand != 1:
            x = swish(self._bn0(self._expand_conv(x)))
        x = swish(self._bn1(self._depthwise_conv(x)))
        s = F.adaptive_avg_pool2d(x, 1)
        s = self._se_expand(swish(self._se_reduce(s)))
        x = torch.sigmoid(s) * x
        x = self._bn2(self._project_conv(x))
        if self.skip:
            if self.training and self.drop_connect_rate > 0:
                x = drop_connect(x, self.drop_connect_rate)
            x = x + inputs
        return x


class EfficientNetEncoder(nn.Module):
    """EfficientNet feature extractor (``extract_features``) followed by global average pooling."""

    def __init__(self, in_channels: int = 3, blocks: Sequence[BlockSpec] = B0_BLOCKS, stem: int = B0_STEM,
                 head: int = B0_HEAD, norm: str = "bn", gn_features_per_group: int = 16,
                 dropout_rate: float = 0.2, drop_connect_rate: float = 0.2):
        """Builds stem, blocks and head; static padding tracks the 224 input through the strides.

        ``dropout_rate`` and ``drop_connect_rate`` act in training mode only (efficientnet-b0 values)."""
        super().__init__()
        size = PADDING_IMAGE_SIZE
        self._conv_stem = StaticSameConv2d(in_channels, stem, 3, 2, bias=False, image_size=size)
        self._bn0 = make_norm(stem, norm, gn_features_per_group)
        size = math.ceil(size / 2)
        layers: List[nn.Module] = []
        for spec in blocks:
            inp, stride = spec.in_channels, spec.stride
            for _ in range(spec.repeats):
                layers.append(MBConvBlock(spec.kernel, stride, spec.expand, inp, spec.out_channels,
                                          spec.se_ratio, size, norm, gn_features_per_group))
                size = math.ceil(size / stride)
                inp, stride = spec.out_channels, 1
        self._blocks = nn.ModuleList(layers)
        for i, block in enumerate(layers):
            block.drop_connect_rate = drop_connect_rate * i / len(layers)
        self.dropout_rate = dropout_rate
        self._conv_head = StaticSameConv2d(blocks[-1].out_channels, head, 1, bias=False, image_size=size)
        self._bn1 = make_norm(head, norm, gn_features_per_group)
        self.out_features = head

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Returns the pooled features (B, head)."""
        x = swish(self._bn0(self._conv_stem(x)))
        for block in self._blocks:
            x = block(x)
        x = swish(self._bn1(self._conv_head(x)))
        x = F.adaptive_avg_pool2d(x, 1)
        x = x.reshape(int(x.shape[0]), self.out_features)
        if self.training and self.dropout_rate > 0:
            x = F.dropout(x, self.dropout_rate, training=True)
        return x
