"""Image preprocessing exactly as the C++ plugins do it (OpenCV), plus upstream's PIL variant.

Navigation models: PNG -> RGB -> cv2.resize(W, H, INTER_AREA) -> float32 / 255 -> ImageNet mean/std
-> CHW; frames stacked along channels, oldest first. Depth-Anything-V2: upstream's keep-aspect
"lower_bound" size rule to multiples of 14, INTER_CUBIC, ImageNet mean/std; the output is resized
back with INTER_LINEAR and min-max normalised.
"""

from typing import Sequence, Tuple

import cv2
import numpy as np
from PIL import Image

MEAN = np.array([0.485, 0.456, 0.406], dtype=np.float32)
STD = np.array([0.229, 0.224, 0.225], dtype=np.float32)


def read_rgb(path: str) -> np.ndarray:
    """Reads an image file as uint8 RGB (H, W, 3); raises FileNotFoundError if unreadable."""
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise FileNotFoundError(f"cannot read image {path}")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def normalize_chw(rgb01: np.ndarray) -> np.ndarray:
    """float32 RGB in [0, 1] (H, W, 3) -> ImageNet-normalised (3, H, W) float32."""
    return ((rgb01.astype(np.float32) - MEAN) / STD).transpose(2, 0, 1).astype(np.float32)


def nav_input(rgb: np.ndarray, size_wh: Sequence[int]) -> np.ndarray:
    """The C++ navigation preprocessing of one uint8 RGB image -> (3, H, W) float32."""
    resized = cv2.resize(rgb, (int(size_wh[0]), int(size_wh[1])), interpolation=cv2.INTER_AREA)
    return normalize_chw(resized.astype(np.float32) / 255.0)


def nav_input_pil(path: str, size_wh: Sequence[int]) -> np.ndarray:
    """Upstream's preprocessing (PIL resize with its default bicubic filter) -> (3, H, W) float32."""
    img = Image.open(path).convert("RGB").resize((int(size_wh[0]), int(size_wh[1])))
    return normalize_chw(np.asarray(img, dtype=np.float32) / 255.0)


def stack(images: Sequence[np.ndarray]) -> np.ndarray:
    """(3, H, W) images, oldest first -> (1, 3k, H, W)."""
    return np.concatenate(images, axis=0)[None].astype(np.float32)


def dav2_network_hw(h: int, w: int, input_size: int) -> Tuple[int, int]:
    """Upstream Resize(keep_aspect_ratio, ensure_multiple_of=14, resize_method="lower_bound").

    Both sides get the larger of the two scales input_size/h and input_size/w; each side is then
    np.round'ed to a multiple of 14, rounded up (ceil) instead if that falls below input_size.
    """
    scale = max(input_size / h, input_size / w)

    def constrain(x):
        y = int(np.round(x / 14) * 14)
        return int(np.ceil(x / 14) * 14) if y < input_size else y

    return constrain(scale * h), constrain(scale * w)


def dav2_input(rgb: np.ndarray, input_size: int) -> np.ndarray:
    """uint8 RGB -> float32 [0,1] -> INTER_CUBIC resize to dav2_network_hw -> ImageNet -> (1, 3, h, w)."""
    nh, nw = dav2_network_hw(rgb.shape[0], rgb.shape[1], input_size)
    resized = cv2.resize(rgb.astype(np.float32) / 255.0, (nw, nh), interpolation=cv2.INTER_CUBIC)
    return normalize_chw(resized)[None]


def dav2_postprocess(depth_raw: np.ndarray, size_hw: Sequence[int]) -> np.ndarray:
    """(h, w) raw relative inverse depth -> INTER_LINEAR resize to size_hw -> (d - min) / (max - min)."""
    d = cv2.resize(depth_raw.astype(np.float32), (int(size_hw[1]), int(size_hw[0])), interpolation=cv2.INTER_LINEAR)
    lo, hi = float(d.min()), float(d.max())
    return (d - lo) / (hi - lo) if hi > lo else np.zeros_like(d)
