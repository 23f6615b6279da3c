"""Label formulas of visualnav-transformer's training (re-implemented from data_utils.py / vint_dataset.py /
train_utils.py; numpy, float64).

- to_local: world positions -> the frame of a robot at ``origin`` with heading ``yaw``:
  R(yaw)^T (p - origin), i.e. x forward, y left.
- nav_actions: the len_traj_pred future poses at waypoint_spacing, in the current robot frame, positions
  divided by metric_waypoint_spacing * waypoint_spacing when normalising, with the relative yaw
  (yaw_k - yaw_0) when learn_angle; the caller turns the yaw into (cos, sin).
- deltas / normalize_deltas / unnormalize_deltas: NoMaD's per-step differences (a zero row prepended)
  and their affine map to [-1, 1] with ACTION_STATS min/max.
"""

from typing import Tuple

import numpy as np

from ..ddpm import ACTION_MAX, ACTION_MIN


def to_local(points: np.ndarray, origin: np.ndarray, yaw: float) -> np.ndarray:
    """(..., 2) world points -> coordinates in the frame at ``origin`` rotated by ``yaw``."""
    c, s = np.cos(yaw), np.sin(yaw)
    d = np.asarray(points, dtype=np.float64) - np.asarray(origin, dtype=np.float64)
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def future_poses(position: np.ndarray, yaw: np.ndarray, curr: int, count: int, spacing: int):
    """Poses curr, curr+spacing, ..., curr+count*spacing (count+1 rows), the last one repeated past the end."""
    idx = np.minimum(curr + spacing * np.arange(count + 1), len(position) - 1)
    return position[idx], yaw[idx]


def nav_actions(position: np.ndarray, yaw: np.ndarray, curr: int, goal: int, len_traj_pred: int, spacing: int,
                learn_angle: bool, scale: float) -> Tuple[np.ndarray, np.ndarray]:
    """Action label (T, 3 or 2) [x, y, (yaw)] and goal position (2,) in the current robot frame.

    ``scale`` = metric_waypoint_spacing * waypoint_spacing when normalising, 1 otherwise. The goal
    index is clamped to the trajectory (upstream does the same; for negatives it indexes the current
    trajectory, as upstream).
    """
    pos, yw = future_poses(position, yaw, curr, len_traj_pred, spacing)
    waypoints = to_local(pos, pos[0], yw[0])[1:]
    goal_pos = to_local(position[min(goal, len(position) - 1)], pos[0], yw[0])
    if learn_angle:
        actions = np.concatenate([waypoints, (yw[1:] - yw[0])[:, None]], axis=1)
    else:
        actions = waypoints
    actions[:, :2] /= scale
    return actions, goal_pos / scale


def angle_to_cos_sin(actions: np.ndarray) -> np.ndarray:
    """(T, 3) [x, y, yaw] -> (T, 4) [x, y, cos yaw, sin yaw] (upstream calculate_sin_cos)."""
    return np.concatenate([actions[:, :2], np.cos(actions[:, 2:3]), np.sin(actions[:, 2:3])], axis=1)


def deltas(actions: np.ndarray) -> np.ndarray:
    """(B, T, 2) cumulative waypoints -> per-step differences (the first from the origin)."""
    a = np.asarray(actions, dtype=np.float64)
    prev = np.concatenate([np.zeros_like(a[:, :1]), a[:, :-1]], axis=1)
    return a - prev


def normalize_deltas(d: np.ndarray, lo: np.ndarray = ACTION_MIN, hi: np.ndarray = ACTION_MAX) -> np.ndarray:
    """Per-step deltas -> [-1, 1]: 2 (d - min) / (max - min) - 1."""
    return 2.0 * (d - lo) / (hi - lo) - 1.0


def unnormalize_deltas(n: np.ndarray, lo: np.ndarray = ACTION_MIN, hi: np.ndarray = ACTION_MAX) -> np.ndarray:
    """Inverse of normalize_deltas."""
    return (n + 1.0) / 2.0 * (hi - lo) + lo
