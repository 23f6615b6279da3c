"""Training the re-created GNM / ViNT / NoMaD networks on the simulator's dataset (tools/train_sim.py).

Modules: ``labels`` (upstream label formulas), ``dataset`` (ViNT_Dataset semantics on the
visualnav-transformer folder layout), ``presets`` (network sizes), ``losses`` (upstream objectives),
``diffusion`` (training-side DDPM and EMA), ``schedule`` (learning rate), ``loop`` (train / validate /
budget), ``export`` (verified ONNX export of the trained weights), ``report`` (metrics, curves,
provenance).
"""
