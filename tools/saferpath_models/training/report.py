"""Provenance (data manifest hash, git revision) and the loss-curve picture (drawn with OpenCV)."""

import hashlib
import json
import subprocess
from typing import Dict, List, Sequence, Tuple

import cv2
import numpy as np


def sha256_file(path: str) -> str:
    """Hex SHA-256 of a file."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def git_revision(repo: str) -> Dict:
    """{"commit": HEAD or None, "dirty": tracked changes present} of the checkout holding ``repo``."""
    def run(*args):
        try:
            return subprocess.run(["git", "-C", repo] + list(args), capture_output=True, text=True, timeout=20,
                                  check=True).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            return None

    commit = run("rev-parse", "HEAD")
    status = run("status", "--porcelain", "--untracked-files=no")
    return {"commit": commit, "dirty": bool(status) if status is not None else None}


def write_json(path: str, doc: Dict) -> None:
    """Indented JSON with a final newline."""
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


COLOURS = [(200, 60, 30), (30, 120, 220), (40, 160, 60), (150, 60, 170)]  # BGR


def smooth(values: Sequence[float], window: int) -> List[float]:
    """Trailing moving average."""
    out, acc = [], []
    for v in values:
        acc.append(v)
        if len(acc) > window:
            acc.pop(0)
        out.append(sum(acc) / len(acc))
    return out


def plot_curves(path: str, series: List[Tuple[str, Sequence[float], Sequence[float]]], title: str,
                size=(900, 520)) -> None:
    """Line plot of (label, x, y) series with a log10 y axis (when every value is positive) to a PNG."""
    w, h = size
    left, right, top, bottom = 80, 20, 40, 60
    img = np.full((h, w, 3), 255, np.uint8)
    pts = [(label, np.asarray(x, float), np.asarray(y, float)) for label, x, y in series if len(x)]
    allx = np.concatenate([p[1] for p in pts]) if pts else np.array([0.0, 1.0])
    ally = np.concatenate([p[2] for p in pts]) if pts else np.array([0.0, 1.0])
    finite = np.isfinite(ally)
    log = bool(finite.any() and (ally[finite] > 0).all())
    tf = (lambda v: np.log10(v)) if log else (lambda v: v)
    ys = tf(ally[finite]) if finite.any() else np.array([0.0, 1.0])
    y0, y1 = float(ys.min()), float(ys.max())
    if y1 - y0 < 1e-9:
        y0, y1 = y0 - 0.5, y1 + 0.5
    x0, x1 = float(allx.min()), float(allx.max())
    if x1 - x0 < 1e-9:
        x1 = x0 + 1.0

    def px(x, y):
        return (int(left + (x - x0) / (x1 - x0) * (w - left - right)),
                int(top + (1 - (y - y0) / (y1 - y0)) * (h - top - bottom)))

    cv2.rectangle(img, (left, top), (w - right, h - bottom), (0, 0, 0), 1)
    for k in range(5):
        yv = y0 + (y1 - y0) * k / 4
        _, yy = px(x0, yv)
        cv2.line(img, (left, yy), (w - right, yy), (225, 225, 225), 1)
        text = f"{10 ** yv:.3g}" if log else f"{yv:.3g}"
        cv2.putText(img, text, (5, yy + 4), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    for k in range(5):
        xv = x0 + (x1 - x0) * k / 4
        xx, _ = px(xv, y0)
        cv2.putText(img, f"{xv:.0f}", (xx - 10, h - bottom + 18), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1,
                    cv2.LINE_AA)
    cv2.putText(img, "training step", (w // 2 - 50, h - 15), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    cv2.putText(img, title + ("  (log scale)" if log else ""), (left, 25), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (0, 0, 0),
                1, cv2.LINE_AA)
    for i, (label, x, y) in enumerate(pts):
        colour = COLOURS[i % len(COLOURS)]
        keep = np.isfinite(y)
        poly = np.array([px(a, b) for a, b in zip(x[keep], tf(y[keep]))], np.int32)
        if len(poly) == 1:
            cv2.circle(img, tuple(int(v) for v in poly[0]), 4, colour, -1)
        elif len(poly) > 1:
            cv2.polylines(img, [poly], False, colour, 2, cv2.LINE_AA)
            for p in poly if len(poly) <= 60 else []:
                cv2.circle(img, tuple(int(v) for v in p), 3, colour, -1)
        cv2.putText(img, label, (w - right - 330, top + 20 + 18 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.5, colour, 1,
                    cv2.LINE_AA)
    cv2.imwrite(path, img)


def loss_curve_series(result: Dict) -> List[Tuple[str, List[float], List[float]]]:
    """Smoothed per-step training loss, per-epoch mean training loss and validation total."""
    steps = list(range(1, len(result["step_losses"]) + 1))
    window = max(1, len(steps) // 50)
    ep = result["epochs"]
    return [(f"train total (per step, mean of {window})", steps, smooth(result["step_losses"], window)),
            ("train total (epoch mean)", [e["steps"] for e in ep], [e["train"]["total_loss"] for e in ep]),
            ("validation total", [e["steps"] for e in ep], [e["val"]["val_total"] for e in ep])]

