"""PyTorch-CPU per-forward timing of a graph's module (to compare with the OpenCV C++ benchmark)."""

import statistics
import time
from typing import Tuple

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


def idle_fraction(interval_s: float = 1.0) -> float:
    """Share of CPU time spent idle over ``interval_s`` seconds (from /proc/stat; 1.0 if unavailable)."""
    def sample() -> Tuple[int, int]:
        with open("/proc/stat") as f:
            values = [int(v) for v in f.readline().split()[1:]]
        return values[3] + values[4], sum(values)

    try:
        idle0, total0 = sample()
        time.sleep(interval_s)
        idle1, total1 = sample()
    except OSError:
        return 1.0
    return (idle1 - idle0) / max(total1 - total0, 1)


def wait_for_idle(max_wait_s: float, threshold: float = 0.9) -> float:
    """Waits (up to ``max_wait_s``) until the CPU is at least ``threshold`` idle; returns the last idle share."""
    deadline = time.monotonic() + max_wait_s
    idle = idle_fraction()
    while idle < threshold and time.monotonic() < deadline:
        idle = idle_fraction()
    return idle
