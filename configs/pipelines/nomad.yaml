# NoMaD on a topological map with the SaferPath safety layer, for a real robot: TSM on
# Depth-Anything-V2 relative depth, MP-SVES, the emergency indicator and MPC (the method of
# ../methods/saferpath.yaml with learned depth instead of the simulator's). Eight DDPM samples
# per frame; the pipeline refines the safest on the score field (sample_choice: first is the
# official behaviour). Goal-free exploration: --set pipeline.guidance.mode=explore.
# Needs the exported networks (run from the repository root) and a recorded topomap (docs/models.md):
#   models/nomad/{encoder,unet,dist}.onnx  tools/export_onnx.py nomad --checkpoint nomad.pth --out models ...
#   models/depth_anything_v2/model.onnx    tools/export_onnx.py depth_anything_v2 --depth-size 196 --out models ...
#   topomaps/route/0.png ... N.png         one image per node along the route
# Without them, running it stops with "model file not found: ... — export it with
# tools/export_onnx.py (see docs/models.md)". `validate` does not need them.
extends: ../methods/saferpath.yaml
robot: {extends: ../robots/turtlebot3.yaml}
seed: 1
pipeline:
  # The depth network beside the guidance network (docs/models.md, "Inference back ends": a NoMaD frame
  # 235 ms with it on 2 cores, up to 338 ms without).
  concurrent_mapper: true
  guidance:
    plugin: nomad
    model_dir: ../../models/nomad
    mode: navigate
    topomap: ../../topomaps/route
    num_samples: 8
    sample_choice: safest
    metric_scale: 0.5     # official SaferPath factor (docs/models.md, "Metric scale")
  mapper:
    depth: {plugin: depth_anything_v2, model: ../../models/depth_anything_v2/model.onnx, input_size: 196}
