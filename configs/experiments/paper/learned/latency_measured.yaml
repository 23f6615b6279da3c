# Scene B with learned guidance under the measured-latency model (the issue's "the `measured`
# latency model must work with these plugins"): SaferPath on the sim-trained GNM (about 30 ms of
# inference per frame) and on NoMaD (about 200 ms: five encoder calls and 10 DDPM steps), each with
# latency none (the records of unseen_obstacles_b.yaml) and measured (each frame's compute time,
# the guidance's inference included, delays its commands, as on hardware). Paired trials isolate
# what the delay costs. Measured rows depend on the machine and its load: run with nothing beside.
name: learned_latency_measured
description: "Table I, scene B, sim-trained GNM and NoMaD with SaferPath: latency none against measured (TurtleBot3, pitched camera)."
guidance_note: "sim-trained GNM, NoMaD (models/sim/*/manifest.json: trained on configs/datasets/sim_nav.yaml, no paper scene and no zig-zag corridor in the data) on a topomap recorded per trial on the prior layer."
seed: 11027
tuning_seed: 102
trials: 50
time_limit: 90
robot: {extends: ../../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../../scenes/corridor_b.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}
topomap: {recorder: {extends: ../../../methods/topomap_recorder.yaml}, spacing: 0.5}
methods:
  gnm_saferpath: {label: "SaferPath on GNM (latency none)", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_saferpath_measured: {label: "SaferPath on GNM (latency measured)", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}, latency: {model: measured}}
  nomad_saferpath: {label: "SaferPath on NoMaD (latency none)", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_saferpath_measured: {label: "SaferPath on NoMaD (latency measured)", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}, latency: {model: measured}}
