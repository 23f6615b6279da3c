"""Export-safe replacements for the PyTorch blocks that OpenCV 4.6 DNN mis-handles.

Each class keeps the parameters (and parameter names) of the module it replaces and has two
forward paths: the export-safe one (default) and the upstream formulation (``reference``), which
``reference_mode`` switches on for a whole model. The rewrites follow docs/models.md §7:

- ReLU6 exports to ``Clip`` with min/max inputs, which OpenCV 4.6 cannot import: relu(x) - relu(x-6).
- LayerNorm exports (opset < 17) to Sub/Mul/Add that broadcast a (C,) vector over 3-D tokens, which
  OpenCV's Scale layer throws on: InstanceNormalization of a (1, rows, C) view, then the affine on a
  (rows, C) view.
- DINOv2's LayerScale (``x * gamma`` on 3-D tokens) has the same problem: multiply a (rows, C) view.
"""

import contextlib

import torch
import torch.nn as nn
import torch.nn.functional as F


class Rewritable:
    """Mixin for modules with an export-safe forward and an upstream (reference) forward.

    ``self.reference`` is False by default; ``reference_mode`` flips it for every such module.
    """

    reference = False


@contextlib.contextmanager
def reference_mode(model: nn.Module):
    """Context manager: run every Rewritable module of ``model`` in its upstream formulation."""
    modules = [m for m in model.modules() if isinstance(m, Rewritable)]
    for m in modules:
        m.reference = True
    try:
        yield model
    finally:
        for m in modules:
            m.reference = False


def flat_rows(x: torch.Tensor):
    """Returns (rows, C, shape) for viewing a tensor (..., C) as a 2-D (rows, C) matrix."""
    shape = [int(s) for s in x.shape]
    rows = 1
    for s in shape[:-1]:
        rows *= s
    return rows, shape[-1], shape


class ReLU6Safe(nn.ReLU6, Rewritable):
    """ReLU6 as relu(x) - relu(x - 6): no ``Clip`` node in the graph."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Returns min(max(x, 0), 6)."""
        if self.reference:
            return F.relu6(x)
        return F.relu(x) - F.relu(x - 6.0)


class LayerNormSafe(nn.LayerNorm, Rewritable):
    """LayerNorm over the last axis as InstanceNormalization on a (1, rows, C) view.

    Requires a fixed input shape (taken as Python ints at export time).
    """

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Returns layer_norm(x) over the last axis with this module's weight, bias and eps."""
        if self.reference:
            return F.layer_norm(x, self.normalized_shape, self.weight, self.bias, self.eps)
        rows, channels, shape = flat_rows(x)
        y = F.instance_norm(x.reshape(1, rows, channels), eps=self.eps)
        y = y.reshape(rows, channels) * self.weight + self.bias
        return y.reshape(shape)


class LayerScaleSafe(nn.Module, Rewritable):
    """DINOv2 LayerScale (``x * gamma``) computed on a (rows, C) view; parameter name ``gamma``."""

    def __init__(self, dim: int, init_values: float = 1.0):
        """Creates the (dim,) scale vector initialised to ``init_values``."""
        super().__init__()
        self.gamma = nn.Parameter(init_values * torch.ones(dim))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Returns x scaled per channel (last axis) by gamma."""
        if self.reference:
            return x * self.gamma
        rows, channels, shape = flat_rows(x)
        return (x.reshape(rows, channels) * self.gamma).reshape(shape)


def replace_modules(root: nn.Module, predicate, factory) -> None:
    """Replaces, in place, every submodule of ``root`` for which ``predicate(m)`` holds by ``factory(m)``."""
    for name, child in list(root.named_children()):
        if predicate(child):
            setattr(root, name, factory(child))
        else:
            replace_modules(child, predicate, factory)


def swap_relu6(root: nn.Module) -> None:
    """Replaces every plain nn.ReLU6 below ``root`` by ReLU6Safe."""
    replace_modules(root, lambda m: type(m) is nn.ReLU6, lambda m: ReLU6Safe(inplace=False))
