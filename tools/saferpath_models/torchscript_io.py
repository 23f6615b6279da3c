"""TorchScript export for SaferPath's libtorch back end, verified against PyTorch eager.

The ONNX graphs carry rewrites that only OpenCV 4.6 needs (rewrites.py); libtorch runs PyTorch's own
operators, so the TorchScript file is traced from the module's upstream formulation
(``reference_mode``), frozen (weights and BatchNorm folded into the graph) and re-loaded for the check. The tensor interface (names, shapes) goes into the file as the extra file
``saferpath_interface.json``, which the C++ back end checks as it checks an ONNX graph's declarations.
"""

import json
import os
import warnings
from typing import Callable, Optional

import numpy as np
import torch

from .rewrites import reference_mode

EXTENSION = ".torchscript"
# The tensor interface (names and shapes in call / return order), which TorchScript does not keep.
INTERFACE_FILE = "saferpath_interface.json"


def torchscript_file(onnx_file: str) -> str:
    """model.onnx -> model.torchscript (the name the C++ back end looks for beside the ONNX file)."""
    stem, _ = os.path.splitext(onnx_file)
    return stem + EXTENSION


def export_and_verify(spec, path: str, reference: Optional[Callable] = None) -> dict:
    """Traces ``spec.module`` on its first case, saves it frozen to ``path`` and compares every case.

    ``reference`` (spec, case) -> outputs defaults to the module's upstream formulation in eager mode.
    The tolerance is spec.atol + spec.rtol * max |reference|. Returns the comparison as a dict.
    """
    from .graphs import example_tensors, reference_forward, torch_forward  # noqa: avoid a circular import
    module = spec.module.eval()
    with reference_mode(module), torch.no_grad(), warnings.catch_warnings():
        # Every graph has fixed shapes by design: the tracer's notes that sizes become constants are expected.
        warnings.simplefilter("ignore", torch.jit.TracerWarning)
        traced = torch.jit.trace(module, tuple(example_tensors(spec)), check_trace=False)
        frozen = torch.jit.freeze(traced)
    interface = {"inputs": [[n, list(shape)] for n, shape in spec.inputs],
                 "outputs": [[n, list(shape)] for n, shape in spec.outputs]}
    torch.jit.save(frozen, path, _extra_files={INTERFACE_FILE: json.dumps(interface)})
    loaded = torch.jit.load(path).eval()
    reference = reference or reference_forward
    worst, largest = 0.0, 0.0
    for case in spec.cases:
        ours = torch_forward(loaded, spec, case)
        ref = reference(spec, case)
        for o, r in zip(ours, ref):
            worst = max(worst, float(np.max(np.abs(o.reshape(r.shape) - r))))
            largest = max(largest, float(np.max(np.abs(r))))
    tolerance = spec.atol + spec.rtol * largest
    return {"file": os.path.basename(path), "torchscript_vs_reference": worst, "reference_max_abs": largest,
            "tolerance": tolerance, "passed": worst <= tolerance, "bytes": os.path.getsize(path)}

