"""Running ONNX graphs with OpenCV's DNN module (the same OpenCV 4.6 as the C++ plugins)."""

import statistics
import time
from typing import Dict, List, Sequence

import cv2
import numpy as np


def load(path: str):
    """cv2.dnn.readNetFromONNX on the default (OpenCV) back end and CPU target."""
    net = cv2.dnn.readNetFromONNX(str(path))
    net.setPreferableBackend(cv2.dnn.DNN_BACKEND_OPENCV)
    net.setPreferableTarget(cv2.dnn.DNN_TARGET_CPU)
    return net


def forward(net, inputs: Dict[str, np.ndarray], output_names: Sequence[str]) -> List[np.ndarray]:
    """Sets every input by name and returns the named outputs (as float32 arrays, OpenCV's shapes).

    OpenCV 4.6's Python binding turns a 3-D array into a 2-D Mat with channels, so 3-D inputs are
    passed as 2-D (N, rest) blobs; the graphs here reshape such inputs first (a C++ caller can pass
    the 3-D blob directly).
    """
    for name, value in inputs.items():
        value = np.ascontiguousarray(value, dtype=np.float32)
        if value.ndim == 3:
            value = value.reshape(value.shape[0], -1)
        net.setInput(value, name)
    outs = net.forward(list(output_names))
    return [np.asarray(o, dtype=np.float32) for o in outs]


def run(path: str, inputs: Dict[str, np.ndarray], output_names: Sequence[str]) -> List[np.ndarray]:
    """Loads ``path`` and runs one forward."""
    return forward(load(path), inputs, output_names)


def median_ms(path: str, inputs: Dict[str, np.ndarray], output_names: Sequence[str], threads: int,
              runs: int) -> float:
    """Median wall time (ms) of ``runs`` forwards at ``threads`` OpenCV threads, after one warm-up."""
    previous = cv2.getNumThreads()
    cv2.setNumThreads(threads)
    try:
        net = load(path)
        forward(net, inputs, output_names)
        times = []
        for _ in range(runs):
            start = time.perf_counter()
            forward(net, inputs, output_names)
            times.append((time.perf_counter() - start) * 1e3)
        return statistics.median(times)
    finally:
        cv2.setNumThreads(previous)
