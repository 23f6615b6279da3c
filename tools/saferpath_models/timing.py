"""PyTorch-CPU per-forward timing of a graph's module (to compare with the OpenCV C++ benchmark)."""

import statistics
import time

import torch

from .graphs import GraphSpec, example_tensors
from .rewrites import reference_mode


def torch_median_ms(spec: GraphSpec, threads: int, runs: int) -> float:
    """Median wall time (ms) of ``runs`` no-grad forwards of the upstream formulation at ``threads``
    intra-op threads, after one warm-up forward."""
    previous = torch.get_num_threads()
    torch.set_num_threads(threads)
    args = example_tensors(spec)
    try:
        with torch.no_grad(), reference_mode(spec.module):
            spec.module(*args)
            times = []
            for _ in range(runs):
                start = time.perf_counter()
                spec.module(*args)
                times.append((time.perf_counter() - start) * 1e3)
        return statistics.median(times)
    finally:
        torch.set_num_threads(previous)


def runs_for(first_ms: float, wanted: int, budget_s: float) -> int:
    """How many timed runs fit in ``budget_s`` seconds (at least 5, at most ``wanted``)."""
    return max(5, min(wanted, int(budget_s * 1e3 / max(first_ms, 1e-3))))
