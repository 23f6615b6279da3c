"""Deterministic synthetic RGB test images (gradients, shapes, seeded noise)."""

import cv2
import numpy as np


def synthetic_image(index: int, width: int, height: int, seed: int) -> np.ndarray:
    """A uint8 RGB image (height, width, 3): a colour gradient whose direction depends on ``index``,
    a filled circle and a rectangle whose positions move with ``index``, and seeded 8x8-block noise."""
    rng = np.random.RandomState(seed + 1000 * index)
    y, x = np.mgrid[0:height, 0:width].astype(np.float32)
    angle = 0.7 * index
    g = (np.cos(angle) * x / width + np.sin(angle) * y / height + 1.0) / 2.0
    img = np.stack([255 * g, 255 * (1 - g), 128 + 100 * np.sin(x / (7 + index))], axis=-1)
    img = np.clip(img, 0, 255).astype(np.uint8)
    cx, cy = int(width * (0.2 + 0.12 * index)) % width, int(height * 0.5)
    cv2.circle(img, (cx, cy), max(4, height // 6), (230, 40 + 30 * index % 200, 20), -1)
    x0, y0 = int(width * 0.6) - 6 * index, int(height * 0.15) + 5 * index
    cv2.rectangle(img, (x0, y0), (x0 + width // 5, y0 + height // 4), (30, 60, 220 - 20 * index % 200), -1)
    return add_block_noise(img, rng, 12)


def synthetic_depth_scene(width: int, height: int, seed: int) -> np.ndarray:
    """A uint8 RGB image looking like a corridor: darker far wall on top, a bright floor gradient at the
    bottom and a box standing on it, with seeded 8x8-block noise."""
    rng = np.random.RandomState(seed)
    y = np.mgrid[0:height, 0:width][0].astype(np.float32) / height
    floor = np.clip((y - 0.45) / 0.55, 0, 1)
    base = 60 + 170 * floor
    img = np.stack([base, base * 0.9, base * 0.7 + 30], axis=-1)
    cv2.rectangle(img, (width // 3, height // 3), (width // 3 + width // 4, int(height * 0.7)), (200, 80, 60), -1)
    return add_block_noise(np.clip(img, 0, 255).astype(np.uint8), rng, 12)


def add_block_noise(img: np.ndarray, rng: np.random.RandomState, amplitude: int) -> np.ndarray:
    """Adds uniform integer noise in [-amplitude, amplitude] constant over 8x8 blocks (compresses well in PNG)."""
    h, w = img.shape[:2]
    blocks = rng.randint(-amplitude, amplitude + 1, size=((h + 7) // 8, (w + 7) // 8, 3))
    noise = np.repeat(np.repeat(blocks, 8, axis=0), 8, axis=1)[:h, :w]
    return np.clip(img.astype(np.int32) + noise, 0, 255).astype(np.uint8)


def write_rgb(path: str, rgb: np.ndarray) -> None:
    """Writes a uint8 RGB image as PNG (OpenCV stores BGR)."""
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise OSError(f"cannot write {path}")
