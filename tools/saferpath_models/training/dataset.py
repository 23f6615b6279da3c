"""The simulator's dataset (visualnav-transformer layout) with upstream ViNT_Dataset semantics.

Folder: DATA/manifest.json (metric_waypoint_spacing), DATA/<traj>/{0..N-1}.jpg + traj_data.pkl
({"position": (N, 2), "yaw": (N,)}), DATA/splits/{train,test}/traj_names.txt.

A sample at time t of a trajectory (t in [context*ws, N - end_slack - len_traj_pred*ws), ws =
waypoint_spacing) holds: the context frames t - context*ws, ..., t (oldest first); a goal drawn
offset ~ U{min_dist_cat .. min(max_dist_cat, (N-1-t) // ws)} steps ahead, offset 0 being a negative
(a frame of another trajectory, distance label max_dist_cat) under negative mining; the distance label
(the offset in steps); the action label (labels.nav_actions, yaw as (cos, sin) when learn_angle); the goal
position; the action mask (min_action < distance < max_action and not negative, and, with
``mask_perturbed_actions``, not a perturbed label: see below). Random choices come
from a generator seeded by (seed, epoch, index), so an epoch is reproducible and a validation pass
(epoch 0 always) sees the same goals every time.

Perturbed labels: a trajectory's traj_data.pkl may hold "perturbed" (N,) bool, the frames whose
expert guidance was in an imperfection episode (a detour or a turn away, docs/models.md section 8). The
robot's motion from frame k to k + 1 follows the decision of frame k, so the action label of time t (the
poses t + ws, ..., t + len_traj_pred * ws) shows injected motion when any frame t .. t + len_traj_pred * ws
- 1 is perturbed. Such samples keep their distance label (and their images: the perturbed states are
the point of noise injection) but get action mask 0, so the model learns the expert's recovery from those
states and never the perturbation itself.

Images are what the C++ plugins feed: RGB, cv2.resize(INTER_AREA) to the network size, kept as uint8;
``normalize_images`` does /255 and the ImageNet mean/std on a batch. Optional horizontal flip
(training): every image mirrored, y, yaw and the goal's y negated.
"""

import json
import os
import pickle
from typing import Dict, List, Sequence, Tuple

import cv2
import numpy as np
import torch
from torch.utils.data import Dataset

from .. import preprocess
from . import labels


class DatasetError(RuntimeError):
    """A malformed dataset folder (the message names the file and the problem)."""


def read_manifest(data_dir: str) -> Dict:
    """DATA/manifest.json as a dict; requires metric_waypoint_spacing > 0."""
    path = os.path.join(data_dir, "manifest.json")
    if not os.path.isfile(path):
        raise DatasetError(f"{path}: missing (not a simulator dataset folder?)")
    with open(path) as f:
        try:
            manifest = json.load(f)
        except json.JSONDecodeError as e:
            raise DatasetError(f"{path}: not valid JSON ({e})") from None
    spacing = manifest.get("metric_waypoint_spacing")
    if not isinstance(spacing, (int, float)) or not spacing > 0:
        raise DatasetError(f"{path}: metric_waypoint_spacing must be a positive number, got {spacing!r}")
    return manifest


def read_split(data_dir: str, split: str) -> List[str]:
    """Trajectory names of DATA/splits/<split>/traj_names.txt (blank lines ignored)."""
    path = os.path.join(data_dir, "splits", split, "traj_names.txt")
    if not os.path.isfile(path):
        raise DatasetError(f"{path}: missing")
    with open(path) as f:
        names = [line.strip() for line in f if line.strip()]
    if not names:
        raise DatasetError(f"{path}: no trajectory names")
    return names


def load_trajectory(data_dir: str, name: str) -> Dict[str, np.ndarray]:
    """traj_data.pkl of one trajectory, checked: position (N, 2), yaw (N,), N >= 1, N frames present;
    "perturbed" (N,) bool, all False when the file has none."""
    path = os.path.join(data_dir, name, "traj_data.pkl")
    if not os.path.isfile(path):
        raise DatasetError(f"{path}: missing (run tools/sim_dataset_to_pkl.py {data_dir})")
    with open(path, "rb") as f:
        data = pickle.load(f)
    pos = np.asarray(data.get("position"), dtype=np.float64)
    yaw = np.asarray(data.get("yaw"), dtype=np.float64).reshape(-1)
    if pos.ndim != 2 or pos.shape[1] != 2 or len(pos) != len(yaw) or len(pos) == 0:
        raise DatasetError(f"{path}: position must be (N, 2) and yaw (N,), got {pos.shape} and {yaw.shape}")
    last = os.path.join(data_dir, name, f"{len(pos) - 1}.jpg")
    if not os.path.isfile(last):
        raise DatasetError(f"{last}: missing ({len(pos)} poses in traj_data.pkl)")
    perturbed = np.asarray(data.get("perturbed", np.zeros(len(pos), dtype=bool))).reshape(-1)
    if len(perturbed) != len(pos) or perturbed.dtype != bool:
        raise DatasetError(f"{path}: perturbed must be (N,) bool with N = {len(pos)}, got {perturbed.shape} "
                           f"{perturbed.dtype}")
    return {"position": pos, "yaw": yaw, "perturbed": perturbed}


def normalize_images(images: torch.Tensor) -> torch.Tensor:
    """uint8 (B, 3k, H, W) -> float32 ImageNet-normalised (as image_tensor.cpp / upstream's transform)."""
    b, c, h, w = images.shape
    x = images.to(torch.float32).reshape(b, c // 3, 3, h, w) / 255.0
    mean = torch.as_tensor(preprocess.MEAN).reshape(1, 1, 3, 1, 1)
    std = torch.as_tensor(preprocess.STD).reshape(1, 1, 3, 1, 1)
    return ((x - mean) / std).reshape(b, c, h, w)


class SimNavDataset(Dataset):
    """ViNT_Dataset semantics on one split; items are (obs uint8, goal uint8, action, distance, goal_pos, mask)."""

    def __init__(self, data_dir: str, split: str, cfg: Dict, waypoint_spacing: int = 1, end_slack: int = 0,
                 negative_mining: bool = True, normalize: bool = True, flip_prob: float = 0.0, seed: int = 0,
                 metric_waypoint_spacing: float = None, mask_perturbed_actions: bool = True):
        """``cfg``: image_size [W, H], context_size, len_traj_pred, learn_angle, and the upstream
        ``distance`` / ``action`` dicts with min_dist_cat / max_dist_cat. ``mask_perturbed_actions``:
        action mask 0 where the label shows injected motion (module docstring)."""
        self.data_dir = data_dir
        self.manifest = read_manifest(data_dir)
        self.names = read_split(data_dir, split)
        self.trajectories = {n: load_trajectory(data_dir, n) for n in self.names}
        self.size_wh = (int(cfg["image_size"][0]), int(cfg["image_size"][1]))
        self.context = int(cfg["context_size"])
        self.horizon = int(cfg["len_traj_pred"])
        self.learn_angle = bool(cfg["learn_angle"])
        self.min_dist, self.max_dist = int(cfg["distance"]["min_dist_cat"]), int(cfg["distance"]["max_dist_cat"])
        self.min_action, self.max_action = int(cfg["action"]["min_dist_cat"]), int(cfg["action"]["max_dist_cat"])
        self.ws = int(waypoint_spacing)
        self.end_slack = int(end_slack)
        self.negative_mining = negative_mining
        self.metric_spacing = float(metric_waypoint_spacing or self.manifest["metric_waypoint_spacing"])
        self.scale = self.metric_spacing * self.ws if normalize else 1.0
        self.flip_prob = float(flip_prob)
        self.seed = int(seed)
        self.epoch = 0
        self.mask_perturbed_actions = bool(mask_perturbed_actions)
        self._cache: Dict[Tuple[str, int], np.ndarray] = {}
        self.index = self._build_index()
        self._perturbed = np.array([self.label_perturbed(name, t) for name, t in self.index], dtype=bool)
        self.perturbed_labels = int(self._perturbed.sum())
        if not self.index:
            raise DatasetError(f"{data_dir} split {split}: no sample fits (trajectories shorter than "
                               f"{self.context * self.ws + self.horizon * self.ws + self.end_slack + 1} frames)")

    def _build_index(self) -> List[Tuple[str, int]]:
        """(trajectory, current time) for every usable current frame."""
        index = []
        for name in self.names:
            n = len(self.trajectories[name]["position"])
            for t in range(self.context * self.ws, n - self.end_slack - self.horizon * self.ws):
                index.append((name, t))
        return index

    def label_perturbed(self, name: str, t: int) -> bool:
        """True when a frame t .. t + len_traj_pred * ws - 1 of ``name`` is perturbed (module docstring)."""
        flags = self.trajectories[name]["perturbed"]
        return bool(flags[t:t + self.horizon * self.ws].any())

    def set_epoch(self, epoch: int) -> None:
        """Selects the random stream of an epoch (goals, negatives, flips)."""
        self.epoch = int(epoch)

    def __len__(self) -> int:
        return len(self.index)

    def image(self, name: str, t: int) -> np.ndarray:
        """uint8 RGB (H, W, 3) at the network size, cached."""
        key = (name, t)
        img = self._cache.get(key)
        if img is None:
            rgb = preprocess.read_rgb(os.path.join(self.data_dir, name, f"{t}.jpg"))
            if (rgb.shape[1], rgb.shape[0]) != self.size_wh:
                rgb = cv2.resize(rgb, self.size_wh, interpolation=cv2.INTER_AREA)
            img = np.ascontiguousarray(rgb)
            self._cache[key] = img
        return img

    def sample_goal(self, rng: np.random.Generator, name: str, t: int) -> Tuple[str, int, int, bool]:
        """(goal trajectory, goal time, distance label, negative?)."""
        n = len(self.trajectories[name]["position"])
        max_steps = min(self.max_dist, (n - 1 - t) // self.ws)
        offset = int(rng.integers(self.min_dist, max(self.min_dist, max_steps) + 1))
        if offset == 0 and self.negative_mining:
            others = [o for o in self.names if o != name] or self.names
            other = others[int(rng.integers(len(others)))]
            return other, int(rng.integers(len(self.trajectories[other]["position"]))), self.max_dist, True
        return name, t + offset * self.ws, offset, False

    def item(self, i: int, rng: np.random.Generator):
        """Numpy sample i: obs (3(C+1), H, W) uint8, goal (3, H, W) uint8, action, distance, goal_pos, mask."""
        name, t = self.index[i]
        goal_name, goal_t, distance, negative = self.sample_goal(rng, name, t)
        traj = self.trajectories[name]
        actions, goal_pos = labels.nav_actions(traj["position"], traj["yaw"], t, goal_t, self.horizon, self.ws,
                                               self.learn_angle, self.scale)
        frames = [self.image(name, c) for c in range(t - self.context * self.ws, t + 1, self.ws)]
        goal = self.image(goal_name, goal_t)
        if self.flip_prob > 0 and rng.random() < self.flip_prob:
            frames = [f[:, ::-1] for f in frames]
            goal = goal[:, ::-1]
            actions[:, 1] *= -1
            if self.learn_angle:
                actions[:, 2] *= -1
            goal_pos = goal_pos * np.array([1.0, -1.0])
        if self.learn_angle:
            actions = labels.angle_to_cos_sin(actions)
        perturbed = self.mask_perturbed_actions and self._perturbed[i]
        mask = float(self.min_action < distance < self.max_action and not negative and not perturbed)
        obs = np.concatenate([f.transpose(2, 0, 1) for f in frames], axis=0)
        return obs, np.ascontiguousarray(goal.transpose(2, 0, 1)), actions, distance, goal_pos, mask, negative

    def __getitem__(self, i: int):
        rng = np.random.default_rng([self.seed, self.epoch, i])
        obs, goal, actions, distance, goal_pos, mask, _ = self.item(i, rng)
        return (torch.from_numpy(np.ascontiguousarray(obs)), torch.from_numpy(goal),
                torch.as_tensor(actions, dtype=torch.float32), torch.as_tensor(distance, dtype=torch.int64),
                torch.as_tensor(goal_pos, dtype=torch.float32), torch.as_tensor(mask, dtype=torch.float32))


def subset_indices(count: int, fraction: float) -> Sequence[int]:
    """max(1, round(fraction * count)) indices spread evenly over [0, count) (a fixed validation subset)."""
    keep = max(1, int(round(count * min(max(fraction, 0.0), 1.0))))
    return sorted(set(np.linspace(0, count - 1, keep).round().astype(int).tolist()))
