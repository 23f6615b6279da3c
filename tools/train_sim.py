#!/usr/bin/python3
"""Trains GNM, ViNT or NoMaD (the export-safe re-creations in saferpath_models) on the simulator's
dataset with the upstream visualnav-transformer objectives, then exports verified ONNX graphs.

  train_sim.py gnm   --data DATA [--preset full|cpu|tiny] [--epochs N] [--max-minutes M] [--out DIR]
  train_sim.py vint  --data DATA --preset cpu --max-minutes 60
  train_sim.py nomad --data DATA --preset cpu --max-minutes 60
  train_sim.py vint  --preset cpu --benchmark 5      # median time of one training step, synthetic batch

DATA is the visualnav-transformer layout written by the simulator (manifest.json, <traj>/<i>.jpg,
<traj>/traj_data.pkl from tools/sim_dataset_to_pkl.py, splits/{train,test}/traj_names.txt).

Outputs in --out (default models/sim/<model> of this repository; usable as the plugin's model_dir):
best.pt (state dict of the best validation epoch; NoMaD: the EMA weights in upstream nomad.pth layout),
metrics.json, loss_curves.png, model.onnx (gnm, vint) or encoder.onnx + unet.onnx + dist.onnx (nomad,
encoder batch 1, --num-samples UNet batch), export.json, manifest.json. Exit status: 0 = trained and every
graph verified with OpenCV; 1 = a graph did not verify; 2 = bad data or arguments.
"""

import argparse
import os
import random
import statistics
import sys
import time

import numpy as np
import torch
from torch.utils.data import DataLoader, Subset

TOOLS = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(TOOLS)
sys.path.insert(0, TOOLS)

from saferpath_models import timing  # noqa: E402
from saferpath_models.rewrites import reference_mode  # noqa: E402
from saferpath_models.training import dataset as ds  # noqa: E402
from saferpath_models.training import export, loop, presets, report, schedule  # noqa: E402
from saferpath_models.training.nomad_module import NoMaDParts  # noqa: E402

MODELS = ("gnm", "vint", "nomad")


def parse_args(argv):
    """Command line."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("model", choices=MODELS)
    p.add_argument("--data", help="dataset folder (required unless --benchmark)")
    p.add_argument("--out", help="output folder (default: models/sim/<model> of this repository)")
    p.add_argument("--preset", choices=presets.PRESETS, default="full",
                   help="network size: full (upstream), cpu (narrower, about an hour on 2 cores), tiny (smoke "
                        "tests) (default: %(default)s)")
    p.add_argument("--epochs", type=int, help="epochs (default: the upstream config's: gnm 30, vint/nomad 100); "
                                              "also the length of the warm-up + cosine schedule (without "
                                              "--epochs, --max-minutes fits the schedule to the budget)")
    p.add_argument("--max-minutes", type=float, help="wall-clock budget of the training; stops cleanly after the "
                                                     "current step, validates and keeps the best epoch")
    p.add_argument("--max-steps", type=int, help="stop after this many optimiser steps in total")
    p.add_argument("--steps-per-epoch", type=int, help="at most this many batches per epoch")
    p.add_argument("--batch-size", type=int, default=32, help="(default: %(default)s; upstream 400 / 256 on GPUs)")
    p.add_argument("--val-batch-size", type=int, help="(default: --batch-size)")
    p.add_argument("--eval-fraction", type=float, default=0.25,
                   help="fraction of the test split used per validation, evenly spread (upstream 0.25)")
    p.add_argument("--lr", type=float, help="base learning rate (default: upstream gnm 7e-4, vint 5e-4, nomad 1e-4)")
    p.add_argument("--optimizer", choices=("adam", "adamw"), help="(default: upstream gnm adam, vint/nomad adamw)")
    p.add_argument("--warmup-epochs", type=float, help="linear warm-up (default: upstream 0 / 4 / 4; at most a "
                                                       "fifth of all steps)")
    p.add_argument("--seed", type=int, default=0, help="(default: %(default)s, as upstream)")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads (default: %(default)s)")
    p.add_argument("--device", choices=("cpu", "cuda"), default="cpu")
    p.add_argument("--flip-prob", type=float, default=0.5,
                   help="horizontal-flip augmentation probability for training samples (0 = upstream, none) "
                        "(default: %(default)s)")
    p.add_argument("--waypoint-spacing", type=int, default=1, help="frames between waypoints (upstream default 1)")
    p.add_argument("--end-slack", type=int, default=0, help="frames ignored at each trajectory's end")
    p.add_argument("--no-negative-mining", action="store_true", help="goal offset 0 = the current frame instead of "
                                                                     "a negative from another trajectory")
    p.add_argument("--keep-perturbed-labels", action="store_true",
                   help="train the action head on labels that show the expert's injected motion too (detours, "
                        "turns away: traj_data 'perturbed'); by default those samples get action mask 0")
    p.add_argument("--metric-waypoint-spacing", type=float,
                   help="metres per frame step used to normalise (default: the manifest's)")
    p.add_argument("--sample-batches", type=int, default=1,
                   help="NoMaD: validation batches on which trajectories are sampled (uc/gc metrics)")
    p.add_argument("--num-samples", type=int, default=8, help="NoMaD UNet graph batch (default: %(default)s)")
    p.add_argument("--atol", type=float, default=1e-4, help="export check absolute tolerance")
    p.add_argument("--rtol", type=float, default=1e-5, help="export check relative tolerance")
    p.add_argument("--no-export", action="store_true", help="train only")
    p.add_argument("--log-every", type=int, default=20, help="print every N steps (0 = epochs only)")
    p.add_argument("--benchmark", type=int, metavar="N",
                   help="time N training steps (after one warm-up) on a synthetic batch of --batch-size and exit")
    args = p.parse_args(argv)
    if not args.benchmark and not args.data:
        p.error("--data is required (or --benchmark N)")
    if args.device == "cuda" and not torch.cuda.is_available():
        p.error("--device cuda: no CUDA device visible to PyTorch")
    args.out = args.out or os.path.join(REPO, "models", "sim", args.model)
    up = schedule.UPSTREAM[args.model]
    args.epochs_given = args.epochs is not None
    args.epochs = args.epochs or up["epochs"]
    args.lr = args.lr or up["lr"]
    args.optimizer = args.optimizer or up["optimizer"]
    args.warmup_epochs = up["warmup_epochs"] if args.warmup_epochs is None else args.warmup_epochs
    args.val_batch_size = args.val_batch_size or args.batch_size
    return args


def seed_everything(seed: int) -> None:
    """Python, numpy and torch global generators."""
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def make_task(name: str, parts, cfg, device, seed: int, sample_batches: int):
    """The loop's model-specific half."""
    up = schedule.UPSTREAM[name]
    if name == "nomad":
        net = NoMaDParts(parts).to(device)
        return loop.NomadTask(net, cfg, up["alpha"], up["goal_mask_prob"], device, seed, sample_batches)
    return loop.NavTask(parts["model"].to(device), cfg, up["alpha"], device)


def synthetic_batch(cfg, batch: int, seed: int):
    """A random batch shaped like the dataset's (uint8 images, labels)."""
    g = torch.Generator().manual_seed(seed)
    w, h = cfg["image_size"]
    c, t = cfg["context_size"], cfg["len_traj_pred"]
    params = 4 if cfg["learn_angle"] else 2
    obs = torch.randint(0, 256, (batch, 3 * (c + 1), h, w), generator=g, dtype=torch.uint8)
    goal = torch.randint(0, 256, (batch, 3, h, w), generator=g, dtype=torch.uint8)
    action = torch.cumsum(torch.rand((batch, t, params), generator=g), dim=1)
    return obs, goal, action, torch.randint(0, 20, (batch,), generator=g), torch.zeros(batch, 2), torch.ones(batch)


def benchmark(args, parts, cfg, sizes) -> int:
    """Median wall time (and process CPU time) of one optimiser step on a synthetic batch.

    CPU time / threads estimates the wall time of an otherwise idle machine when other work competes."""
    device = torch.device(args.device)
    task = make_task(args.model, parts, cfg, device, args.seed, 0)
    opt = schedule.make_optimizer(task.modules().parameters(), args.optimizer, args.lr)
    batch = synthetic_batch(cfg, args.batch_size, args.seed)
    times, cpu = [], []
    idle = timing.idle_fraction(0.5)
    with reference_mode(task.modules()):
        task.modules().train()
        for i in range(args.benchmark + 1):
            t0, c0 = time.perf_counter(), time.process_time()
            out = task.step_losses(batch)
            opt.zero_grad(set_to_none=True)
            out["total_loss"].backward()
            opt.step()
            task.after_step()
            if i:
                times.append(time.perf_counter() - t0)
                cpu.append(time.process_time() - c0)
    med = statistics.median(times)
    cpu_med = statistics.median(cpu)
    print(f"{args.model} preset {args.preset}: {sizes['parameters_total']:,} parameters; one training step "
          f"(batch {args.batch_size}, {args.threads} threads, {args.device}): median {med:.3f} s of {len(times)} "
          f"(min {min(times):.3f}, max {max(times):.3f}); CPU time {cpu_med:.3f} s per step "
          f"(/ {args.threads} threads = {cpu_med / args.threads:.3f} s); CPU idle before: {idle:.0%}"
          f"{'  [CPU busy with other work: timings unreliable]' if idle < 0.9 else ''}")
    return 0


def build_datasets(args, cfg):
    """Train and validation datasets (raises DatasetError on a malformed folder)."""
    up = schedule.UPSTREAM[args.model]
    dcfg = dict(cfg, distance=up["distance"], action=up["action"])
    common = dict(waypoint_spacing=args.waypoint_spacing, end_slack=args.end_slack,
                  negative_mining=not args.no_negative_mining, seed=args.seed,
                  metric_waypoint_spacing=args.metric_waypoint_spacing,
                  mask_perturbed_actions=not args.keep_perturbed_labels)
    train_set = ds.SimNavDataset(args.data, "train", dcfg, flip_prob=args.flip_prob, **common)
    val_set = ds.SimNavDataset(args.data, "test", dcfg, flip_prob=0.0, **common)
    return train_set, val_set


def save_checkpoint(path: str, state) -> None:
    """torch.save of a plain state dict."""
    torch.save(state, path)


def main(argv=None) -> int:
    """Entry point."""
    args = parse_args(argv)
    torch.set_num_threads(args.threads)
    seed_everything(args.seed)
    parts, cfg, sizes = presets.build(args.model, args.preset)
    if args.benchmark:
        return benchmark(args, parts, cfg, sizes)
    try:
        train_set, val_set = build_datasets(args, cfg)
    except ds.DatasetError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    device = torch.device(args.device)
    log = lambda msg: print(msg, flush=True)  # noqa: E731
    log(f"{args.model} preset {args.preset}: {sizes['parameters_total']:,} parameters; {len(train_set)} training and "
        f"{len(val_set)} test samples; metric_waypoint_spacing {train_set.metric_spacing:g} m; perturbed action "
        f"labels {'kept' if args.keep_perturbed_labels else 'masked'}: {train_set.perturbed_labels} training and "
        f"{val_set.perturbed_labels} test samples")

    task = make_task(args.model, parts, cfg, device, args.seed, args.sample_batches)
    optimizer = schedule.make_optimizer(task.modules().parameters(), args.optimizer, args.lr)
    drop_last = len(train_set) > args.batch_size

    def train_loader(epoch: int) -> DataLoader:
        return DataLoader(train_set, batch_size=args.batch_size, shuffle=True, num_workers=0, drop_last=drop_last,
                          generator=torch.Generator().manual_seed(args.seed * 100003 + epoch))

    val_loader = DataLoader(Subset(val_set, ds.subset_indices(len(val_set), args.eval_fraction)),
                            batch_size=args.val_batch_size, shuffle=False, num_workers=0)
    per_epoch = len(train_set) // args.batch_size if drop_last else 1
    if args.steps_per_epoch:
        per_epoch = min(per_epoch, args.steps_per_epoch)
    total = per_epoch * args.epochs
    if args.max_steps:
        total = min(total, args.max_steps)
    warmup = schedule.warmup_steps_for(args.warmup_epochs, per_epoch, total)
    up = schedule.UPSTREAM[args.model]

    plan = {"total_steps": total, "warmup_steps": warmup, "from_budget": False, "refits": 0}
    fit_to_budget = args.max_minutes is not None and not args.epochs_given

    def lr_at(step: int) -> float:
        # With --max-minutes and no --epochs, the schedule's length is fitted to the budget: first after 5
        # steps, then again every REFIT_EVERY steps, at the mean time per step so far (validations
        # included), so that a slow start, a slower phase of the machine or the validations cannot end
        # the cosine before the budget does (the first NoMaD run reached lr 0 at step 380 of 536).
        if fit_to_budget and step >= 5 and (step == 5 or step % schedule.REFIT_EVERY == 0):
            fitted = schedule.steps_within_budget(step, budget.elapsed(), budget.max_s)
            plan.update(total_steps=min(total, fitted), from_budget=True)
            if not plan["refits"]:  # the warm-up is set once, at the first fit, so that the ramp stays smooth
                plan["warmup_steps"] = schedule.warmup_steps_for(args.warmup_epochs, per_epoch, plan["total_steps"])
            plan["refits"] += 1
            if plan["refits"] == 1 or step % (10 * schedule.REFIT_EVERY) == 0:
                log(f"schedule fitted to the budget at step {step}: {plan['total_steps']} steps, "
                    f"warm-up {plan['warmup_steps']}")
        return schedule.lr_factor(step, plan["total_steps"], plan["warmup_steps"], up["scheduler"])

    budget = loop.Budget(args.max_minutes, args.max_steps)
    result = loop.train(task, train_set, train_loader, val_loader, optimizer, lr_at, args.epochs, budget,
                        args.steps_per_epoch, log, args.log_every)
    training_s = budget.elapsed()
    if result["best_state"] is None:
        print("error: no training step ran (budget too small?)", file=sys.stderr)
        return 2

    # The best epoch's weights into the modules (NoMaD: the EMA weights), saved and exported.
    module = task.net if args.model == "nomad" else task.model
    module.load_state_dict(result["best_state"])
    module.to("cpu").eval()
    save_checkpoint(os.path.join(args.out, "best.pt"), module.state_dict())

    data_manifest = os.path.join(args.data, "manifest.json")
    provenance = {"data_dir": os.path.abspath(args.data), "data_manifest_sha256": report.sha256_file(data_manifest),
                  "git": report.git_revision(REPO), "seed": args.seed, "preset": args.preset}
    metric_scale = train_set.metric_spacing * args.waypoint_spacing
    metrics = {
        "model": args.model, **provenance, "sizes": sizes, "parameter_count": sizes["parameters_total"],
        "config": {k: v for k, v in cfg.items()}, "upstream_training_config": up,
        "arguments": {k: v for k, v in vars(args).items()},
        "samples": {"train": len(train_set), "test": len(val_set), "validation_subset": len(val_loader.dataset),
                    "perturbed_labels": {"train": train_set.perturbed_labels, "test": val_set.perturbed_labels,
                                         "masked": not args.keep_perturbed_labels}},
        "metric_waypoint_spacing": train_set.metric_spacing, "metric_scale": metric_scale,
        "lr_schedule": plan, "steps": result["steps"], "stopped_by": result["stopped_by"], "training_time_s": round(training_s, 2),
        "step_time_median_s": result["step_time_median_s"], "epochs": result["epochs"],
        "best_epoch": result["best"]["epoch"], "best_step": result["best"]["step"],
        "final_validation": result["best"].get("val"),
    }
    report.write_json(os.path.join(args.out, "metrics.json"), metrics)
    report.plot_curves(os.path.join(args.out, "loss_curves.png"), report.loss_curve_series(result),
                       f"{args.model} ({args.preset}) total loss")
    log(f"best epoch {result['best']['epoch']} (val total {result['best']['val_total']:.4g}); "
        f"{result['steps']} steps in {training_s / 60:.1f} min, stopped by {result['stopped_by']}")

    status = 0
    doc = None
    if not args.no_export:
        parts_cpu = module.parts() if args.model == "nomad" else {"model": module}
        real = val_set.item(0, np.random.default_rng([args.seed, 0, 0]))
        doc = export.export_trained(args.model, parts_cpu, cfg, args.out, metric_scale, args.num_samples,
                                    args.atol, args.rtol, real, extra={"training": provenance}, log=log)
        status = 0 if doc["all_passed"] else 1
        if status:
            print("error: at least one graph does not match PyTorch within the tolerance", file=sys.stderr)
    manifest = {"model": args.model, **provenance, "sizes": sizes, "config": metrics["config"],
                "metric_scale": metric_scale, "training_time_s": round(training_s, 2), "steps": result["steps"],
                "stopped_by": result["stopped_by"], "best_epoch": result["best"]["epoch"],
                "validation": result["best"].get("val"),
                "files": sorted(f for f in os.listdir(args.out) if f.endswith((".onnx", ".json", ".pt", ".png"))
                                and f != "manifest.json"),
                "plugin_parameters": doc["plugin_parameters"] if doc else None,
                "export_passed": doc["all_passed"] if doc else None}
    report.write_json(os.path.join(args.out, "manifest.json"), manifest)
    return status


if __name__ == "__main__":
    sys.exit(main())
