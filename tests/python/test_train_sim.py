"""Smoke and known-answer tests of tools/sim_dataset_to_pkl.py and tools/train_sim.py.

Run from the repository root:  /usr/bin/python3 -m unittest tests/python/test_train_sim.py
(with OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=1; about 15 s on two idle cores).

A synthetic dataset in the simulator's layout (4 trajectories of 20 frames, random-colour 96x96
images): a straight line along +x with yaw 0, the same motion along +y with yaw pi/2, a left
arc with yaw along the tangent, and a straight line along -x with yaw pi. The first marks frames
12 and 13 as perturbed (an imperfection episode of the expert); the others have no "perturbed" key.
"""

import json
import math
import os
import pickle
import shutil
import subprocess
import sys
import tempfile
import unittest

import cv2
import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOLS = os.path.join(REPO, "tools")
sys.path.insert(0, TOOLS)

from saferpath_models.training import dataset as ds  # noqa: E402
from saferpath_models.training import labels  # noqa: E402
from saferpath_models.training import schedule  # noqa: E402

SPACING = 0.25
FRAMES = 20
PERTURBED = {"straight_x": (12, 13)}


def trajectories():
    """name -> (positions (N, 2), yaws (N,))."""
    k = np.arange(FRAMES, dtype=np.float64)
    radius = 2.0
    arc = k * SPACING / radius
    return {
        "straight_x": (np.stack([k * SPACING, np.zeros(FRAMES)], 1), np.zeros(FRAMES)),
        "straight_y": (np.stack([np.full(FRAMES, 3.0), 1.0 + k * SPACING], 1), np.full(FRAMES, math.pi / 2)),
        "arc_left": (np.stack([radius * np.sin(arc), radius * (1 - np.cos(arc))], 1), arc),
        "straight_back": (np.stack([5.0 - k * SPACING, np.full(FRAMES, -1.0)], 1), np.full(FRAMES, math.pi)),
    }


def write_dataset(root: str, seed: int = 3) -> None:
    """The four trajectories as DATA/<name>/{i.jpg, traj_data.json}, manifest and splits."""
    rng = np.random.RandomState(seed)
    trajs = trajectories()
    for name, (pos, yaw) in trajs.items():
        folder = os.path.join(root, name)
        os.makedirs(folder)
        base = rng.randint(0, 256, 3)
        for i in range(len(pos)):
            img = np.clip(base + rng.randint(-40, 40, (96, 96, 3)), 0, 255).astype(np.uint8)
            cv2.rectangle(img, (i * 4 % 80, 30), (i * 4 % 80 + 16, 60), (255, 255, 255), -1)
            cv2.imwrite(os.path.join(folder, f"{i}.jpg"), img)
        doc = {"position": pos.tolist(), "yaw": yaw.tolist()}
        if name in PERTURBED:
            doc["perturbed"] = [int(i in PERTURBED[name]) for i in range(len(pos))]
        with open(os.path.join(folder, "traj_data.json"), "w") as f:
            json.dump(doc, f)
    manifest = {"format": "visualnav-transformer", "frame_rate": 2.0, "metric_waypoint_spacing": SPACING,
                "image_size": [96, 96], "seed": seed, "trajectories": list(trajs)}
    with open(os.path.join(root, "manifest.json"), "w") as f:
        json.dump(manifest, f)
    for split, names in (("train", ["straight_x", "arc_left", "straight_back"]), ("test", ["straight_y", "arc_left"])):
        os.makedirs(os.path.join(root, "splits", split))
        with open(os.path.join(root, "splits", split, "traj_names.txt"), "w") as f:
            f.write("\n".join(names) + "\n")


def env():
    """Child environment: two threads, no BLAS oversubscription."""
    e = dict(os.environ, OMP_NUM_THREADS="2", OPENBLAS_NUM_THREADS="1")
    return e


class ScheduleTest(unittest.TestCase):
    """Known answers of the learning-rate schedule and its fit to a time budget."""

    def test_cosine_after_warm_up(self):
        self.assertAlmostEqual(schedule.lr_factor(0, 100, 10, "cosine"), 0.1)
        self.assertAlmostEqual(schedule.lr_factor(9, 100, 10, "cosine"), 1.0)
        self.assertAlmostEqual(schedule.lr_factor(10, 100, 10, "cosine"), 1.0)
        self.assertAlmostEqual(schedule.lr_factor(55, 100, 10, "cosine"), 0.5)
        self.assertAlmostEqual(schedule.lr_factor(100, 100, 10, "cosine"), 0.0)
        self.assertAlmostEqual(schedule.lr_factor(70, 100, 0, None), 1.0)

    def test_budget_fit_uses_the_mean_step_time_so_far(self):
        # 10 steps in 20 s (2 s a step), 120 s budget: 0.95 * 100 s / 2 s = 47 more steps.
        self.assertEqual(schedule.steps_within_budget(10, 20.0, 120.0), 57)
        # A slower phase (now 4 s a step) shortens the plan; the end never falls behind the current step.
        self.assertEqual(schedule.steps_within_budget(20, 80.0, 120.0), 29)
        self.assertEqual(schedule.steps_within_budget(30, 130.0, 120.0), 31)


class TrainSimTest(unittest.TestCase):
    """Converter, dataset known answers, and a few training steps + export per model."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="train_sim_test_")
        cls.data = os.path.join(cls.tmp, "data")
        os.makedirs(cls.data)
        write_dataset(cls.data)
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "sim_dataset_to_pkl.py"), cls.data],
                           capture_output=True, text=True, env=env())
        assert r.returncode == 0, r.stdout + r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_converter_writes_pkl_and_is_idempotent(self):
        path = os.path.join(self.data, "straight_y", "traj_data.pkl")
        with open(path, "rb") as f:
            d = pickle.load(f)
        self.assertEqual(d["position"].shape, (FRAMES, 2))
        self.assertEqual(d["position"].dtype, np.float64)
        self.assertEqual(d["yaw"].shape, (FRAMES,))
        self.assertNotIn("perturbed", d)
        with open(os.path.join(self.data, "straight_x", "traj_data.pkl"), "rb") as f:
            marked = pickle.load(f)["perturbed"]
        self.assertEqual(marked.dtype, bool)
        self.assertEqual(np.flatnonzero(marked).tolist(), [12, 13])
        mtime = os.path.getmtime(path)
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "sim_dataset_to_pkl.py"), self.data],
                           capture_output=True, text=True, env=env())
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("0 pkl written, 4 already current", r.stdout)
        self.assertEqual(os.path.getmtime(path), mtime)

    def test_converter_rejects_malformed_folder(self):
        bad = os.path.join(self.tmp, "bad")
        shutil.copytree(self.data, bad)
        with open(os.path.join(bad, "arc_left", "traj_data.json"), "w") as f:
            json.dump({"position": [[0, 0], [1, 0]], "yaw": [0.0]}, f)
        os.remove(os.path.join(bad, "straight_x", "7.jpg"))
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "sim_dataset_to_pkl.py"), bad],
                           capture_output=True, text=True, env=env())
        self.assertEqual(r.returncode, 2)
        self.assertIn("yaw must have N = 2 values", r.stderr)
        self.assertIn("7.jpg", r.stderr)

    def make(self, split, **cfg):
        base = {"image_size": [85, 64], "context_size": 2, "len_traj_pred": 5, "learn_angle": True,
                "distance": {"min_dist_cat": 0, "max_dist_cat": 20}, "action": {"min_dist_cat": 0, "max_dist_cat": 10}}
        base.update(cfg)
        return ds.SimNavDataset(self.data, split, base, seed=1)

    def find(self, d, name, t):
        return d.index.index((name, t))

    def test_local_frame_labels(self):
        # Straight along +x, yaw 0: waypoint k = (k, 0) in normalised units, heading (1, 0).
        d = self.make("train")
        rng = np.random.default_rng(0)
        obs, goal, act, dist, goal_pos, mask, neg = d.item(self.find(d, "straight_x", 6), rng)
        np.testing.assert_allclose(act[:, :2], np.stack([np.arange(1, 6), np.zeros(5)], 1), atol=1e-12)
        np.testing.assert_allclose(act[:, 2:], np.tile([1.0, 0.0], (5, 1)), atol=1e-12)
        self.assertEqual(obs.shape, (9, 64, 85))
        self.assertEqual(obs.dtype, np.uint8)
        # Along +y with yaw pi/2: the same local labels.
        v = self.make("test")
        _, _, act_y, _, _, _, _ = v.item(self.find(v, "straight_y", 6), rng)
        np.testing.assert_allclose(act_y, act, atol=1e-12)
        # Along -x with yaw pi: again the same.
        _, _, act_b, _, _, _, _ = d.item(self.find(d, "straight_back", 9), rng)
        np.testing.assert_allclose(act_b, act, atol=1e-12)

    def test_arc_labels(self):
        # A left arc of radius R: waypoint k is R (sin(k a), 1 - cos(k a)) / spacing, heading k a.
        d = self.make("train")
        _, _, act, _, _, _, _ = d.item(self.find(d, "arc_left", 4), np.random.default_rng(0))
        a = SPACING / 2.0
        k = np.arange(1, 6)
        np.testing.assert_allclose(act[:, 0], 2.0 * np.sin(k * a) / SPACING, atol=1e-9)
        np.testing.assert_allclose(act[:, 1], 2.0 * (1 - np.cos(k * a)) / SPACING, atol=1e-9)
        np.testing.assert_allclose(act[:, 2], np.cos(k * a), atol=1e-9)
        np.testing.assert_allclose(act[:, 3], np.sin(k * a), atol=1e-9)
        self.assertTrue((act[:, 1] > 0).all())

    def test_distance_label_is_goal_offset(self):
        d = self.make("train")
        i = self.find(d, "straight_x", 4)
        seen_neg = seen_pos = 0
        for s in range(200):
            rng = np.random.default_rng(s)
            _, _, _, dist, goal_pos, mask, neg = d.item(i, rng)
            if neg:
                seen_neg += 1
                self.assertEqual(dist, 20)
                self.assertEqual(mask, 0.0)
            else:
                seen_pos += 1
                self.assertTrue(1 <= dist <= FRAMES - 1 - 4)
                # The goal lies `dist` steps ahead on the +x line: local (dist, 0).
                np.testing.assert_allclose(goal_pos, [dist, 0.0], atol=1e-12)
                self.assertEqual(mask, float(0 < dist < 10))
        self.assertGreater(seen_neg, 0)
        self.assertGreater(seen_pos, 0)

    def test_perturbed_labels_have_action_mask_zero(self):
        # Horizon 5, spacing 1: the label of t shows the motion of frames t .. t + 4, so with frames 12
        # and 13 perturbed the samples t = 8 .. 13 lose their action label and keep their distance.
        for masking in (True, False):
            d = ds.SimNavDataset(self.data, "train", dict(
                image_size=[85, 64], context_size=2, len_traj_pred=5, learn_angle=True,
                distance={"min_dist_cat": 0, "max_dist_cat": 20}, action={"min_dist_cat": 0, "max_dist_cat": 10}),
                seed=1, mask_perturbed_actions=masking)
            self.assertEqual(d.perturbed_labels, 6)
            for t in range(2, FRAMES - 5):
                self.assertEqual(d.label_perturbed("straight_x", t), 8 <= t <= 13, t)
                i = self.find(d, "straight_x", t)
                for s in range(20):
                    _, _, _, dist, _, mask, neg = d.item(i, np.random.default_rng(s))
                    usable = 0 < dist < 10 and not neg
                    self.assertEqual(mask, float(usable and not (masking and 8 <= t <= 13)), (t, s, masking))
        # With waypoint spacing 2 the label of t spans frames t .. t + 9: t = 3 .. 13 (within the index).
        d2 = ds.SimNavDataset(self.data, "train", dict(
            image_size=[85, 64], context_size=1, len_traj_pred=5, learn_angle=True,
            distance={"min_dist_cat": 0, "max_dist_cat": 20}, action={"min_dist_cat": 0, "max_dist_cat": 10}),
            waypoint_spacing=2, seed=1)
        marked = [t for name, t in d2.index if name == "straight_x" and d2.label_perturbed(name, t)]
        self.assertEqual(marked, [t for t in range(2, FRAMES - 10) if 3 <= t <= 13])

    def test_negative_comes_from_another_trajectory(self):
        d = self.make("train")
        i = self.find(d, "straight_x", 4)
        for s in range(300):
            rng = np.random.default_rng(s)
            name, t = d.index[i]
            goal_name, goal_t, dist, neg = d.sample_goal(rng, name, t)
            if neg:
                self.assertNotEqual(goal_name, "straight_x")

    def test_flip_mirrors_images_and_labels(self):
        base = self.make("train")
        flip = self.make("train")
        flip.flip_prob = 1.0
        i = self.find(base, "arc_left", 4)
        o1, g1, a1, d1, p1, _, _ = base.item(i, np.random.default_rng(5))
        o2, g2, a2, d2, p2, _, _ = flip.item(i, np.random.default_rng(5))
        np.testing.assert_array_equal(o2, o1[:, :, ::-1])
        np.testing.assert_allclose(a2[:, 0], a1[:, 0])
        np.testing.assert_allclose(a2[:, 1], -a1[:, 1])
        np.testing.assert_allclose(a2[:, 2], a1[:, 2])
        np.testing.assert_allclose(a2[:, 3], -a1[:, 3])

    def test_nomad_action_normalisation(self):
        # Unit steps along x: deltas (1, 0) -> 2 (1 + 2.5) / 7.5 - 1 = -1/15 and 2 (0 + 4) / 8 - 1 = 0.
        act = np.stack([np.arange(1, 9), np.zeros(8)], 1)[None].astype(np.float64)
        n = labels.normalize_deltas(labels.deltas(act))
        np.testing.assert_allclose(n[0], np.tile([2 * 3.5 / 7.5 - 1, 0.0], (8, 1)), atol=1e-12)
        np.testing.assert_allclose(np.cumsum(labels.unnormalize_deltas(n), axis=1), act, atol=1e-12)

    def run_model(self, model):
        out = os.path.join(self.tmp, f"out_{model}")
        cmd = [sys.executable, os.path.join(TOOLS, "train_sim.py"), model, "--data", self.data, "--out", out,
               "--preset", "tiny", "--epochs", "2", "--steps-per-epoch", "2", "--batch-size", "8",
               "--eval-fraction", "0.3", "--log-every", "0", "--threads", "2"]
        r = subprocess.run(cmd, capture_output=True, text=True, env=env(), cwd=REPO)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        files = ["best.pt", "metrics.json", "loss_curves.png", "export.json", "manifest.json"]
        files += ["model.onnx"] if model != "nomad" else ["encoder.onnx", "unet.onnx", "dist.onnx"]
        for f in files:
            self.assertTrue(os.path.isfile(os.path.join(out, f)), f)
        with open(os.path.join(out, "metrics.json")) as f:
            metrics = json.load(f)
        self.assertEqual(metrics["steps"], 4)
        self.assertEqual(len(metrics["epochs"]), 2)
        for e in metrics["epochs"]:
            self.assertTrue(math.isfinite(e["train"]["total_loss"]))
            self.assertTrue(math.isfinite(e["val"]["val_total"]))
        self.assertEqual(len(metrics["data_manifest_sha256"]), 64)
        with open(os.path.join(out, "export.json")) as f:
            export = json.load(f)
        self.assertTrue(export["all_passed"])
        self.assertAlmostEqual(export["metric_scale"], SPACING)
        self.assertEqual(export["plugin_parameters"]["metric_scale"], SPACING)
        net = cv2.dnn.readNetFromONNX(os.path.join(out, "model.onnx" if model != "nomad" else "encoder.onnx"))
        self.assertIsNotNone(net)
        return metrics, export

    def test_train_gnm(self):
        self.run_model("gnm")

    def test_train_vint(self):
        self.run_model("vint")

    def test_train_nomad(self):
        metrics, export = self.run_model("nomad")
        self.assertEqual(export["plugin_parameters"]["num_samples"], 8)
        self.assertEqual(export["graphs"]["unet.onnx"]["inputs"]["sample"], [8, 8, 2])
        self.assertEqual(export["config"]["action_stats"], {"min": [-2.5, -4.0], "max": [5.0, 4.0]})
        self.assertIn("uc_action_loss", metrics["final_validation"])

    def test_golden_inputs_are_shared_by_dataset_copies_with_the_same_frames(self):
        import write_sim_golden as wsg
        root = os.path.join(self.tmp, "golden_root")
        first = wsg.prepare_inputs(self.data, root, 1, 5)
        self.assertEqual(sorted(first["frames"]), [f"frame_{i}.png" for i in range(6)])
        self.assertEqual(first["goal"], {"goal.png": "straight_y/13.jpg"})
        # A copy whose manifest differs (e.g. regenerated with perturbed marks), same frames: accepted,
        # and the shared record still names the first dataset.
        copy = os.path.join(self.tmp, "data_copy")
        shutil.copytree(self.data, copy)
        with open(os.path.join(copy, "manifest.json")) as f:
            manifest = json.load(f)
        manifest["perturbed_frames"] = 2
        with open(os.path.join(copy, "manifest.json"), "w") as f:
            json.dump(manifest, f)
        again = wsg.prepare_inputs(copy, root, 1, 5)
        self.assertEqual(again["data_manifest_sha256"], first["data_manifest_sha256"])
        self.assertEqual(again["data_dir"], os.path.abspath(self.data))
        # One frame with other pixels: refused, the inputs stay as they were.
        img = cv2.imread(os.path.join(copy, "straight_y", "3.jpg"))
        cv2.imwrite(os.path.join(copy, "straight_y", "3.jpg"), 255 - img)
        with self.assertRaises(wsg.Error):
            wsg.prepare_inputs(copy, root, 1, 5)
        with open(os.path.join(root, first["folder"], "inputs.json")) as f:
            self.assertEqual(json.load(f)["data_dir"], os.path.abspath(self.data))


if __name__ == "__main__":
    unittest.main()
