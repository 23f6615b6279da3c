#!/usr/bin/python3
"""Writes the TorchScript twins of trained models for SaferPath's libtorch back end (`backend: torch`).

  export_torchscript.py MODEL_DIR [MODEL_DIR ...]
  export_torchscript.py models/sim/gnm models/sim/nomad

For each MODEL_DIR (a tools/train_sim.py --out folder: best.pt, manifest.json, export.json, metrics.json and
the ONNX graphs) the trained modules are rebuilt from best.pt exactly as tools/write_sim_golden.py does, and
every ONNX graph gets its twin beside it (model.onnx -> model.torchscript; NoMaD: encoder, unet, dist): traced
from the upstream formulation, frozen, with the tensor interface stored in the file
(saferpath_models/torchscript_io.py), re-loaded and compared with PyTorch eager on the graph's random test
cases (tolerance atol + rtol * max |reference|, as the ONNX export's). The twins are derived files: scripts/build
writes them for models/sim (they are not committed, to keep models/sim within its size budget).

Exit status: 0 = every twin matches eager within its tolerance; 1 = one does not (it is still written);
2 = bad arguments or model folder. Deterministic (1 thread, fixed seeds). Debian's /usr/bin/python3.
"""

import argparse
import os
import sys

import numpy as np
import torch

TOOLS = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, TOOLS)

import write_sim_golden as trained_models  # noqa: E402  (Trained: the rebuilt modules of a train_sim folder)
from saferpath_models import graphs, torchscript_io  # noqa: E402

SEED = 0


def specs_of(t) -> list:
    """The GraphSpecs (interfaces and random test cases) of a trained folder's graphs."""
    rng = np.random.RandomState(SEED)
    if t.kind == "nomad":
        return graphs.nomad_specs(t.parts, t.cfg, rng, num_samples=t.num_samples)
    return [graphs.nav_spec(t.parts["model"], t.cfg, rng)]


def export_folder(folder: str) -> bool:
    """Writes and verifies every twin of one folder; prints one line per file."""
    t = trained_models.Trained(folder)
    ok = True
    for spec in specs_of(t):
        path = os.path.join(t.folder, torchscript_io.torchscript_file(spec.file))
        r = torchscript_io.export_and_verify(spec, path)
        print(f"{os.path.relpath(path)}: max |TorchScript - eager| = {r['torchscript_vs_reference']:.2e} "
              f"(tolerance {r['tolerance']:.2e}), {r['bytes']} bytes {'OK' if r['passed'] else 'FAILED'}", flush=True)
        ok = ok and r["passed"]
    return ok


def main(argv=None) -> int:
    """Entry point."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("folders", nargs="+", help="train_sim.py output folders")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    ok = True
    for folder in args.folders:
        try:
            ok = export_folder(folder) and ok
        except trained_models.Error as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
