"""ONNX export at opset 11 for OpenCV 4.6, with the Identity-initialiser folding post-pass."""

import io
import warnings
from typing import Sequence

import onnx
import torch
from onnx import numpy_helper

OPSET = 11


def fold_identity_initializers(model: onnx.ModelProto) -> int:
    """Replaces each ``Identity`` node fed by an initialiser with a copy of that initialiser.

    torch de-duplicates bit-identical parameters into one initialiser plus Identity nodes, which
    OpenCV 4.6 cannot import (docs/models.md §7 row 18). Returns the number of nodes folded.
    """
    graph = model.graph
    inits = {i.name: i for i in graph.initializer}
    folded = []
    for node in graph.node:
        if node.op_type == "Identity" and node.input[0] in inits:
            copy = numpy_helper.from_array(numpy_helper.to_array(inits[node.input[0]]), name=node.output[0])
            graph.initializer.append(copy)
            folded.append(node)
    for node in folded:
        graph.node.remove(node)
    return len(folded)


def export(module: torch.nn.Module, args: Sequence[torch.Tensor], input_names: Sequence[str],
           output_names: Sequence[str], path: str) -> onnx.ModelProto:
    """Exports ``module(*args)`` with fixed shapes to ``path`` and returns the checked model.

    opset 11, do_constant_folding=True, eval mode, grad enabled (the fused transformer fast path
    cannot be exported under no_grad, docs/models.md §7 row 20). Post-pass: fold_identity_initializers.
    """
    buffer = io.BytesIO()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with torch.enable_grad():
            torch.onnx.export(module, tuple(args), buffer, opset_version=OPSET, do_constant_folding=True,
                              training=torch.onnx.TrainingMode.EVAL, input_names=list(input_names),
                              output_names=list(output_names))
    model = onnx.load_from_string(buffer.getvalue())
    fold_identity_initializers(model)
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return model


def count_nodes(path: str) -> int:
    """Number of nodes in an ONNX file's graph."""
    return len(onnx.load(str(path)).graph.node)
